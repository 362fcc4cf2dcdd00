// Internal to report: the snapshots a report shows, composed from the geometry the runner stored with each cell
// (its "scene" and "fingers" JSON, meshes in the database).
#pragma once

#include <deque>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "results/results_db.hpp"
#include "report/snapshot.hpp"

namespace glab {

Rgb outcome_rgb(const std::string& outcome);

// The colours of the report's pictures and 3D views.
namespace palette {
inline constexpr Rgb table{0.80f, 0.74f, 0.62f}, object{0.35f, 0.55f, 0.85f}, neighbour{0.62f, 0.68f, 0.78f},
    obstacle{0.45f, 0.45f, 0.45f}, finger{0.85f, 0.55f, 0.25f}, base{0.5f, 0.5f, 0.55f};
}  // namespace palette

// The gripper's three meshes (the fingers' "right_G", "left_G" and "body_G" keys) where they are with G at X_WG and
// each finger at its distance q from G's z axis: the stored fingers are open, each at half the opening from the axis,
// the right one on +x.
struct GripperPart {
  std::string mesh;
  Eigen::Isometry3d X_WM;
};
std::vector<GripperPart> gripper_parts(const nlohmann::json& fingers, const Eigen::Isometry3d& X_WG, double q_right,
                                       double q_left);

class Pictures {
 public:
  // draw false: the meshes are read and every picture framed, but none drawn (each URI is "").
  Pictures(const ResultsDb& db, int width, int height, bool draw = true)
      : db_(db), width_(width), height_(height), draw_(draw) {}
  int width() const { return width_; }  // of every picture but the filmstrips' (two thirds of it)
  int height() const { return height_; }
  // Each returns a PNG data URI, or "" when the cell has no geometry stored.
  std::string scene(const nlohmann::json& scene);
  std::string fingers(const nlohmann::json& fingers);
  // The grasp targets of an evaluation on the object (its frame), coloured by outcome.
  std::string targets(const nlohmann::json& scene, const std::vector<StoredGrasp>& grasps);
  // The open gripper at one grasp (X_WG = X_WO X_OG), coloured by its outcome, in its scene.
  std::string gripper_at(const nlohmann::json& scene, const nlohmann::json& fingers, const StoredGrasp& grasp);
  // Frames `which` of a grasp's keyframes, every body where the simulation had it and the fingers at their openings,
  // at width x height. The camera is the grasp's (grasp_camera: one direction and distance) and follows the object.
  std::vector<std::string> keyframes(const nlohmann::json& scene, const nlohmann::json& fingers,
                                     const StoredKeyframes& grasp, const Camera& camera,
                                     const std::vector<std::size_t>& which, int width, int height);
  // The keyframes' camera: across the closing axis, from above, framed on the object and the gripper as they were
  // when the close began. At frame k it is moved by camera_follow: it follows the object's centre.
  Camera grasp_camera(const nlohmann::json& scene, const nlohmann::json& fingers, const StoredKeyframes& grasp);
  Eigen::Vector3d camera_follow(const nlohmann::json& scene, const StoredKeyframes& grasp, std::size_t k);
  // A mesh of the database, read once.
  const TriangleMesh& mesh(const std::string& key);

 private:
  void add_scene(const nlohmann::json& scene, std::vector<DrawItem>& items, bool neighbours);
  void add_gripper(const nlohmann::json& fingers, const Eigen::Isometry3d& X_WG, double q_right, double q_left,
                   Rgb color, std::vector<DrawItem>& items);
  // Draws `items` framed on the first `focus` of them (all when 0).
  std::string shoot(const std::vector<DrawItem>& items, const Eigen::Vector3d& direction, std::size_t focus = 0);
  std::vector<DrawItem> with_meshes(const std::vector<DrawItem>& items) const;
  const ResultsDb& db_;
  int width_, height_;
  bool draw_;
  std::deque<std::pair<std::string, TriangleMesh>> meshes_;  // references stay valid as it grows
  std::vector<TriangleMesh> owned_;  // boxes and markers made here
};

}  // namespace glab
