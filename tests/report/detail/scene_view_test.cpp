#include "report/detail/scene_view.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <regex>

#include "report/snapshot.hpp"
#include "tests/test_support.hpp"

namespace glab {
namespace {

using nlohmann::json;

std::string unbase64(const std::string& text) {
  static const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned bits = 0;
  int have = 0;
  for (char c : text) {
    if (c == '=') break;
    bits = (bits << 6) | static_cast<unsigned>(alphabet.find(c));
    have += 6;
    if (have >= 8) {
      have -= 8;
      out.push_back(static_cast<char>((bits >> have) & 0xff));
    }
  }
  return out;
}

template <class T>
std::vector<T> unpack(const std::string& base64_text) {
  const std::string bytes = unbase64(base64_text);
  std::vector<T> v(bytes.size() / sizeof(T));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
  return v;
}

json pose_json(const Eigen::Vector3d& p) {
  return {{"position", {p.x(), p.y(), p.z()}}, {"quaternion_wxyz", {1.0, 0.0, 0.0, 0.0}}};
}

// A scene of a box object and one neighbour on a table, the gripper's three parts boxes too; five keyframes of a
// close from the 50 mm opening to 20 mm, then a 30 mm lift of the object and gripper together.
struct Fixture {
  ResultsDb db{test::temp_dir() / "v.sqlite"};
  TriangleMesh object = box_mesh({0.03, 0.03, 0.06}), finger = box_mesh({0.01, 0.02, 0.08}), body = box_mesh({0.1, 0.04, 0.03});
  json scene, fingers;
  StoredKeyframes grasp;
  Fixture() {
    const std::string o = db.put_mesh(object);
    scene = {{"table", {{"X_WB", pose_json({0, 0, -0.01})}, {"size", {0.5, 0.2, 0.02}}}},
             {"target", {{"X_WO", pose_json({0, 0, 0.03})}, {"mesh", o}}},
             {"neighbours", json::array({{{"X_WO", pose_json({0.06, 0, 0.03})}, {"mesh", o}}})},
             {"obstacles", json::array()}};
    TriangleMesh right = finger, left = finger;
    for (auto& v : right.vertices) v.x() += 0.025;
    for (auto& v : left.vertices) v.x() -= 0.025;
    fingers = {{"right_G", db.put_mesh(right)}, {"left_G", db.put_mesh(left)}, {"body_G", db.put_mesh(body)},
               {"opening", 0.05}};
    grasp.outcome = "success";
    for (int k = 0; k < 5; ++k) {
      StoredFrame f;
      f.t = 0.1 * k;
      f.event = k == 0 ? "close" : "";
      const double q = 0.025 - 0.005 * std::min(k, 3), lift = k == 4 ? 0.03 : 0;
      f.q_right = f.q_left = q;
      f.X_WG = Eigen::Translation3d(0, 0, 0.1 + lift) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
      f.X_WO = Eigen::Translation3d(0, 0, 0.03 + lift) * Eigen::Isometry3d::Identity();
      f.X_WN = {Eigen::Isometry3d(Eigen::Translation3d(0.06, 0, 0.03))};
      grasp.frames.push_back(f);
    }
  }
};

json view_data(const std::string& html) {
  std::smatch m;
  const std::regex data("<script type=\"application/json\">(.*?)</script>");
  EXPECT_TRUE(std::regex_search(html, m, data)) << html.substr(0, 200);
  return json::parse(m[1].str());
}

json mesh_table(const std::string& scripts) {
  const std::string open = "<script type=\"application/json\" id=\"glab-meshes\">";
  const std::size_t a = scripts.find(open);
  EXPECT_NE(a, std::string::npos);
  const std::size_t b = scripts.find("</script>", a);
  return json::parse(scripts.substr(a + open.size(), b - a - open.size()));
}

TEST(SceneViews, WithoutThreeJsOrFramesThereIsNoView) {
  Fixture s;
  Pictures pictures(s.db, 48, 36, false);
  SceneViews views(pictures);
  StoredKeyframes empty = s.grasp;
  empty.frames.clear();
  EXPECT_EQ(views.view(s.scene, s.fingers, empty, Camera{}, {}), "");
  EXPECT_EQ(views.scripts(), "");
  if (!scene_views_built()) GTEST_SKIP() << "built without three.js (GRIPPERLAB_THREE_DIR empty)";
  EXPECT_NE(views.view(s.scene, s.fingers, s.grasp, pictures.grasp_camera(s.scene, s.fingers, s.grasp), {0, 4}), "");
  EXPECT_EQ(views.count(), 1);
}

TEST(SceneViews, EachMeshGoesInOnceHoweverManyViewsAndFramesUseIt) {
  if (!scene_views_built()) GTEST_SKIP() << "built without three.js (GRIPPERLAB_THREE_DIR empty)";
  Fixture s;
  Pictures pictures(s.db, 48, 36, false);
  SceneViews views(pictures);
  views.view(s.scene, s.fingers, s.grasp, pictures.grasp_camera(s.scene, s.fingers, s.grasp), {0, 1, 2, 3, 4});
  views.view(s.scene, s.fingers, s.grasp, pictures.grasp_camera(s.scene, s.fingers, s.grasp), {0, 4});
  const std::string scripts = views.scripts();
  const json meshes = mesh_table(scripts);
  EXPECT_EQ(meshes.size(), 4u);  // the object (also the neighbour's), two fingers, the body
  for (const auto& [key, m] : meshes.items()) {
    std::size_t times = 0;
    for (std::size_t at = scripts.find(m.at("v").get<std::string>()); at != std::string::npos;
         at = scripts.find(m.at("v").get<std::string>(), at + 1))
      ++times;
    EXPECT_EQ(times, 1u) << key;
  }
  EXPECT_NE(scripts.find("id=\"glab-three\""), std::string::npos);
  EXPECT_NE(scripts.find("<script type=\"module\">"), std::string::npos);
}

TEST(SceneViews, TheVerticesAndFacesComeBackAsTheMeshsFloatsAndIndices) {
  if (!scene_views_built()) GTEST_SKIP() << "built without three.js (GRIPPERLAB_THREE_DIR empty)";
  Fixture s;
  Pictures pictures(s.db, 48, 36, false);
  SceneViews views(pictures);
  views.view(s.scene, s.fingers, s.grasp, pictures.grasp_camera(s.scene, s.fingers, s.grasp), {0});
  const json m = mesh_table(views.scripts()).at(s.scene["target"]["mesh"].get<std::string>());
  const std::vector<float> v = unpack<float>(m.at("v"));
  const std::vector<std::uint16_t> f = unpack<std::uint16_t>(m.at("f"));
  EXPECT_FALSE(m.at("wide").get<bool>());
  ASSERT_EQ(v.size(), 3 * s.object.vertices.size());
  ASSERT_EQ(f.size(), 3 * s.object.faces.size());
  for (std::size_t i = 0; i < s.object.vertices.size(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(v[3 * i + c], static_cast<float>(s.object.vertices[i][c]));
  for (std::size_t i = 0; i < s.object.faces.size(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(f[3 * i + c], s.object.faces[i][c]);
}

// Not drawing (the fuzzer's reports): the views and their meshes are written, the viewer's scripts are not.
TEST(SceneViews, WithoutDrawingThePageHasTheViewsButNotTheViewer) {
  if (!scene_views_built()) GTEST_SKIP() << "built without three.js (GRIPPERLAB_THREE_DIR empty)";
  Fixture s;
  Pictures pictures(s.db, 48, 36, false);
  SceneViews views(pictures, false);
  Camera camera;
  camera.eye = {0.25, -0.5, 0.75};
  const json data = view_data(views.view(s.scene, s.fingers, s.grasp, camera, {0, 4}));
  EXPECT_EQ(data.at("camera").at("eye"), json({0.25, -0.5, 0.75}));  // the filmstrip's camera, as given
  const std::string scripts = views.scripts();
  EXPECT_EQ(mesh_table(scripts).size(), 4u);
  EXPECT_EQ(scripts.find("id=\"glab-three\""), std::string::npos);
  EXPECT_EQ(scripts.find("<script type=\"module\">"), std::string::npos);
}

// A mesh without a face (a damaged or empty part) goes in as empty arrays.
TEST(SceneViews, AMeshWithoutVerticesOrFacesGoesInEmpty) {
  if (!scene_views_built()) GTEST_SKIP() << "built without three.js (GRIPPERLAB_THREE_DIR empty)";
  Fixture s;
  s.scene["target"]["mesh"] = s.db.put_mesh(TriangleMesh{});
  Pictures pictures(s.db, 48, 36, false);
  SceneViews views(pictures);
  views.view(s.scene, s.fingers, s.grasp, pictures.grasp_camera(s.scene, s.fingers, s.grasp), {0});
  const json m = mesh_table(views.scripts()).at(s.scene["target"]["mesh"].get<std::string>());
  EXPECT_EQ(m.at("v"), "");
  EXPECT_EQ(m.at("f"), "");
}

// The stored finger meshes are open (50 mm); closed to 20 mm, each finger has moved 15 mm towards the other along the
// gripper's x, and lifted with the gripper; the object and the gripper body move with their frames.
TEST(SceneViews, EachFrameHasTheBodiesWhereTheKeyframeHadThem) {
  if (!scene_views_built()) GTEST_SKIP() << "built without three.js (GRIPPERLAB_THREE_DIR empty)";
  Fixture s;
  Pictures pictures(s.db, 48, 36, false);
  SceneViews views(pictures);
  const std::vector<std::size_t> which = {0, 3, 4};
  const json data = view_data(views.view(s.scene, s.fingers, s.grasp, pictures.grasp_camera(s.scene, s.fingers, s.grasp), which));
  EXPECT_EQ(data.at("frames").size(), which.size());
  std::map<std::string, std::vector<json>> by_group;
  for (const json& b : data.at("bodies")) by_group[b.at("group")].push_back(b);
  ASSERT_EQ(by_group["table"].size(), 1u);
  EXPECT_EQ(by_group["table"][0].at("poses").size(), 1u);
  EXPECT_EQ(by_group["table"][0].at("box"), json({0.5, 0.2, 0.02}));
  ASSERT_EQ(by_group["object"].size(), 1u);
  ASSERT_EQ(by_group["neighbour"].size(), 1u);
  ASSERT_EQ(by_group["finger"].size(), 2u);
  ASSERT_EQ(by_group["body"].size(), 1u);
  const json& right = by_group["finger"][0].at("poses");
  const json& left = by_group["finger"][1].at("poses");
  ASSERT_EQ(right.size(), which.size());
  // G is turned half a turn about x: its x axis is the world's.
  const double close_x[] = {0, -0.015, -0.015}, lift[] = {0, 0, 0.03};
  for (std::size_t i = 0; i < which.size(); ++i) {
    EXPECT_NEAR(right[i][0].get<double>(), close_x[i], 1e-9) << i;
    EXPECT_NEAR(left[i][0].get<double>(), -close_x[i], 1e-9) << i;
    EXPECT_NEAR(right[i][2].get<double>(), 0.1 + lift[i], 1e-9) << i;
    EXPECT_NEAR(by_group["body"][0].at("poses")[i][2].get<double>(), 0.1 + lift[i], 1e-9) << i;
    EXPECT_NEAR(by_group["object"][0].at("poses")[i][2].get<double>(), 0.03 + lift[i], 1e-9) << i;
    EXPECT_NEAR(by_group["neighbour"][0].at("poses")[i][0].get<double>(), 0.06, 1e-9) << i;
    EXPECT_NEAR(std::abs(right[i][4].get<double>()), 1, 1e-6) << i;  // the quaternion's x: half a turn about x
    // The camera follows the object's centre: it rises with the lift.
    EXPECT_NEAR(data.at("follow")[i][2].get<double>(), lift[i], 1e-9) << i;
  }
}

}  // namespace
}  // namespace glab
