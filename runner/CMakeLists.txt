# runner: configuration files and experiment batches (writing their results into the results store, results/). It
# drives sim; the executable `gripperlab` is the command line over it.
add_library(runner
  design_io.cpp
  context_io.cpp
  context.cpp
  detail/yaml_map.cpp
  optimizer.cpp
  experiment.cpp
  batch.cpp
  detail/cell_keys.cpp
  detail/cell_runner.cpp
  detail/sweep.cpp
  detail/record_json.cpp
  detail/progress.cpp
  continuity.cpp
  design_sheets.cpp)
target_include_directories(runner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(runner PUBLIC geometry sim results report nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp NLopt::nlopt gripperlab_warnings)

# The CLI layer (cli.cpp and commands/, one file per command) is the program's own: no library target holds it, so
# the test and fuzz programs, which link `runner`, never compile or link it (the layering test checks that no
# library code includes it).
add_executable(gripperlab
  main.cpp
  cli.cpp
  commands/plan_command.cpp
  commands/simulate_command.cpp
  commands/bench_command.cpp
  commands/evaluation_options.cpp
  commands/evaluate_command.cpp
  commands/optimize_command.cpp
  commands/slice_command.cpp
  commands/sweep_command.cpp
  commands/run_command.cpp
  commands/finger_command.cpp
  commands/mesh_info_command.cpp)
target_link_libraries(gripperlab PRIVATE runner CLI11::CLI11 yaml-cpp gripperlab_warnings)
set_target_properties(gripperlab PROPERTIES UNITY_BUILD ${GRIPPERLAB_UNITY} UNITY_BUILD_BATCH_SIZE 7)

# The version printed by --version and stored with every run.
target_compile_definitions(runner PRIVATE GRIPPERLAB_VERSION="${PROJECT_VERSION}")
target_compile_definitions(gripperlab PRIVATE GRIPPERLAB_VERSION="${PROJECT_VERSION}")
