# GripperLab: designs parallel-jaw gripper fingers by simulating grasps (Wolniakowski et al. 2017).
cmake_minimum_required(VERSION 3.25)
project(GripperLab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Build types: Release (default), RelWithDebInfo, and Sanitize = ASan + UBSan with frame pointers, for running the
# test suite under the sanitizers (`cmake -DCMAKE_BUILD_TYPE=Sanitize`). Each defines NDEBUG, as the project's Simbody
# build does (cmake/Simbody.cmake refuses a mismatch): inline Simbody code must see the library's NDEBUG. Our own
# invariant checks (GLAB_ASSERT, geometry/errors.hpp) do not depend on NDEBUG, so the sanitizer build keeps them.
# Debug (no NDEBUG) needs a Simbody built without NDEBUG too. Sanitize keeps line tables only (-g1): enough for the
# file and line of every frame in a sanitizer report, and a third quicker to compile than full -g on the CGAL sources.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# GRIPPERLAB_SANITIZE_OPT: the Sanitize type's optimisation. -O1 (the default) for the tests' tree, which compiles
# fast; -O2 for a long fuzz run's tree (tests/fuzz/run_fuzzers.sh configures a new one so), whose inputs then run
# faster under the sanitizers. At -O2 UBSan's object-size check can size objects, and calls Simbody's own idiom
# undefined (Mat::row() views a Row over the Mat's storage, Mat.h:770): that check is off there; ASan still checks
# every access.
set(GRIPPERLAB_SANITIZE_OPT "-O1" CACHE STRING "Optimisation of the Sanitize build type: -O1 or -O2")
if(NOT GRIPPERLAB_SANITIZE_OPT MATCHES "^-O[12]$")
  message(FATAL_ERROR "GRIPPERLAB_SANITIZE_OPT is '${GRIPPERLAB_SANITIZE_OPT}'; rule: -O1 or -O2")
endif()
set(glab_sanitize_flags "${GRIPPERLAB_SANITIZE_OPT} -g1 -DNDEBUG -fno-omit-frame-pointer -fsanitize=address,undefined")
string(APPEND glab_sanitize_flags " -fno-sanitize-recover=undefined")
if(GRIPPERLAB_SANITIZE_OPT STREQUAL "-O2")
  string(APPEND glab_sanitize_flags " -fno-sanitize=object-size")
endif()
set(CMAKE_CXX_FLAGS_SANITIZE "${glab_sanitize_flags}"
    CACHE STRING "Flags of the Sanitize build type" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_SHARED_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined" CACHE STRING "" FORCE)

# GRIPPERLAB_WERROR: treat warnings as errors (CI turns it on; off by default so a newer compiler's new warning does
# not stop a user's build).
option(GRIPPERLAB_WERROR "Treat compiler warnings as errors" OFF)
# GRIPPERLAB_BUILD_TESTS: build the GoogleTest suite under tests/ and register it with CTest.
option(GRIPPERLAB_BUILD_TESTS "Build the unit tests" ON)
# GRIPPERLAB_UNITY: compile the program's command files and each test program's files a few to a unit (CMake's
# unity build), so that the headers they share (CLI11, GoogleTest, Eigen, json) are parsed and their templates
# instantiated once a batch instead of once a file. The libraries stay a file a unit. Off: a file a unit throughout.
option(GRIPPERLAB_UNITY "Unity build of the CLI layer and the test programs" ON)
# GRIPPERLAB_FUZZ: also build one libFuzzer program per fuzz target (tests/fuzz), with our code instrumented for
# libFuzzer's coverage. Clang only, with the Sanitize type. OFF (the default); ON: libFuzzer's whole instrumentation,
# edges and every comparison's operands, for long runs in a folder of their own (tests/fuzz/run_fuzzers.sh configures
# one); EDGES: edge counters only, which slow the tests by about 3 %, so that the sanitizer tree of `./setup.sh test`
# also builds the fuzz programs for its bounded run (the comparison hooks made the tests 2.5 times slower).
set(GRIPPERLAB_FUZZ OFF CACHE STRING "libFuzzer programs and our code's coverage: OFF, ON (edges and comparisons), EDGES")
set_property(CACHE GRIPPERLAB_FUZZ PROPERTY STRINGS OFF ON EDGES)
if(NOT GRIPPERLAB_FUZZ MATCHES "^(OFF|ON|EDGES)$")
  message(FATAL_ERROR "GRIPPERLAB_FUZZ is '${GRIPPERLAB_FUZZ}'; rule: OFF, ON or EDGES")
endif()

# GRIPPERLAB_THREE_DIR: the three.js package that the report's interactive 3D view inlines (npm package `three`, the
# version pinned by report/web/package-lock.json; `./setup.sh install` runs `npm ci` there). Its two files are
# compiled into the report library, so that each report stays one file that opens offline. Empty: no 3D view, and the
# report says so where it would be; the static pictures are there either way.
set(GRIPPERLAB_THREE_DIR "${PROJECT_SOURCE_DIR}/report/web/node_modules/three" CACHE PATH
    "three.js for the report's 3D view (empty: none)")

# Every dependency but Simbody is a Debian 12 package (see setup.sh for the list); Simbody is built from Debian's source
# package by deps/simbody/build.sh and found through GRIPPERLAB_SIMBODY_PREFIX (cmake/Simbody.cmake).
include(cmake/Simbody.cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(fcl REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Qhull REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(NLopt REQUIRED)  # Nelder-Mead for design optimisation
find_package(CGAL REQUIRED)   # mesh booleans for the molded-finger baseline
find_package(OpenCASCADE REQUIRED)  # the finger as an exact solid, exported as STEP (geometry/finger_step)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(xxhash REQUIRED IMPORTED_TARGET libxxhash)  # XXH3-128, the content hash of every cache key

# Warnings for our own targets only (third-party headers are included as SYSTEM by their imported targets).
add_library(gripperlab_warnings INTERFACE)
target_compile_options(gripperlab_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                       $<$<BOOL:${GRIPPERLAB_WERROR}>:-Werror>)
# Code generation for our own targets, carried with the warnings: no errno from math functions (nothing reads it), so
# each std::sqrt in the contact loop is one instruction, not a call guarded by a domain check.
target_compile_options(gripperlab_warnings INTERFACE -fno-math-errno)

if(GRIPPERLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRIPPERLAB_FUZZ needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(GRIPPERLAB_FUZZ STREQUAL "EDGES")
    add_compile_options(-fsanitize-coverage=inline-8bit-counters,pc-table)
  else()
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
  # No coverage in Eigen's and the standard library's code (tests/fuzz/coverage_ignorelist.txt): their branches say
  # nothing of the input, and their counters were most of what libFuzzer scanned after every input.
  add_compile_options(-fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt)
endif()

# Modules; dependencies flow one way: runner -> sim -> geometry, runner -> report -> results -> geometry, and
# runner -> results (the runner writes the results store; the report reads it and never simulates).
add_subdirectory(geometry)
add_subdirectory(sim)
add_subdirectory(results)
add_subdirectory(report)
add_subdirectory(runner)

if(GRIPPERLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
