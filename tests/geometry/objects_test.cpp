#include "geometry/objects.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../test_support.hpp"
#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/shapes.hpp"

namespace glab {
namespace {

// The rotor cap's profile as a solid of revolution (mm): flange, cone, cylinder, cone, cylinder.
double rotorcap_analytic_volume_cm3() {
  auto cyl = [](double r, double h) { return r * r * h; };
  auto cone = [](double r1, double r2, double h) { return h * (r1 * r1 + r1 * r2 + r2 * r2) / 3; };
  const double mm3 = std::numbers::pi * (cyl(22.5, 2.5) + cone(22.5, 17.5, 5) + cyl(17.5, 12.5) +
                                         cone(17.5, 15, 15) + cyl(15, 80));
  return mm3 * 1e-3;
}

TEST(Objects, EveryBuiltinIsClosedAndOutward) {
  for (const auto& name : builtin_object_names()) {
    const ResolvedObject obj = resolve_object(name);
    EXPECT_TRUE(obj.builtin);
    EXPECT_TRUE(count_edges(obj.mesh).closed_manifold()) << name;
    EXPECT_GT(signed_volume(obj.mesh), 0) << name;
    EXPECT_NEAR(obj.mesh.bounding_box().min().z(), 0.0, 1e-12) << name << " stands on z = 0";
  }
}

TEST(Objects, BuiltinRotorcapWithinHalfAPercentOfTheSolidOfRevolution) {
  const double v = signed_volume(resolve_object("rotorcap").mesh) * 1e6;
  EXPECT_NEAR(v / rotorcap_analytic_volume_cm3(), 1.0, 5e-3);
  // Exactly the 64-gon version of it.
  EXPECT_NEAR(v, rotorcap_analytic_volume_cm3() * 64 * std::sin(2 * std::numbers::pi / 64) / (2 * std::numbers::pi),
              1e-9);
}

TEST(Objects, OriginalRotorcapMeshMatchesTheProfile) {
  const auto path = test::shared_object("rotorcap.stl");
  GLAB_REQUIRE_SHARED(path);
  const ResolvedObject obj = resolve_object(path.string());
  EXPECT_FALSE(obj.builtin);
  EXPECT_TRUE(obj.report.closed);
  EXPECT_EQ(obj.mesh.triangle_count(), 684u);
  const double v = signed_volume(obj.mesh) * 1e6;
  EXPECT_NEAR(v, 91.0, 0.05);                                 // the reference's 91.0 cm^3
  EXPECT_NEAR(v / rotorcap_analytic_volume_cm3(), 1.0, 5e-3);  // and the analytic solid
}

TEST(Objects, HousingHasItsDesignedExtent) {
  const Eigen::Vector3d size = resolve_object("housing").mesh.bounding_box().sizes() * 1e3;
  EXPECT_NEAR(size.x(), 106.0, 1e-9);
  EXPECT_NEAR(size.y(), 104.0, 1e-9);
  EXPECT_NEAR(size.z(), 40.0, 1e-9);
}

TEST(Objects, UnknownNameIsAClearError) {
  try {
    resolve_object("rotorcup");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'rotorcup'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("rotorcap"), std::string::npos);
  }
}


TEST(Objects, APartIsSimulatedWhenClosedSolidAndAtMostHalfAMetre) {
  ResolvedObject part = resolve_object("box");
  EXPECT_EQ(test::error_of([&] { require_simulatable(part); }), "");
  part.mesh = make_box(Eigen::Vector3d(0.5, 0.5, 0.04));  // the largest: 0.5 m on a side
  EXPECT_EQ(test::error_of([&] { require_simulatable(part); }), "");
  part.name = "plate.stl";
  part.mesh = make_box(Eigen::Vector3d(0.501, 0.2, 0.04));
  EXPECT_EQ(test::error_of([&] { require_simulatable(part); }),
            "object plate.stl: the part measures 0.501 x 0.2 x 0.04 m; rule: at most 0.5 m on each side");
  part.mesh = make_box(Eigen::Vector3d(50e-6, 50e-6, 50e-6));
  EXPECT_NE(test::error_of([&] { require_simulatable(part, "neighbour"); })
                .find("neighbour plate.stl: the mesh encloses 1.25e-13 m^3"), std::string::npos);
  part.mesh = make_box(Eigen::Vector3d(0.01, 0.01, 0.01));
  part.report.closed = false;
  EXPECT_NE(test::error_of([&] { require_simulatable(part); }).find("not closed after repair"), std::string::npos);
}

}  // namespace
}  // namespace glab
