// Internal to report: the interactive 3D view of each representative grasp (three.js; the viewer is
// report/web/view3d.js). A view is the scene, the object, its neighbours and the finger pair at each frame of the
// grasp's filmstrip, on the filmstrip's slider. Meshes go into the page once however many views and frames use them,
// as float32 vertices and 16- or 32-bit indices; each frame adds only the bodies' poses.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "report/detail/report_pictures.hpp"

namespace glab {

// False when the program was built without three.js (GRIPPERLAB_THREE_DIR empty): the report then has no 3D views.
bool scene_views_built();

class SceneViews {
 public:
  // draw false (ReportOptions::draw): each view and the meshes are still written, but not the viewer's scripts.
  explicit SceneViews(Pictures& pictures, bool draw = true) : pictures_(pictures), draw_(draw) {}
  // The view of frames `which` of a grasp, to sit in its filmstrip's figure, seen first from `camera` (the
  // filmstrip's, Pictures::grasp_camera); "" when there are no views or no frames.
  std::string view(const nlohmann::json& scene, const nlohmann::json& fingers, const StoredKeyframes& grasp,
                   const Camera& camera, const std::vector<std::size_t>& which);
  // What every view needs, once at the end of the page: the meshes, and (when drawing) three.js, its orbit controls
  // and the viewer. "" when no view was made.
  std::string scripts() const;
  int count() const { return count_; }

 private:
  std::string use_mesh(const std::string& key);
  Pictures& pictures_;
  bool draw_;
  std::map<std::string, nlohmann::json> meshes_;  // key: {"v": base64 float32 xyz, "f": base64 indices, "wide"}
  int count_ = 0;
};

}  // namespace glab
