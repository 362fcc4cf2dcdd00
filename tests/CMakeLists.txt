# Unit tests: GoogleTest under CTest, one file per source (geometry/finger.cpp <-> geometry/finger_test.cpp).
find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that read the paper's original meshes find them here; they skip, saying so, when the folder is absent.
set(GRIPPERLAB_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder (paper, reference, objects)")

# Every test carries one label by its size, and the passes of `./setup.sh test` choose by label:
#   unit         one function or class, in memory (the default)
#   integration  a few modules together in-process: small experiments of a few grasps, a database, a report
#   e2e          a whole experiment, in-process or driven from outside (a cluster, a browser)
#   process      the gripperlab program run as a user runs it: exit codes, kills at every write, full disks
#   statistics   thousands of draws: the intervals' coverage, a slice simulated at n = 500
# The Release pass runs them all; the sanitizer pass runs unit and integration (`ctest -L "unit|integration"`).
#
# GRIPPERLAB_TEST_SHARDS: 0 (the default) makes every GoogleTest test a CTest test of its own, in a process of its
# own, so `ctest -R NAME` runs one. N > 0 makes each test program N CTest tests (`NAME.shard-I-of-N`), each running
# every N-th of its tests in one process (GoogleTest's GTEST_SHARD_INDEX), so that what a process builds once serves
# all of them: signed distance fields (a process-wide cache) cost 20 s each under the sanitizers, and sim_tests runs in
# 152 s in one process against 644 s in one process a test. The sanitizer pass uses 2.
set(GRIPPERLAB_TEST_SHARDS 0 CACHE STRING "CTest tests per test program; 0: one per GoogleTest test")

# gripperlab_test(NAME [LABEL label] [COST cost] [ONE_PROCESS] sources...): one test program, its tests registered
# with CTest.
# ONE_PROCESS registers the program as one CTest test whatever GRIPPERLAB_TEST_SHARDS says: its tests share a
# fixture that costs more than they do (batch_e2e_test.cpp's one simulated experiment).
# COST (default 0) is CTest's scheduling weight for each of the program's tests: `ctest -j` starts the costliest first.
# A folder CTest has run before orders by its recorded times instead; a fresh one (CI's) has only these, and without
# them the longest tests, defined last, would start last and run on alone at the end of the pass.
function(gripperlab_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "ONE_PROCESS" "LABEL;COST" "")
  if(NOT arg_LABEL)
    set(arg_LABEL unit)
  endif()
  if(NOT arg_COST)
    set(arg_COST 0)
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${GRIPPERLAB_UNITY} UNITY_BUILD_BATCH_SIZE 5)
  set_property(GLOBAL APPEND PROPERTY GRIPPERLAB_TESTS_${arg_LABEL} ${name})
  # The tests' own code at -O1 in Release: it only drives the libraries (at -O3), and compiles a third quicker.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  target_link_libraries(${name} PRIVATE GTest::gtest_main gripperlab_warnings ${GRIPPERLAB_TEST_LIBS})
  target_compile_definitions(${name} PRIVATE GRIPPERLAB_SHARED_DIR="${GRIPPERLAB_SHARED_DIR}"
                             GRIPPERLAB_EXE="$<TARGET_FILE:gripperlab>"
                             GRIPPERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(shards ${GRIPPERLAB_TEST_SHARDS})
  if(arg_ONE_PROCESS)
    set(shards 1)
  endif()
  if(shards EQUAL 0)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${arg_LABEL} COST ${arg_COST})
    return()
  endif()
  math(EXPR last "${shards} - 1")
  foreach(i RANGE ${last})
    add_test(NAME ${name}.shard-${i}-of-${shards} COMMAND ${name})
    set_tests_properties(${name}.shard-${i}-of-${shards} PROPERTIES LABELS ${arg_LABEL} COST ${arg_COST} TIMEOUT 3600
                         ENVIRONMENT "GTEST_TOTAL_SHARDS=${shards};GTEST_SHARD_INDEX=${i}")
  endforeach()
endfunction()

set(GRIPPERLAB_TEST_LIBS geometry)
gripperlab_test(geometry_tests LABEL unit
  geometry/content_hash_test.cpp
  geometry/mesh_test.cpp
  geometry/mass_properties_test.cpp
  geometry/shapes_test.cpp
  geometry/mesh_repair_test.cpp
  geometry/mesh_io_test.cpp
  geometry/objects_test.cpp
  geometry/finger_test.cpp
  geometry/finger_step_test.cpp
  geometry/feasibility_test.cpp
  geometry/ray_caster_test.cpp
  geometry/collision_test.cpp
  geometry/convex_hull_test.cpp
  geometry/stable_pose_test.cpp
  geometry/scene_test.cpp
  geometry/gripper_body_test.cpp
  geometry/finger_mount_test.cpp
  geometry/signed_distance_test.cpp
  geometry/molded_finger_test.cpp
  geometry/output_file_test.cpp
  geometry/input_files_test.cpp
  geometry/detail/polygon_test.cpp)
# finger_step_test reads the exported STEP back with OpenCASCADE's own reader.
target_include_directories(geometry_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(geometry_tests PRIVATE TKSTEP TKXSBase TKTopAlgo TKBRep TKG3d TKMath TKernel)

set(GRIPPERLAB_TEST_LIBS sim)
gripperlab_test(sim_tests LABEL unit COST 20
  sim/grasp_filter_test.cpp
  sim/grasp_planner_test.cpp
  sim/grasp_simulator_test.cpp
  sim/grasp_quality_test.cpp
  sim/quality_indices_test.cpp
  sim/pose_models_test.cpp
  sim/pose_comparison_test.cpp
  sim/evaluation_test.cpp
  sim/parallel_test.cpp)

# The intervals' coverage: thousands of index computations on synthetic records. Label `statistics`: the sanitizer
# run leaves them out (the same code runs there in sim_tests).
gripperlab_test(sim_statistics_tests LABEL statistics COST 150 sim/quality_indices_coverage_test.cpp)

# Tests of sim's Simbody internals include Simbody themselves.
set(GRIPPERLAB_TEST_LIBS sim SimTKsimbody SimTKmath SimTKcommon)
gripperlab_test(sim_simbody_tests LABEL unit
  sim/detail/semi_explicit_euler_test.cpp
  sim/detail/implicit_forces_test.cpp
  sim/detail/contact_law_test.cpp
  sim/detail/gripper_forces_test.cpp
  sim/detail/kinematic_moves_test.cpp
  sim/detail/grasp_outcome_test.cpp
  sim/detail/keyframe_recorder_test.cpp)

# The layering of the modules, from their sources' includes.
set(GRIPPERLAB_TEST_LIBS "")
gripperlab_test(layering_tests LABEL unit
  deps/layering_test.cpp)

# The project's Simbody build and its patches (deps/simbody), compared with LAPACK's own routines.
find_package(LAPACK REQUIRED)
set(GRIPPERLAB_TEST_LIBS SimTKsimbody SimTKmath SimTKcommon LAPACK::LAPACK)
gripperlab_test(deps_tests LABEL unit
  deps/simbody_patches_test.cpp)

set(GRIPPERLAB_TEST_LIBS results)
gripperlab_test(results_tests LABEL integration
  results/results_db_test.cpp
  results/detail/grasp_codec_test.cpp)

set(GRIPPERLAB_TEST_LIBS report)
gripperlab_test(report_tests LABEL integration
  report/snapshot_test.cpp
  report/svg_chart_test.cpp
  report/design_sheet_test.cpp
  report/compare_test.cpp
  report/detail/scene_view_test.cpp)

find_package(SQLite3 REQUIRED)  # the tests that damage a results database's columns
set(GRIPPERLAB_TEST_LIBS runner SQLite::SQLite3)
gripperlab_test(runner_tests LABEL integration COST 20
  runner/detail/yaml_map_test.cpp
  runner/detail/record_json_test.cpp
  runner/detail/sweep_test.cpp
  runner/design_io_test.cpp
  runner/design_sheets_test.cpp
  runner/context_io_test.cpp
  runner/context_test.cpp
  runner/optimizer_test.cpp
  runner/experiment_test.cpp
  runner/batch_test.cpp)
# Whole experiments in-process (label e2e, one process): batch_e2e_test.cpp's tests share one simulated run;
# continuity_test.cpp simulates a slice and a grid of its own.
gripperlab_test(runner_e2e_tests LABEL e2e COST 30 ONE_PROCESS runner/batch_e2e_test.cpp runner/continuity_test.cpp)
add_dependencies(runner_e2e_tests gripperlab)
# The tests that drive the gripperlab program as a user does, in processes of its own: its commands and exit codes,
# kills at every write, full disks, outputs, a database at scale. Label `process`: they test what the program does
# with files and signals, and run in Release; the sanitizer pass runs the code in-process (the unit and integration
# tests, and the fuzz targets) instead of these whole runs again.
gripperlab_test(runner_process_tests LABEL process COST 50
  runner/cli_test.cpp
  runner/exit_codes_test.cpp
  runner/kill_points_test.cpp
  runner/outputs_test.cpp
  runner/commands/optimize_command_test.cpp
  runner/results_scale_test.cpp)
add_dependencies(runner_process_tests gripperlab)
# A along a real slice (Fig. 15c at n = 500), simulated whole. Label `statistics`, with the intervals' coverage.
gripperlab_test(sim_slice_tests LABEL statistics COST 200 sim/pose_models_slice_test.cpp)

# Fuzzing: the targets (tests/fuzz/fuzz_targets.hpp) in a library; the suite runs each over its seeds and the inputs
# that once crashed it, and with GRIPPERLAB_FUZZ each gets a libFuzzer program, fuzz_NAME (tests/fuzz/run_fuzzers.sh).
add_library(fuzz_targets STATIC fuzz/fuzz_targets.cpp)
target_link_libraries(fuzz_targets PUBLIC runner PRIVATE SQLite::SQLite3 gripperlab_warnings)
add_executable(write_seed_corpus fuzz/write_seed_corpus.cpp)
target_link_libraries(write_seed_corpus PRIVATE fuzz_targets gripperlab_warnings)
set(GRIPPERLAB_TEST_LIBS fuzz_targets runner)
gripperlab_test(fuzz_tests LABEL integration fuzz/fuzz_regressions_test.cpp)
if(GRIPPERLAB_FUZZ)
  foreach(target mesh design task scene experiment grasp_record gripper results_db)
    add_executable(fuzz_${target} fuzz/libfuzzer_main.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE GLAB_FUZZ_TARGET="${target}")
    target_link_libraries(fuzz_${target} PRIVATE fuzz_targets gripperlab_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# The programs of the sanitizer pass (labels unit and integration), so that it builds only what it runs:
# `cmake --build DIR --target tests-unit-integration` (./setup.sh test).
get_property(unit_programs GLOBAL PROPERTY GRIPPERLAB_TESTS_unit)
get_property(integration_programs GLOBAL PROPERTY GRIPPERLAB_TESTS_integration)
add_custom_target(tests-unit-integration)
add_dependencies(tests-unit-integration ${unit_programs} ${integration_programs})

# Benchmarks: programs that print their figures (never timed tests). Built with the tests, run by hand.
add_executable(planning_bench bench/planning_bench.cpp)
target_link_libraries(planning_bench PRIVATE sim gripperlab_warnings)
add_executable(alignment_bench bench/alignment_bench.cpp)
target_link_libraries(alignment_bench PRIVATE sim gripperlab_warnings)
add_executable(wrench_bench bench/wrench_bench.cpp)
target_link_libraries(wrench_bench PRIVATE runner gripperlab_warnings)
target_compile_definitions(wrench_bench PRIVATE GRIPPERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
find_package(SQLite3 REQUIRED)
add_executable(results_scale_bench bench/results_scale_bench.cpp)
target_link_libraries(results_scale_bench PRIVATE report SQLite::SQLite3 gripperlab_warnings)

# Integration test on a real one-machine Slurm cluster (tests/slurm/slurm_cluster_test.sh): shards as a job array,
# the dependent merge, and the merged database against a single-process run. Skipped (exit 77) without root or
# without the slurm-wlm and munge packages.
add_test(NAME Slurm.ArrayOfShardsThenMergeEqualsOneRun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_cluster_test.sh $<TARGET_FILE:gripperlab> ${PROJECT_SOURCE_DIR})
set_tests_properties(Slurm.ArrayOfShardsThenMergeEqualsOneRun PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                     RUN_SERIAL TRUE LABELS e2e)

# The two scripts above and below carry the label e2e: they drive the gripperlab program from the outside (a
# cluster, a browser), and run in the Release pass only.

# End to end: the quickstart's report in headless Chromium (tests/report/report_browser_test.sh): every image
# loads, nothing on the console, a screenshot that is not blank. Skipped (exit 77) without the chromium package.
add_test(NAME Report.QuickstartOpensInHeadlessChromium
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/report_browser_test.sh $<TARGET_FILE:gripperlab> ${PROJECT_SOURCE_DIR})
set_tests_properties(Report.QuickstartOpensInHeadlessChromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1500
                     LABELS e2e COST 30)
# End to end: c-cutout's design sheet printed to PDF by headless Chromium is one A4 page
# (tests/report/design_sheet_pdf_test.sh). Skipped (exit 77) without the chromium package.
add_test(NAME Report.DesignSheetPrintsOnOneA4Page
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/design_sheet_pdf_test.sh $<TARGET_FILE:gripperlab> ${PROJECT_SOURCE_DIR})
set_tests_properties(Report.DesignSheetPrintsOnOneA4Page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS e2e)
