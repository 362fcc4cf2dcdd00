// Off-screen 3D snapshots (OSMesa: no display, no GPU): flat-shaded triangle meshes under one headlight and a fill
// light, a perspective camera, PNG output for embedding in HTML.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace glab {

struct Rgb {
  float r = 0.7f, g = 0.7f, b = 0.7f;
};

struct DrawItem {
  const TriangleMesh* mesh = nullptr;
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();  // the mesh's frame in the world
  Rgb color;
};

struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d(0.5, -0.5, 0.4);
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov_y = 0.5;  // rad
};

// Looks from `direction` (towards the target) at the bounding sphere of every item, far enough to see it whole.
Camera frame_items(const std::vector<DrawItem>& items, const Eigen::Vector3d& direction, double fov_y = 0.5);

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;  // rows top to bottom
  Rgb pixel(int x, int y) const;
};

// Throws std::runtime_error when OSMesa cannot make a context.
Image render(const std::vector<DrawItem>& items, const Camera& camera, int width, int height,
             Rgb background = {1, 1, 1});

// Where a world point lands in the image (pixels, y down), as render() projects it.
Eigen::Vector2d project(const Camera& camera, int width, int height, const Eigen::Vector3d& p_W);

std::string encode_png(const Image& image);           // the PNG file's bytes
std::string png_data_uri(const Image& image);         // "data:image/png;base64,..."
std::string base64(const std::string& bytes);

// Small shapes for markers and boxes.
TriangleMesh box_mesh(const Eigen::Vector3d& size);   // centred at the origin
TriangleMesh marker_mesh(double radius);              // an octahedron at the origin

}  // namespace glab
