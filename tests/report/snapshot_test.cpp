// Off-screen snapshots: the object's pixels are where the camera should see it, the rest is background; PNG and
// base64 encodings are the standard ones.
#include "report/snapshot.hpp"

#include <gtest/gtest.h>

namespace glab {
namespace {

bool is(const Rgb& a, const Rgb& b, float tol = 0.02f) {
  return std::abs(a.r - b.r) < tol && std::abs(a.g - b.g) < tol && std::abs(a.b - b.b) < tol;
}

TEST(Snapshot, ABoxAppearsWhereItsCornersProject) {
  const TriangleMesh box = box_mesh({0.1, 0.1, 0.1});
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() << 0.2, 0, 0;  // off the image centre
  const std::vector<DrawItem> items = {{&box, X_WB, {0.9f, 0.1f, 0.1f}}};
  Camera camera;
  camera.eye = {0.2, -1, 0};
  camera.target = {0, 0, 0};
  const int w = 200, h = 150;
  const Image img = render(items, camera, w, h, {1, 1, 1});
  ASSERT_EQ(img.rgba.size(), static_cast<std::size_t>(w * h * 4));
  // The box's front face spans x 0.15..0.25, z -0.05..0.05 at y = -0.05; its centre must be box-coloured, lit
  // (reddish, not background), and a point well outside its projection must be background.
  const Eigen::Vector2d centre = project(camera, w, h, {0.2, -0.05, 0});
  const Rgb c = img.pixel(static_cast<int>(centre.x()), static_cast<int>(centre.y()));
  EXPECT_GT(c.r, 0.3f);
  EXPECT_LT(c.g, 0.3f * c.r + 0.05f);
  const Eigen::Vector2d outside = project(camera, w, h, {-0.2, -0.05, 0});
  EXPECT_TRUE(is(img.pixel(static_cast<int>(outside.x()), static_cast<int>(outside.y())), {1, 1, 1}));
  // Its projected edges bound the coloured pixels: just inside is box, just outside is background.
  const Eigen::Vector2d right = project(camera, w, h, {0.25, -0.05, 0});
  EXPECT_FALSE(is(img.pixel(static_cast<int>(right.x()) - 2, static_cast<int>(right.y())), {1, 1, 1}));
  EXPECT_TRUE(is(img.pixel(static_cast<int>(right.x()) + 2, static_cast<int>(right.y())), {1, 1, 1}));
  // The eye is at the same x as the box, so the box's centre lands right of the image centre by its offset.
  EXPECT_GT(centre.x(), w / 2.0 - 1);
}

TEST(Snapshot, FramingKeepsEveryVertexInView) {
  const TriangleMesh box = box_mesh({0.3, 0.05, 0.02});
  const std::vector<DrawItem> items = {{&box, Eigen::Isometry3d::Identity(), {}}};
  const Camera c = frame_items(items, {-1, 1, -0.7});
  for (const auto& v : box.vertices) {
    const Eigen::Vector2d p = project(c, 300, 200, v);
    EXPECT_GT(p.x(), 0);
    EXPECT_LT(p.x(), 300);
    EXPECT_GT(p.y(), 0);
    EXPECT_LT(p.y(), 200);
  }
  const Image img = render(items, c, 300, 200);
  std::size_t coloured = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 300; ++x) coloured += is(img.pixel(x, y), {1, 1, 1}) ? 0 : 1;
  EXPECT_GT(coloured, 300u * 200 / 20);  // not blank: the box fills a visible part of the frame
}

TEST(Snapshot, PngAndBase64AreTheStandardEncodings) {
  EXPECT_EQ(base64("Man"), "TWFu");
  EXPECT_EQ(base64("Ma"), "TWE=");
  EXPECT_EQ(base64("M"), "TQ==");
  EXPECT_EQ(base64(""), "");
  Image img;
  img.width = 3;
  img.height = 2;
  img.rgba.assign(24, 128);
  const std::string png = encode_png(img);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png_data_uri(img).rfind("data:image/png;base64,iVBORw0KGgo", 0), 0u);
}

}  // namespace
}  // namespace glab
