#include "runner/design_sheets.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "geometry/errors.hpp"
#include "geometry/finger_mount.hpp"
#include "geometry/mass_properties.hpp"
#include "runner/context_io.hpp"
#include "runner/design_io.hpp"
#include "tests/test_support.hpp"

namespace glab {
namespace {

using nlohmann::json;

FingerDesign cutout() {
  FingerDesign d;
  d.name = "v60";
  d.cut_depth = 0.008;
  d.cut_angle = std::numbers::pi / 3;  // 60 degrees
  d.cut_tilt = 0.1;
  return d;
}

// The shipped example gripper's: a 44 x 35 x 6 mm plate with two counterbored 4.5 mm holes and a locating step.
FingerMount plate() {
  return load_gripper(std::string(GRIPPERLAB_SOURCE_DIR) + "/experiments/grippers/example.yaml").mount;
}

StoredCell cell(const std::string& key, const std::string& design, const json& definition) {
  StoredCell c;
  c.key = key;
  c.experiment = "e";
  c.study = "evaluate";
  c.object = "rotorcap";
  c.task = "side";
  c.design = design;
  c.definition = definition;
  c.result = json::object();
  return c;
}

json definition(const FingerDesign& d, const json& fingers, bool molded = false) {
  return {{"design", design_to_json(d)},
          {"fingers", fingers},
          {"context", {{"molded", molded}, {"stress_limit", 3e7}, {"volume_limit_cm3", 80.0}}}};
}

// A sheet per design, in SI from the stored user units (degrees), with the mount its fingers were bolted on with and
// the task's limits; the design's second cell adds no sheet, and a molded design has none.
TEST(DesignSheets, OnePerDesignWithItsStoredParametersMountAndLimits) {
  ResultsDb db(test::temp_dir() / "s.sqlite");
  const FingerDesign d = cutout();
  const json fingers = {{"opening", 0.05}, {"mount", mount_to_json(plate())}};
  db.put_cell(cell("k1", "v60", definition(d, fingers)), {});
  db.put_cell(cell("k2", "v60", definition(d, fingers)), {});
  db.put_cell(cell("k3", "molded", definition(FingerDesign{}, {{"opening", 0.05}}, true)), {});
  db.put_experiment("e", "text", {"k1", "k2", "k3"});
  const std::vector<DesignSheet> sheets = design_sheets(db, "e");
  ASSERT_EQ(sheets.size(), 1u);
  const DesignSheet& s = sheets[0];
  EXPECT_EQ(s.design.name, "v60");
  EXPECT_NEAR(s.design.cut_angle, std::numbers::pi / 3, 1e-12);
  EXPECT_NEAR(s.design.cut_tilt, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(s.design.cut_depth, 0.008);
  EXPECT_DOUBLE_EQ(s.design.length, d.length);
  EXPECT_EQ(s.mount.holes, plate().holes);
  EXPECT_EQ(s.mount.holes.size(), 2u);
  EXPECT_DOUBLE_EQ(s.mount.counterbore_depth, 0.003);
  EXPECT_DOUBLE_EQ(s.limits.stress_limit, 3e7);
  EXPECT_DOUBLE_EQ(s.limits.max_volume, 80e-6);
  // The volume counts the mount: the 44 x 35 x 6 mm plate less two holes, 4.5 mm through 3 mm and counterbored 8 mm
  // for the other 3, plus the 10 x 20 x 2 mm step. The holes are 32-gons, 0.6 % less area than their circles.
  const double plate = 0.044 * 0.035 * 0.006 -
                       2 * std::numbers::pi * (0.00225 * 0.00225 * 0.003 + 0.004 * 0.004 * 0.003) + 0.01 * 0.02 * 0.002;
  EXPECT_NEAR(s.feasibility.volume - signed_volume(make_finger_mesh(s.design)), plate, 0.002 * plate);
  EXPECT_GT(s.feasibility.max_stress, 0);
}

TEST(DesignSheets, ADamagedStoredDesignIsRefusedNamingTheCell) {
  ResultsDb db(test::temp_dir() / "s.sqlite");
  json def = definition(cutout(), {{"opening", 0.05}});
  def["design"].erase("cut_angle");
  db.put_cell(cell("k1", "v60", def), {});
  db.put_experiment("e", "text", {"k1"});
  try {
    design_sheets(db, "e");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cell k1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace glab
