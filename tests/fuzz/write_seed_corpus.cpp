// Writes the fuzz targets' seed corpus into the folder given: one subfolder per target.
#include <cstdio>

#include "fuzz_targets.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 1;
  }
  glab::fuzz::write_seed_corpus(argv[1]);
  return 0;
}
