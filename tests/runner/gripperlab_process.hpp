// The gripperlab executable run as a user runs it, for the tests of the command line and of its processes.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace glab {

// Strings joined through a stream: GCC 12 warns falsely (-Wrestrict) on chains of std::string +.
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::ostringstream s;
  (s << ... << parts);
  return s.str();
}

// Whether strace runs here (the kill points and the fault injection need it).
inline bool have_strace() { return std::system("strace -V >/dev/null 2>&1") == 0; }

struct CommandResult {
  int status = -1;
  std::string out, err;
};

// `prefix` runs before the program on the shell's line: a tracer (strace ...) or the shell's limits.
inline CommandResult run_gripperlab(const std::string& args, const std::string& prefix = "") {
  static int calls = 0;  // each run writes its output beside, not into, the test's own directory
  const auto dir = std::filesystem::temp_directory_path() /
                   ("gripperlab-cli-run-" + std::to_string(::getpid()) + "-" + std::to_string(++calls));
  std::filesystem::create_directories(dir);
  std::string cmd = prefix;
  cmd += " ";
  cmd += GRIPPERLAB_EXE;
  cmd += " " + args + " >" + (dir / "out").string();
  cmd += " 2>" + (dir / "err").string();
  CommandResult r;
  const int raw = std::system(cmd.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace glab
