// Error types shared by every module.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace glab {

// Bad user input: a file, a field, a value that breaks a rule. The message is one line that names all three, so the
// CLI can print it as it is and exit non-zero.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The environment failed, not the input: a file or database that cannot be written or read for a reason other than
// its content (a full disk, a device error, a lock held too long, a folder that cannot be made). One line naming the
// file and the system's reason.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace glab

// Internal invariant: a broken one is a bug, never bad input, so it aborts in every build type.
#define GLAB_ASSERT(cond)                                                                         \
  do {                                                                                            \
    if (!(cond)) {                                                                                \
      std::fprintf(stderr, "%s:%d: internal invariant failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                               \
    }                                                                                             \
  } while (false)
