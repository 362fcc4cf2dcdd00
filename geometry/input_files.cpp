#include "geometry/input_files.hpp"

#include <fstream>
#include <sstream>

#include "geometry/errors.hpp"

namespace glab {
namespace {

std::mutex current_mutex;
std::shared_ptr<InputFiles> current;

std::shared_ptr<InputFiles> current_files() {
  const std::lock_guard<std::mutex> lock(current_mutex);
  return current;
}

[[noreturn]] void too_large(const std::filesystem::path& path, const std::string& what, std::uintmax_t bytes,
                            std::uintmax_t max_bytes) {
  throw InputError(path.string() + ": the " + what + " file has " + std::to_string(bytes) + " bytes; rule: at most " +
                   std::to_string(max_bytes));
}

// A regular file of bounded size: "/dev/zero" or a FIFO named as an input would otherwise be read without end.
std::string read_whole(const std::filesystem::path& path, const std::string& what, std::uintmax_t max_bytes) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(name + ": the " + what + " file is not a regular file; rule: an input is a regular file");
  if (const auto bytes = std::filesystem::file_size(path, ec); !ec && bytes > max_bytes)
    too_large(path, what, bytes, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(name + ": cannot open the " + what + " file (no such file or not readable)");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(name + ": cannot read the " + what + " file");
  return std::move(s).str();
}

}  // namespace

std::shared_ptr<const std::string> InputFiles::read(const std::filesystem::path& path, const std::string& what,
                                                    std::uintmax_t max_bytes) {
  std::error_code ec;
  std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  const std::string key = (ec ? path : absolute).lexically_normal().string();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = bytes_.find(key); it != bytes_.end()) {
      if (it->second->size() > max_bytes) too_large(path, what, it->second->size(), max_bytes);
      return it->second;
    }
  }
  auto bytes = std::make_shared<const std::string>(read_whole(path, what, max_bytes));
  const std::lock_guard<std::mutex> lock(mutex_);
  return bytes_.emplace(key, std::move(bytes)).first->second;  // a racing reader's copy, if it came first
}

std::size_t InputFiles::files() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return bytes_.size();
}

InputFilesScope::InputFilesScope(std::shared_ptr<InputFiles> files) {
  const std::lock_guard<std::mutex> lock(current_mutex);
  previous_ = std::move(current);
  current = std::move(files);
}

InputFilesScope::~InputFilesScope() {
  const std::lock_guard<std::mutex> lock(current_mutex);
  current = std::move(previous_);
}

std::shared_ptr<const std::string> read_input_file(const std::filesystem::path& path, const std::string& what,
                                                   std::uintmax_t max_bytes) {
  if (const std::shared_ptr<InputFiles> files = current_files()) return files->read(path, what, max_bytes);
  return std::make_shared<const std::string>(read_whole(path, what, max_bytes));
}

}  // namespace glab
