#include "report/snapshot.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <png.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "geometry/errors.hpp"

namespace glab {
namespace {

Eigen::Matrix4d look_at(const Camera& c) {
  const Eigen::Vector3d f = (c.target - c.eye).normalized();
  Eigen::Vector3d s = f.cross(c.up);
  if (s.norm() < 1e-9) s = f.cross(Eigen::Vector3d::UnitY());  // looking straight along `up`
  s.normalize();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(c.eye);
  m(1, 3) = -u.dot(c.eye);
  m(2, 3) = f.dot(c.eye);
  return m;
}

struct Depths {
  double near, far;
};
Depths depths(const Camera& c) {
  const double d = (c.target - c.eye).norm();
  return {std::max(1e-4, d * 0.05), d * 20};
}

Eigen::Matrix4d perspective(const Camera& c, double aspect) {
  const auto [n, f] = depths(c);
  const double t = 1 / std::tan(c.fov_y / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1;
  return m;
}

void write_png_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

}  // namespace

Rgb Image::pixel(int x, int y) const {
  GLAB_ASSERT(x >= 0 && x < width && y >= 0 && y < height);
  const unsigned char* p = &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4];
  return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f};
}

Camera frame_items(const std::vector<DrawItem>& items, const Eigen::Vector3d& direction, double fov_y) {
  Eigen::AlignedBox3d box;
  for (const DrawItem& it : items)
    for (const Eigen::Vector3d& v : it.mesh->vertices) box.extend(it.X_WM * v);
  Camera c;
  c.fov_y = fov_y;
  if (box.isEmpty()) return c;
  c.target = box.center();
  const double radius = std::max(0.5 * box.diagonal().norm(), 1e-3);
  c.eye = c.target - direction.normalized() * (radius / std::sin(fov_y / 2) * 1.05);
  return c;
}

namespace {

// One off-screen context per thread, made at its first picture: making a context costs llvmpipe its shader
// compilation, tens of ms, more than a small picture's drawing. Each picture sets all the state it draws with.
struct ThreadContext {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  ThreadContext() {
    if (!ctx) throw std::runtime_error("OSMesa: cannot create an off-screen context");
  }
  ~ThreadContext() { OSMesaDestroyContext(ctx); }
  ThreadContext(const ThreadContext&) = delete;
  ThreadContext& operator=(const ThreadContext&) = delete;
};

ThreadContext& thread_context() {
  thread_local ThreadContext context;
  return context;
}

}  // namespace

Image render(const std::vector<DrawItem>& items, const Camera& camera, int width, int height, Rgb background) {
  GLAB_ASSERT(width > 0 && height > 0);
  Image img;
  img.width = width;
  img.height = height;
  std::vector<unsigned char> buffer(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  if (!OSMesaMakeCurrent(thread_context().ctx, buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw std::runtime_error("OSMesa: cannot bind the off-screen buffer");
  glViewport(0, 0, width, height);
  glClearColor(background.r, background.g, background.b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4d P = perspective(camera, static_cast<double>(width) / height);
  glLoadMatrixd(P.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  // Lights in eye coordinates: a headlight and a fill from above left.
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  const GLfloat head[] = {0, 0, 1, 0}, fill[] = {-0.5f, 1, 0.3f, 0};
  const GLfloat strong[] = {0.65f, 0.65f, 0.65f, 1}, weak[] = {0.35f, 0.35f, 0.35f, 1}, ambient[] = {0.25f, 0.25f, 0.25f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, head);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, strong);
  glLightfv(GL_LIGHT1, GL_POSITION, fill);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, weak);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_FLAT);
  const Eigen::Matrix4d V = look_at(camera);
  glLoadMatrixd(V.data());
  for (const DrawItem& it : items) {
    // The mesh goes in its own frame, X_WM on the model-view stack: GL transforms the vertices, and GL_NORMALIZE
    // keeps the (rigidly turned) normals unit.
    glPushMatrix();
    const Eigen::Matrix4d M = it.X_WM.matrix();
    glMultMatrixd(M.data());
    glColor3f(it.color.r, it.color.g, it.color.b);
    glBegin(GL_TRIANGLES);
    const TriangleMesh& m = *it.mesh;
    const double* v = m.vertices.empty() ? nullptr : m.vertices.front().data();
    for (const std::array<int, 3>& t : m.faces) {
      const double *a = v + 3 * t[0], *b = v + 3 * t[1], *c = v + 3 * t[2];
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      glNormal3d(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]);
      glVertex3dv(a);
      glVertex3dv(b);
      glVertex3dv(c);
    }
    glEnd();
    glPopMatrix();
  }
  glFinish();
  // OSMesa's rows run bottom to top.
  img.rgba.resize(buffer.size());
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(&buffer[static_cast<std::size_t>(height - 1 - y) * row], row, &img.rgba[static_cast<std::size_t>(y) * row]);
  return img;
}

Eigen::Vector2d project(const Camera& camera, int width, int height, const Eigen::Vector3d& p_W) {
  const Eigen::Vector4d clip =
      perspective(camera, static_cast<double>(width) / height) * look_at(camera) * p_W.homogeneous();
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  return {(ndc.x() + 1) / 2 * width, (1 - ndc.y()) / 2 * height};
}

std::string encode_png(const Image& image) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng: out of memory");
  }
  std::string out;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng: cannot encode the image");
  }
  png_set_write_fn(png, &out, write_png_bytes, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, &image.rgba[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) * 4]);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* const table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string png_data_uri(const Image& image) { return "data:image/png;base64," + base64(encode_png(image)); }

TriangleMesh box_mesh(const Eigen::Vector3d& size) {
  TriangleMesh m;
  const Eigen::Vector3d h = size / 2;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
  // Counter-clockwise from outside.
  m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TriangleMesh marker_mesh(double r) {
  TriangleMesh m;
  m.vertices = {{r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}};
  m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

}  // namespace glab
