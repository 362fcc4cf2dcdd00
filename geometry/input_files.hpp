// The bytes of a run's input files (meshes, YAML), each file read once. While an InputFiles set is current (an
// InputFilesScope holds it), read_input_file reads a file on its first use and then hands out the same bytes: an
// experiment opens each of its files once, and its cells' keys hold the very bytes the loaders parsed, so a file
// changed during the run changes neither. Without a current set every call reads the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace glab {

inline constexpr std::uintmax_t kMaxYamlBytes = std::uintmax_t{16} << 20;  // 16 MiB
inline constexpr std::uintmax_t kMaxMeshBytes = std::uintmax_t{1} << 30;   // 1 GiB

class InputFiles {
 public:
  // The file's bytes (read on first use). InputError naming `path` and `what` (e.g. "scene") when it is not a
  // regular file, holds more than max_bytes or cannot be read.
  std::shared_ptr<const std::string> read(const std::filesystem::path& path, const std::string& what,
                                          std::uintmax_t max_bytes);
  std::size_t files() const;  // read so far

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const std::string>> bytes_;  // by absolute, normalised path
};

// Makes `files` current on every thread while it lives, and the previous set current again after. One run at a time
// in a process: scopes nest but are not for concurrent runs.
class InputFilesScope {
 public:
  explicit InputFilesScope(std::shared_ptr<InputFiles> files);
  ~InputFilesScope();
  InputFilesScope(const InputFilesScope&) = delete;
  InputFilesScope& operator=(const InputFilesScope&) = delete;

 private:
  std::shared_ptr<InputFiles> previous_;
};

// Through the current set, or straight from the file when there is none.
std::shared_ptr<const std::string> read_input_file(const std::filesystem::path& path, const std::string& what,
                                                   std::uintmax_t max_bytes);

}  // namespace glab
