# runner: the command line, configuration files and experiment batches (writing their results into the results
# store, results/). It drives sim; the executable
# `gripperlab` is its thin main().
add_library(runner
  cli.cpp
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
target_include_directories(runner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(runner PUBLIC geometry sim results report nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp CLI11::CLI11 NLopt::nlopt gripperlab_warnings)

# The version printed by --version and stored with every run.
target_compile_definitions(runner PRIVATE GRIPPERLAB_VERSION="${PROJECT_VERSION}")

add_executable(gripperlab main.cpp)
target_link_libraries(gripperlab PRIVATE runner gripperlab_warnings)
