// libFuzzer's entry for one target, chosen at compile time (GLAB_FUZZ_TARGET, its name in fuzz_targets.hpp).
#include <cstdlib>
#include <cstring>

#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const glab::fuzz::Target target = [] {
    for (const auto& t : glab::fuzz::targets())
      if (std::strcmp(t.name, GLAB_FUZZ_TARGET) == 0) return t.run;
    std::abort();
  }();
  return target(data, size);
}
