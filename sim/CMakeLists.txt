# sim: grasp planning (paper Section 3.1) and dynamic grasp simulation on Simbody (Section 3.2). It uses geometry;
# runner drives it.
find_package(Threads REQUIRED)

# The units that include Simbody are compiled as C++17: Simbody 3.7's headers (Debian 12) do not compile as C++20
# (ambiguous reversed operator== of its index types; fixed upstream in 3.8, simbody/simbody#748). No public header of
# sim includes Simbody, so the rest of the project stays C++20.
add_library(sim_simbody OBJECT
  grasp_simulator.cpp
  detail/contact_forces.cpp
  detail/semi_explicit_euler.cpp
  detail/small_inverse.cpp
  detail/dynamic_cast_cache.cpp)
set_target_properties(sim_simbody PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
target_include_directories(sim_simbody PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_simbody PRIVATE Eigen3::Eigen SimTKsimbody SimTKmath SimTKcommon gripperlab_warnings)
# The direct step writes q, u and t through State's inline setters, which reach Simbody's cache bookkeeping
# (CacheEntryInfo), whose layout has extra members unless NDEBUG is defined. Debian 12 builds Simbody without NDEBUG,
# and the executable's copy of such an inline function replaces the library's at run time: compiled with NDEBUG it
# walks the library's objects with the wrong layout and crashes. So this one file, which has no other inline
# Simbody or Eigen code in hot loops, is compiled as the library was.
set_source_files_properties(detail/semi_explicit_euler.cpp PROPERTIES COMPILE_OPTIONS "-UNDEBUG")
# The 6x6 inverse that replaces Simbody's LAPACK calls (detail/small_inverse.hpp) must round as reference LAPACK does:
# no fused multiply-adds, whatever -march a build is given.
set_source_files_properties(detail/small_inverse.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
# The dynamic-cast cache is per thread and always linked into an executable: its thread-locals need no
# __tls_get_addr call (which position-independent code would make for each cast, doubling a cached cast's cost).
# UBSan's vptr check is off in it: that check itself calls __dynamic_cast, which would recurse into the cache.
set_source_files_properties(detail/dynamic_cast_cache.cpp PROPERTIES COMPILE_OPTIONS
  "-ftls-model=initial-exec;-fno-sanitize=vptr")

add_library(sim
  grasp_filter.cpp
  grasp_planner.cpp
  grasp_quality.cpp
  grasp_batch.cpp
  quality_indices.cpp
  evaluation.cpp
  reference_scene.cpp
  $<TARGET_OBJECTS:sim_simbody>)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim PUBLIC geometry PRIVATE Qhull::qhull_r SimTKsimbody SimTKmath SimTKcommon Threads::Threads gripperlab_warnings)
# Nothing in sim calls the 6x6 inverse or the dynamic-cast cache by name (Simbody's library does, through its symbol
# table), so a static link would leave their objects out: every program that links sim is made to include them.
target_link_options(sim INTERFACE
  "LINKER:--undefined=_ZN5SimTK13lapackInverseILi6EdLi6ELi1EEENS_3MatIXT_EXT_ET0_XT1_EXT2_EE7TInvertERKS3_"
  "LINKER:--undefined=_ZN4glab23dynamic_cast_cache_hitsEv")
