# Simbody: the project's own Release build of Debian's source package (deps/simbody/build.sh, which setup.sh runs),
# never Debian's libsimbody-dev, which is configured without NDEBUG.
#
# GRIPPERLAB_SIMBODY_PREFIX: the folder that build was installed into. Only that folder is searched, so a Simbody
# elsewhere on the machine (Debian's in /usr) is never picked up by accident.
set(GRIPPERLAB_SIMBODY_PREFIX "/opt/gripperlab/simbody" CACHE PATH
    "Install prefix of the project's Simbody build (deps/simbody/build.sh PREFIX)")
find_package(Simbody 3.7 CONFIG PATHS "${GRIPPERLAB_SIMBODY_PREFIX}" NO_DEFAULT_PATH)
if(NOT Simbody_FOUND)
  message(FATAL_ERROR "GRIPPERLAB_SIMBODY_PREFIX=${GRIPPERLAB_SIMBODY_PREFIX}: no Simbody 3.7 installed there. "
          "Build it with `./setup.sh install` (or `deps/simbody/build.sh ${GRIPPERLAB_SIMBODY_PREFIX}`), or point "
          "-DGRIPPERLAB_SIMBODY_PREFIX at the prefix you built it into.")
endif()

# The probe (cmake/simbody_probe.cpp) is compiled as C++20 with this build type's flags, linked against the three
# libraries and run: it refuses headers that are not C++20-clean and libraries built with another NDEBUG setting than
# this build type's, since every unit that includes Simbody must see the NDEBUG the libraries were built with.
# (try_run adds CMAKE_CXX_FLAGS and the flags of CMAKE_TRY_COMPILE_CONFIGURATION; the per-type linker flags, which
# carry the sanitizers, are passed by hand.)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _glab_build_type)
set(CMAKE_TRY_COMPILE_CONFIGURATION "${CMAKE_BUILD_TYPE}")
separate_arguments(_glab_probe_link_options UNIX_COMMAND "${CMAKE_EXE_LINKER_FLAGS_${_glab_build_type}}")
unset(GLAB_SIMBODY_PROBE_RUN CACHE)
unset(GLAB_SIMBODY_PROBE_COMPILED CACHE)
try_run(GLAB_SIMBODY_PROBE_RUN GLAB_SIMBODY_PROBE_COMPILED "${CMAKE_BINARY_DIR}/simbody-probe"
        "${PROJECT_SOURCE_DIR}/cmake/simbody_probe.cpp"
        LINK_OPTIONS ${_glab_probe_link_options}
        LINK_LIBRARIES SimTKsimbody SimTKmath SimTKcommon
        CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON
        COMPILE_OUTPUT_VARIABLE _glab_probe_compile_output
        RUN_OUTPUT_VARIABLE _glab_probe_run_output)
if(NOT GLAB_SIMBODY_PROBE_COMPILED)
  message(FATAL_ERROR "Simbody in ${GRIPPERLAB_SIMBODY_PREFIX}: its headers do not compile as C++20 with this "
          "build's flags (is deps/simbody/patches/0001 applied? rebuild with deps/simbody/build.sh):\n"
          "${_glab_probe_compile_output}")
endif()
if(NOT GLAB_SIMBODY_PROBE_RUN EQUAL 0)
  message(FATAL_ERROR "Simbody in ${GRIPPERLAB_SIMBODY_PREFIX} was built with another NDEBUG setting than build "
          "type '${CMAKE_BUILD_TYPE}' compiles with (probe exit ${GLAB_SIMBODY_PROBE_RUN}):\n${_glab_probe_run_output}"
          "Use a build type with the library's setting, or a Simbody built to match.")
endif()
string(REPLACE "\n" "; " _glab_probe_run_output "${_glab_probe_run_output}")
message(STATUS "Simbody: ${Simbody_DIR} (${_glab_probe_run_output})")
