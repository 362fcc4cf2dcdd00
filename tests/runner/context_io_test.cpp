#include "runner/context_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "../test_support.hpp"

#include "geometry/errors.hpp"
#include "geometry/mesh_io.hpp"
#include "geometry/objects.hpp"
#include "geometry/shapes.hpp"

namespace glab {
namespace {

using test::kDeg;

SceneObject box() { return test::scene_object("box"); }

using test::error_of;

TEST(ContextIo, TaskFileWithACone) {
  const Task t = parse_task_yaml(
      "name: slanted\napproach: {axis: [1, 0, -1], half_angle: 20}\nuncertainty: {distribution: gaussian, position: "
      "0.003, angle: 8}\ninterference_limit: 1\n",
      "t.yaml");
  EXPECT_EQ(t.name, "slanted");
  EXPECT_EQ(t.approach, Task::Approach::cone);
  EXPECT_NEAR(t.cone_half_angle, 20 * kDeg, 1e-15);
  EXPECT_EQ(t.distribution, Task::Distribution::gaussian);
  EXPECT_NEAR(t.angle_spread, 8 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(t.interference_limit, 1);
  EXPECT_TRUE(t.allows(Eigen::Vector3d(1, 0, -1)));
  EXPECT_FALSE(t.allows(Eigen::Vector3d(0, 0, -1)));
}

// An axis of huge or tiny components is a direction like any other: its norm must not overflow or underflow.
TEST(ContextIo, ConeAxesOfExtremeMagnitudeAreTheirDirections) {
  for (const char* axis : {"[1e200, 1e200, 0]", "[1e-200, 1e-200, 0]", "[1.7e308, 1.7e308, 0]"}) {
    const Task t = parse_task_yaml(std::string("approach: {axis: ") + axis + ", half_angle: 10}\n", "t.yaml");
    EXPECT_NEAR(t.cone_axis_W.x(), std::sqrt(0.5), 1e-15) << axis;
    EXPECT_NEAR(t.cone_axis_W.y(), std::sqrt(0.5), 1e-15) << axis;
    EXPECT_TRUE(t.allows(Eigen::Vector3d(1, 1, 0))) << axis;
    EXPECT_FALSE(t.allows(Eigen::Vector3d(1, 0, 0))) << axis;  // 45 deg off a 10 deg cone
  }
  EXPECT_NE(error_of([] { parse_task_yaml("approach: {axis: [0, 0, 0]}\n", "t.yaml"); })
                .find("t.yaml:1: approach axis is zero"),
            std::string::npos);
}

TEST(ContextIo, BadTaskFilesNameLineKeyAndRule) {
  EXPECT_NE(error_of([] { parse_task_yaml("approach: side\napprach: top\n", "t.yaml"); })
                .find("t.yaml:2: unknown key 'apprach' in the task"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_task_yaml("approach: sideways\n", "t.yaml"); }).find("t.yaml:1: approach 'sideways'"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_task_yaml("uncertainty: {distribution: cauchy}\n", "t.yaml"); }).find("cauchy"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_task_yaml("approach_tolerance: 200\n", "t.yaml"); }).find("out of range"),
            std::string::npos);
  EXPECT_NE(error_of([] { load_task("sideways"); }).find("rule: all, top, side"), std::string::npos);
  EXPECT_NE(error_of([] { load_task("/nonexistent/task.yaml"); }).find("cannot open"), std::string::npos);
}

TEST(ContextIo, SceneFileWithNeighboursObstaclesAndFriction) {
  const Scene s = parse_scene_yaml(
      "name: cell\ntable: {size: [0.4, 0.3, 0.02]}\ntarget: {pose: standing, mass: 0.2}\n"
      "neighbours:\n  - {offset: [0.06, 0, 0]}\n  - {object: cylinder, pose: {position: [0, 0.1, 0]}}\n"
      "obstacles:\n  - {size: [0.1, 0.02, 0.1], position: [0, -0.08, 0.05], rpy: [0, 0, 90]}\n"
      "friction: {finger_object: 0.3}\ngripper: {base_size: [0.1, 0.08, 0.04], base_mass: 0.8}\n",
      "s.yaml", box());
  EXPECT_EQ(s.name, "cell");
  EXPECT_NEAR(s.table.X_WB.translation().z(), -0.01, 1e-15);
  EXPECT_NEAR(s.target.mass, 0.2, 0);
  EXPECT_NEAR(s.target.mesh->bounding_box().min().z() + s.target.X_WO.translation().z(), 0, 1e-12);  // standing
  ASSERT_EQ(s.neighbours.size(), 2u);
  EXPECT_NEAR(s.neighbours[0].X_WO.translation().x() - s.target.X_WO.translation().x(), 0.06, 1e-12);
  EXPECT_EQ(s.neighbours[1].name, "cylinder");
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_NEAR((s.obstacles[0].X_WB.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
  EXPECT_NEAR(s.friction.finger_object, 0.3, 0);
  EXPECT_NEAR(s.friction.object_table, 0.26, 0);  // the default kept
  EXPECT_NEAR(s.gripper_body.parts.at(0).size.x(), 0.1, 0);
  EXPECT_NEAR(s.gripper_body.mass, 0.8, 0);
}

// A scene's gripper file and a gripper's body mesh are found beside the file that names them, whatever the working
// directory: an experiment's set of files works from any folder.
TEST(ContextIo, FilesNamedInsideAFileAreRelativeToItsFolder) {
  const auto dir = test::temp_dir();
  std::filesystem::create_directories(dir / "cell" / "grippers");
  TriangleMesh housing = make_box(Eigen::Vector3d(0.06, 0.05, 0.04));
  for (Eigen::Vector3d& v : housing.vertices) v.z() -= 0.02;  // behind the jaws' mounting plane
  save_stl(housing, dir / "cell" / "grippers" / "housing.stl");
  std::ofstream(dir / "cell" / "grippers" / "g.yaml") << "body: {mesh: housing.stl, unit: m}\nmax_stroke: 0.06\n";
  std::ofstream(dir / "cell" / "scene.yaml") << "gripper: grippers/g.yaml\n";
  const std::string scene = (dir / "cell" / "scene.yaml").string();
  const Scene s = load_scene(scene, box(), {});
  ASSERT_TRUE(s.gripper_body.mesh);
  EXPECT_NEAR(s.gripper_body.mesh->bounding_box().sizes().x(), 0.06, 1e-8);  // STL keeps floats
  EXPECT_NEAR(s.gripper_body.max_stroke, 0.06, 0);
  const std::vector<std::string> files = scene_mesh_files("gripper: grippers/g.yaml\n", scene);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0], (dir / "cell" / "grippers" / "g.yaml").string());
  EXPECT_EQ(files[1], (dir / "cell" / "grippers" / "housing.stl").string());
}

TEST(ContextIo, BadSceneFilesNameLineKeyAndRule) {
  EXPECT_NE(error_of([&] { parse_scene_yaml("tabel: {}\n", "s.yaml", box()); }).find("s.yaml:1: unknown key 'tabel'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { parse_scene_yaml("table: {size: [1, 2]}\n", "s.yaml", box()); }).find("list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(error_of([&] { parse_scene_yaml("friction: {finger_object: -1}\n", "s.yaml", box()); })
                .find("'finger_object' = -1 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of([&] { parse_scene_yaml("target: {pose: floating}\n", "s.yaml", box()); }).find("floating"),
            std::string::npos);
  EXPECT_NE(error_of([&] { parse_scene_yaml("neighbours: [{object: nothing}]\n", "s.yaml", box()); })
                .find("'nothing'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { parse_scene_yaml("name: [\n", "s.yaml", box()); }).find("malformed YAML"),
            std::string::npos);
  // A box body is bounded as a cylinder is (2 m), and so is where it stands.
  EXPECT_NE(error_of([&] { parse_scene_yaml("gripper: {body: [{box: [1e12, 0.1, 0.1]}]}\n", "s.yaml", box()); })
                .find("s.yaml:1: gripper body box; rule: three lengths, each > 0 and <= 2 m"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              parse_scene_yaml("gripper: {body: [{box: [0.1, 0.1, 0.1], position: [0, 0, -1e9]}]}\n", "s.yaml", box());
            }).find("within 2 m"),
            std::string::npos);
}

// A body mesh without `unit:` is in metres (the default), and any error about it is one line naming the file.
TEST(ContextIo, ABodyMeshWithoutAUnitIsInMetres) {
  const auto dir = test::temp_dir();
  TriangleMesh housing = make_box(Eigen::Vector3d(60, 60, 60));  // a 60 mm cube written in mm
  for (Eigen::Vector3d& v : housing.vertices) v.z() -= 30;
  save_stl(housing, dir / "cube60mm.stl");
  std::ofstream(dir / "g.yaml") << "body: {mesh: cube60mm.stl}\n";
  const std::string err = error_of([&] { load_gripper((dir / "g.yaml").string()); });
  EXPECT_NE(err.find((dir / "g.yaml").string() + ":1: "), std::string::npos) << err;
  EXPECT_NE(err.find("0.5 m"), std::string::npos) << err;  // 60 m a side in metres: too large, and it says so
  std::ofstream(dir / "g.yaml") << "body: {mesh: cube60mm.stl, unit: mm}\n";
  EXPECT_NO_THROW(load_gripper((dir / "g.yaml").string()));
}

}  // namespace
}  // namespace glab
