// Internal to runner: the cache keys of cells and evaluations and what goes into them. A key is the content hash
// of every input its result depends on: the simulation version, the object's mesh, the task and scene files (with
// every mesh they name), the nominal grasp, the limits, the design's parameters and the study's settings.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/finger.hpp"
#include "geometry/gripper_body.hpp"
#include "geometry/scene.hpp"
#include "runner/experiment.hpp"

namespace glab {

// A built-in's name, or "file:" and the hash of the file's text.
std::string content_of(const std::string& name_or_path, const std::string& what);
// A built-in scene's name, or the hash of the scene file's text and of the bytes of every mesh file it names.
std::string scene_content_of(const std::string& name_or_path);
// A design's parameters (its name left out), and their hash.
nlohmann::json design_parameters(const FingerDesign& d);
std::string design_key(const FingerDesign& d);
// The study's settings that its results depend on.
nlohmann::json study_json(const StudyDef& s);

// Keys of cells and their inputs, computed without building any scene (each object and scene loaded and checked
// once, so that bad input fails before anything runs).
class KeyMaker {
 public:
  explicit KeyMaker(const Experiment& e);
  // Every input of a cell's evaluations except the design and study: object content, task, scene, nominal grasp;
  // for a family, {"members": [each member's]}.
  nlohmann::json context(const Cell& c);
  std::string cell_key(const Cell& c, const nlohmann::json& context) const;

 private:
  nlohmann::json member_context(const ObjectDef& object, const TaskDef& task, const DesignDef& design);
  struct Loaded {
    std::string hash;
    SceneObject target;
    std::map<std::string, GripperBody> bodies;  // per scene checked
  };
  const Experiment& e_;
  std::map<std::string, Loaded> objects_;
};

}  // namespace glab
