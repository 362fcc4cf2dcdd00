// Helpers shared by the tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "geometry/errors.hpp"
#include "geometry/objects.hpp"
#include "geometry/scene.hpp"

// Whether this build runs under AddressSanitizer: gcc defines __SANITIZE_ADDRESS__, clang answers __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define GLAB_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GLAB_TEST_UNDER_ASAN 1
#endif
#endif

namespace glab::test {

inline constexpr double kDeg = std::numbers::pi / 180;  // rad a degree

// ../shared/objects/NAME, or an empty path (and the test skips, saying so) when the folder is absent.
inline std::filesystem::path shared_object(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(GRIPPERLAB_SHARED_DIR) / "objects" / name;
  return std::filesystem::exists(p) ? p : std::filesystem::path();
}
#define GLAB_REQUIRE_SHARED(path)                                                                              \
  do {                                                                                                         \
    if ((path).empty()) {                                                                                      \
      GTEST_SKIP() << "needs the shared/ folder beside the checkout (" GRIPPERLAB_SHARED_DIR "), which is absent"; \
    }                                                                                                          \
  } while (false)

// The directories temp_dir() made, removed when the test process ends unless a test failed (then they are kept, to
// be looked at).
struct TempDirs {
  std::vector<std::filesystem::path> dirs;
  ~TempDirs() {
    if (::testing::UnitTest::GetInstance()->Failed()) return;
    std::error_code ignored;
    for (const auto& d : dirs) std::filesystem::remove_all(d, ignored);
  }
};
inline TempDirs& temp_dirs() {
  static TempDirs made;
  return made;
}

// A fresh temporary directory per test, and per process: two test runs on one machine (a build's and a CI clone's)
// must not share one. They did, and one run's results database was read by the other's batch test.
inline std::filesystem::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() / ("gripperlab-" + std::to_string(::getpid()) + "-" +
                                                       info->test_suite_name() + "-" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  temp_dirs().dirs.push_back(dir);
  return dir;
}

// The whole file's bytes ("" when it cannot be read).
inline std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The message of the InputError that `fn` throws, or "" if it throws none.
template <typename Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A built-in object as a scene object (pose and mass left to the scene).
inline SceneObject scene_object(const std::string& name) {
  SceneObject o;
  o.name = name;
  o.mesh = std::make_shared<const TriangleMesh>(resolve_object(name).mesh);
  return o;
}

}  // namespace glab::test
