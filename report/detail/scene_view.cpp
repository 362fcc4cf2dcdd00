#include "report/detail/scene_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "geometry/pose_json.hpp"
#include "report/svg_chart.hpp"

// Defined by the file report/CMakeLists.txt generates from three.js and report/web/view3d.js (cmake/embed_text.cmake);
// both three.js texts are "" when the program was built without it.
namespace glab::embedded {
extern const unsigned char three_module[];
extern const unsigned char orbit_controls[];
extern const unsigned char view3d[];
}  // namespace glab::embedded

namespace glab {
namespace {

using nlohmann::json;

std::string hex(const Rgb& c) {
  char buf[8];
  auto byte = [](float v) { return static_cast<unsigned>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

double rounded(double v) {  // 7 significant digits: 0.1 um on a 1 m scene, and a short text
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", v);
  return std::strtod(buf, nullptr);
}

json pose(const Eigen::Isometry3d& X) {  // x y z, then the quaternion w x y z
  const Eigen::Quaterniond q(X.linear());
  const Eigen::Vector3d& p = X.translation();
  return json::array({rounded(p.x()), rounded(p.y()), rounded(p.z()), rounded(q.w()), rounded(q.x()), rounded(q.y()),
                      rounded(q.z())});
}

json vec(const Eigen::Vector3d& v) { return json::array({rounded(v.x()), rounded(v.y()), rounded(v.z())}); }

template <class T>
std::string packed(const std::vector<T>& values) {
  std::string bytes(values.size() * sizeof(T), '\0');
  if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());  // an empty vector's data() may be null
  return base64(bytes);
}

// The text of a <script> element: "</" is written "<\/", which JSON and JavaScript strings read the same.
std::string script_text(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

const char* text(const unsigned char* embedded) { return reinterpret_cast<const char*>(embedded); }

}  // namespace

bool scene_views_built() { return embedded::three_module[0] != '\0'; }

std::string SceneViews::use_mesh(const std::string& key) {
  if (meshes_.count(key)) return key;
  const TriangleMesh& m = pictures_.mesh(key);
  std::vector<float> v;
  v.reserve(m.vertices.size() * 3);
  for (const Eigen::Vector3d& p : m.vertices)
    for (int i = 0; i < 3; ++i) v.push_back(static_cast<float>(p[i]));
  const bool wide = m.vertices.size() > 65535;
  std::vector<std::uint16_t> narrow_faces;
  std::vector<std::uint32_t> wide_faces;
  for (const auto& f : m.faces)
    for (int i : f) {
      if (wide) wide_faces.push_back(static_cast<std::uint32_t>(i));
      else narrow_faces.push_back(static_cast<std::uint16_t>(i));
    }
  meshes_[key] = {{"v", packed(v)}, {"f", wide ? packed(wide_faces) : packed(narrow_faces)}, {"wide", wide}};
  return key;
}

std::string SceneViews::view(const json& scene, const json& fingers, const StoredKeyframes& grasp,
                             const Camera& camera, const std::vector<std::size_t>& which) {
  if (!scene_views_built() || scene.is_null() || fingers.is_null() || grasp.frames.empty() || which.empty()) return "";
  json bodies = json::array();
  auto body = [&](const std::string& group, const Rgb& color, json poses) {
    bodies.push_back({{"group", group}, {"color", hex(color)}, {"poses", std::move(poses)}});
    return std::prev(bodies.end());
  };
  auto box = [&](const json& b, const std::string& group, const Rgb& color) {
    (*body(group, color, json::array({pose(pose_from_json(b.at("X_WB")))})))["box"] = b.at("size");
  };
  box(scene.at("table"), "table", palette::table);
  for (const json& o : scene.at("obstacles")) box(o, "table", palette::obstacle);
  const json& neighbours = scene.at("neighbours");
  json object = json::array(), follow = json::array(), times = json::array();
  std::vector<json> around(neighbours.size(), json::array()), parts(3, json::array());
  for (std::size_t k : which) {
    const StoredFrame& f = grasp.frames.at(k);
    object.push_back(pose(f.X_WO));
    for (std::size_t n = 0; n < neighbours.size(); ++n)
      around[n].push_back(pose(n < f.X_WN.size() ? f.X_WN[n] : pose_from_json(neighbours[n].at("X_WO"))));
    const std::vector<GripperPart> g = gripper_parts(fingers, f.X_WG, f.q_right, f.q_left);
    for (std::size_t i = 0; i < g.size(); ++i) parts[i].push_back(pose(g[i].X_WM));
    follow.push_back(vec(pictures_.camera_follow(scene, grasp, k)));
    times.push_back(rounded(f.t));
  }
  (*body("object", palette::object, object))["mesh"] = use_mesh(scene.at("target").at("mesh"));
  for (std::size_t n = 0; n < neighbours.size(); ++n)
    (*body("neighbour", palette::neighbour, around[n]))["mesh"] = use_mesh(neighbours[n].at("mesh"));
  const Rgb c = outcome_rgb(grasp.outcome);
  const std::vector<GripperPart> g = gripper_parts(fingers, grasp.frames.front().X_WG, 0, 0);
  for (std::size_t i = 0; i < g.size(); ++i)
    (*body(i < 2 ? "finger" : "body", i < 2 ? c : palette::base, parts[i]))["mesh"] = use_mesh(g[i].mesh);
  const json data = {{"bodies", bodies},
                     {"frames", times},
                     {"follow", follow},
                     {"camera", {{"eye", vec(camera.eye)}, {"target", vec(camera.target)}, {"fov_y", camera.fov_y}}}};
  ++count_;
  auto toggle = [](const char* group, const char* label) {
    return std::string("<label><input type=\"checkbox\" checked data-group=\"") + group + "\"> " + label + "</label>";
  };
  return "<div class=\"view3d\" hidden><canvas aria-label=\"3D view of the grasp: drag to orbit, scroll to zoom\">"
         "</canvas><div class=\"toggles\">3D: drag to turn, scroll to zoom, right-drag to pan; " +
         toggle("body", "gripper body") + toggle("neighbour", "neighbours") + toggle("table", "table") +
         "</div><script type=\"application/json\">" + script_text(data.dump()) + "</script></div>";
}

std::string SceneViews::scripts() const {
  if (!count_) return "";
  json meshes = json::object();
  for (const auto& [key, m] : meshes_) meshes[key] = m;
  const std::string data = "<script type=\"application/json\" id=\"glab-meshes\">" + script_text(meshes.dump()) + "</script>";
  if (!draw_) return data;
  return std::string("<script type=\"text/plain\" id=\"glab-three\">") + text(embedded::three_module) +
         "</script><script type=\"text/plain\" id=\"glab-orbit\">" + text(embedded::orbit_controls) + "</script>" +
         data + "<script type=\"module\">" + text(embedded::view3d) + "</script>";
}

}  // namespace glab
