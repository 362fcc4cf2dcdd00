#include "report/detail/report_pictures.hpp"

#include <deque>

#include "geometry/errors.hpp"

namespace glab {

Rgb outcome_rgb(const std::string& outcome) {
  if (outcome == "success") return {0.18f, 0.62f, 0.27f};
  if (outcome == "interference") return {0.94f, 0.54f, 0.14f};
  if (outcome == "unstable") return {0.6f, 0.6f, 0.6f};
  return {0.83f, 0.24f, 0.2f};
}

std::vector<GripperPart> gripper_parts(const nlohmann::json& f, const Eigen::Isometry3d& X_WG, double q_right,
                                       double q_left) {
  const double open = f.at("opening").get<double>() / 2;
  return {{f.at("right_G"), X_WG * Eigen::Translation3d(q_right - open, 0, 0)},
          {f.at("left_G"), X_WG * Eigen::Translation3d(open - q_left, 0, 0)},
          {f.at("body_G"), X_WG}};
}

const TriangleMesh& Pictures::mesh(const std::string& key) {
  for (const auto& [k, m] : meshes_)
    if (k == key) return m;
  auto m = db_.mesh(key);
  if (!m) throw InputError(db_.path().string() + ": mesh " + key + " is missing from the database");
  meshes_.emplace_back(key, std::move(*m));
  return meshes_.back().second;
}

void Pictures::add_scene(const nlohmann::json& scene, std::vector<DrawItem>& items, bool neighbours) {
  auto box = [&](const nlohmann::json& b, Rgb color) {
    owned_.push_back(box_mesh({b.at("size").at(0).get<double>(), b.at("size").at(1).get<double>(), b.at("size").at(2).get<double>()}));
    items.push_back({nullptr, pose_from_json(b.at("X_WB")), color});
  };
  box(scene.at("table"), palette::table);
  items.push_back({nullptr, pose_from_json(scene.at("target").at("X_WO")), palette::object});
  items.back().mesh = &mesh(scene.at("target").at("mesh"));
  if (neighbours)
    for (const auto& n : scene.at("neighbours")) {
      items.push_back({nullptr, pose_from_json(n.at("X_WO")), palette::neighbour});
      items.back().mesh = &mesh(n.at("mesh"));
    }
  for (const auto& o : scene.at("obstacles")) box(o, palette::obstacle);
}

// Boxes were pushed into owned_ in the order their items were added with a null mesh.
std::vector<DrawItem> Pictures::with_meshes(const std::vector<DrawItem>& items) const {
  std::vector<DrawItem> drawn = items;
  std::size_t next = owned_.size();
  for (auto it = drawn.rbegin(); it != drawn.rend(); ++it)
    if (!it->mesh) it->mesh = &owned_[--next];
  return drawn;
}

std::string Pictures::shoot(const std::vector<DrawItem>& items, const Eigen::Vector3d& direction, std::size_t focus) {
  const std::vector<DrawItem> drawn = with_meshes(items);
  const std::vector<DrawItem> framed(drawn.begin(), focus ? drawn.begin() + static_cast<std::ptrdiff_t>(focus)
                                                          : drawn.end());
  const Camera camera = frame_items(framed, direction);
  const std::string uri = draw_ ? png_data_uri(render(drawn, camera, width_, height_)) : "";
  owned_.clear();
  return uri;
}

// Framed on the object and its neighbours; the table and obstacles show around them as context.
std::string Pictures::scene(const nlohmann::json& scene) {
  if (scene.is_null()) return "";
  std::vector<DrawItem> items;
  owned_.reserve(64);
  items.push_back({&mesh(scene.at("target").at("mesh")), pose_from_json(scene.at("target").at("X_WO")), palette::object});
  for (const auto& n : scene.at("neighbours")) items.push_back({&mesh(n.at("mesh")), pose_from_json(n.at("X_WO")), palette::neighbour});
  const std::size_t focus = items.size();
  add_scene(scene, items, false);
  items.erase(items.begin() + static_cast<std::ptrdiff_t>(focus) + 1);  // add_scene's second copy of the target
  return shoot(items, {-1, 1.3, -0.9}, focus);
}

void Pictures::add_gripper(const nlohmann::json& f, const Eigen::Isometry3d& X_WG, double q_right, double q_left,
                           Rgb color, std::vector<DrawItem>& items) {
  for (const GripperPart& p : gripper_parts(f, X_WG, q_right, q_left)) items.push_back({&mesh(p.mesh), p.X_WM, color});
}

namespace {
// The frame the keyframes' camera is set at: the close's start (or the first frame).
std::size_t camera_frame(const StoredKeyframes& grasp) {
  std::size_t ref = 0;
  for (std::size_t i = 0; i < grasp.frames.size(); ++i)
    if (grasp.frames[i].event == "close") ref = i;
  return ref;
}
}  // namespace

Camera Pictures::grasp_camera(const nlohmann::json& scene, const nlohmann::json& f, const StoredKeyframes& grasp) {
  const StoredFrame& r = grasp.frames.at(camera_frame(grasp));
  std::vector<DrawItem> focus = {{&mesh(scene.at("target").at("mesh")), r.X_WO, palette::object}};
  add_gripper(f, r.X_WG, r.q_right, r.q_left, palette::finger, focus);
  // Across the closing axis (x of G), so that the gap between the fingers shows: facing the fingertips, from above.
  const Eigen::Matrix3d R_WG = r.X_WG.linear();
  const Eigen::Vector3d down_y = R_WG.col(1).z() <= 0 ? R_WG.col(1) : Eigen::Vector3d(-R_WG.col(1));
  const Eigen::Vector3d look = 0.7 * down_y - R_WG.col(2) - 0.4 * Eigen::Vector3d::UnitZ();
  const Camera camera = frame_items(with_meshes(focus), look);
  owned_.clear();
  return camera;
}

Eigen::Vector3d Pictures::camera_follow(const nlohmann::json& scene, const StoredKeyframes& grasp, std::size_t k) {
  const Eigen::Vector3d c_O = mesh(scene.at("target").at("mesh")).bounding_box().center();
  return grasp.frames.at(k).X_WO * c_O - grasp.frames.at(camera_frame(grasp)).X_WO * c_O;
}

std::vector<std::string> Pictures::keyframes(const nlohmann::json& scene, const nlohmann::json& f,
                                             const StoredKeyframes& grasp, const Camera& base_camera,
                                             const std::vector<std::size_t>& which, int width, int height) {
  std::vector<std::string> uris;
  if (scene.is_null() || f.is_null() || grasp.frames.empty()) return uris;
  const Rgb c = outcome_rgb(grasp.outcome);
  for (std::size_t k : which) {
    const StoredFrame& fr = grasp.frames.at(k);
    std::vector<DrawItem> items;
    owned_.reserve(64);
    add_scene(scene, items, false);
    items[1].X_WM = fr.X_WO;
    const nlohmann::json& neighbours = scene.at("neighbours");
    for (std::size_t n = 0; n < neighbours.size() && n < fr.X_WN.size(); ++n)
      items.push_back({&mesh(neighbours[n].at("mesh")), fr.X_WN[n], palette::neighbour});
    add_gripper(f, fr.X_WG, fr.q_right, fr.q_left, c, items);
    Camera camera = base_camera;
    const Eigen::Vector3d follow = camera_follow(scene, grasp, k);
    camera.eye += follow;
    camera.target += follow;
    uris.push_back(draw_ ? png_data_uri(render(with_meshes(items), camera, width, height)) : "");
    owned_.clear();
  }
  return uris;
}

std::string Pictures::fingers(const nlohmann::json& f) {
  if (f.is_null()) return "";
  std::vector<DrawItem> items;
  owned_.reserve(4);
  items.push_back({&mesh(f.at("right_G")), Eigen::Isometry3d::Identity(), palette::finger});
  items.push_back({&mesh(f.at("left_G")), Eigen::Isometry3d::Identity(), palette::finger});
  items.push_back({&mesh(f.at("body_G")), Eigen::Isometry3d::Identity(), palette::base});
  // The gripper frame: z is the approach, x the closing axis; look from the side and below the tip.
  return shoot(items, {0.9, 0.8, -0.75});
}

std::string Pictures::targets(const nlohmann::json& scene, const std::vector<StoredGrasp>& grasps) {
  if (scene.is_null()) return "";
  const TriangleMesh& object = mesh(scene.at("target").at("mesh"));
  std::vector<DrawItem> items = {{&object, Eigen::Isometry3d::Identity(), {0.8f, 0.82f, 0.86f}}};
  // Each target as a needle along its approach, ending at the TCP, so targets inside the object's outline show.
  const double size = object.bounding_box().diagonal().norm();
  const double r = std::max(1e-3, size / 70), length = size * 0.35;
  std::size_t shown = 0;
  for (const StoredGrasp& g : grasps) {
    if (g.round != 0 || !g.record.contains("X_OG")) continue;
    const Eigen::Isometry3d X_OG = pose_from_json(g.record.at("X_OG"));
    Eigen::Isometry3d X_needle = X_OG;
    X_needle.translate(Eigen::Vector3d(0, 0, -length / 2));
    owned_.push_back(box_mesh({r * 0.6, r * 0.6, length}));
    items.push_back({nullptr, X_needle, outcome_rgb(g.outcome)});
    Eigen::Isometry3d X_tip = X_OG;
    X_tip.translate(Eigen::Vector3d(0, 0, -length));
    owned_.push_back(marker_mesh(r));
    items.push_back({nullptr, X_tip, outcome_rgb(g.outcome)});
    ++shown;
  }
  if (!shown) return "";
  return shoot(items, {-1, 1.2, -0.8});
}

std::string Pictures::gripper_at(const nlohmann::json& scene, const nlohmann::json& f, const StoredGrasp& g) {
  if (scene.is_null() || f.is_null() || !g.record.contains("X_OG")) return "";
  std::vector<DrawItem> items;
  owned_.reserve(64);
  add_scene(scene, items, true);
  const Eigen::Isometry3d X_WG = pose_from_json(scene.at("target").at("X_WO")) * pose_from_json(g.record.at("X_OG"));
  const Rgb c = outcome_rgb(g.outcome);
  items.push_back({&mesh(f.at("right_G")), X_WG, c});
  items.push_back({&mesh(f.at("left_G")), X_WG, c});
  items.push_back({&mesh(f.at("body_G")), X_WG, c});
  return shoot(items, {-1, 1.3, -0.9});
}

}  // namespace glab
