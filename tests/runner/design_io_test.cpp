#include "runner/design_io.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "geometry/errors.hpp"

#include "../test_support.hpp"

namespace glab {
namespace {

using test::kDeg;

std::string design_error_of(const std::string& yaml) {
  try {
    parse_design_yaml(yaml, "d.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DesignIo, ReadsParametersAndConvertsDegreesOnce) {
  const FingerDesign d = parse_design_yaml("name: c\ncut_depth: 0.02\ncut_angle: 90\ncut_tilt: -15\n", "d.yaml");
  EXPECT_EQ(d.name, "c");
  EXPECT_DOUBLE_EQ(d.cut_depth, 0.02);
  EXPECT_DOUBLE_EQ(d.cut_angle, 90 * kDeg);
  EXPECT_DOUBLE_EQ(d.cut_tilt, -15 * kDeg);
  EXPECT_DOUBLE_EQ(d.length, FingerDesign{}.length);  // untouched parameters keep their defaults
}

TEST(DesignIo, YamlRoundTrip) {
  FingerDesign d;
  d.name = "round trip";
  d.chamfer_depth = 0.3;
  d.cut_angle = 33.3 * kDeg;
  d.force = 12.5;
  const FingerDesign back = parse_design_yaml(design_to_yaml(d), "rt.yaml");
  for (const auto& p : finger_parameters()) EXPECT_NEAR(back.*(p.field), d.*(p.field), 1e-12) << p.name;
  EXPECT_EQ(back.name, d.name);
}

TEST(DesignIo, BadFilesNameFileLineKeyAndRule) {
  EXPECT_NE(design_error_of("length: 0.1\nlenght: 0.2\n").find("d.yaml:2: unknown key 'lenght'"), std::string::npos);
  EXPECT_NE(design_error_of("length: 0.1\nlenght: 0.2\n").find("did you mean 'length'"), std::string::npos);
  EXPECT_NE(design_error_of("width: wide\n").find("d.yaml:1: key 'width': 'wide' is not a number"), std::string::npos);
  EXPECT_NE(design_error_of("width: [1, 2]\n").find("key 'width'"), std::string::npos);
  EXPECT_NE(design_error_of("length: [0.1\n").find("malformed YAML"), std::string::npos);
  EXPECT_NE(design_error_of("").find("empty"), std::string::npos);
  EXPECT_NE(design_error_of("- 1\n- 2\n").find("must be a map"), std::string::npos);
  EXPECT_NE(design_error_of("length: 100\n").find("d.yaml: length = 100 m is out of range"), std::string::npos);
  EXPECT_NE(design_error_of("tcp_offset: 0.3\n").find("tcp_offset = 0.3 m is not less than length"), std::string::npos);
}

TEST(DesignIo, MissingFileIsAClearError) {
  EXPECT_THROW(load_design_file("/nonexistent/design.yaml"), InputError);
}

TEST(DesignIo, OverridesUseUserUnits) {
  FingerDesign d;
  apply_override(d, "chamfer_angle=30");
  apply_override(d, "length=0.08");
  EXPECT_DOUBLE_EQ(d.chamfer_angle, 30 * kDeg);
  EXPECT_DOUBLE_EQ(d.length, 0.08);
  EXPECT_THROW(apply_override(d, "lenght=1"), InputError);
  EXPECT_THROW(apply_override(d, "length"), InputError);
  EXPECT_THROW(apply_override(d, "length=abc"), InputError);
  EXPECT_THROW(apply_override(d, "length=0.1x"), InputError);
}

TEST(DesignIo, JsonCarriesUserUnits) {
  FingerDesign d;
  d.cut_angle = 90 * kDeg;
  const auto j = design_to_json(d);
  EXPECT_DOUBLE_EQ(j["cut_angle"].get<double>(), 90.0);
  EXPECT_EQ(j.size(), 13u);  // name and the 12 parameters
}

}  // namespace
}  // namespace glab
