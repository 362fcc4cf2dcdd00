// Configure-time probe of the Simbody that CMake found (cmake/Simbody.cmake compiles and runs it with the flags of
// the build type being configured). It fails to compile when Simbody's headers do not build as C++20 (the project's
// patch deps/simbody/patches/0001 is missing), and it exits 1 when any of the three libraries was built with a
// different NDEBUG setting from this program: then their inline functions and object layouts would differ from ours.
#include <Simbody.h>

#include <cstdio>
#include <cstring>

int main() {
  const SimTK::MobilizedBodyIndex a(1), b(1);  // an index compared with its own type: ambiguous in C++20 unpatched
  if (!(a == b)) return 2;
#ifdef NDEBUG
  const char* ours = "release";
#else
  const char* ours = "debug";
#endif
  struct Library {
    const char* name;
    void (*about)(const char*, int, char*);
  };
  const Library libraries[] = {{"SimTKcommon", SimTK_about_SimTKcommon},
                               {"SimTKmath", SimTK_about_simmath},
                               {"SimTKsimbody", SimTK_about_simbody}};
  int mismatches = 0;
  for (const Library& library : libraries) {
    char theirs[32] = "";
    library.about("debug", sizeof theirs, theirs);
    std::printf("%s: %s\n", library.name, theirs);
    if (std::strcmp(theirs, ours) != 0) ++mismatches;
  }
  std::printf("this build: %s\n", ours);
  return mismatches == 0 ? 0 : 1;
}
