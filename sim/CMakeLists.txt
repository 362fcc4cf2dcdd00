# sim: grasp planning (paper Section 3.1) and dynamic grasp simulation on Simbody (Section 3.2). It uses geometry;
# runner drives it. No public header of sim includes Simbody.
find_package(Threads REQUIRED)

add_library(sim
  grasp_filter.cpp
  grasp_planner.cpp
  grasp_quality.cpp
  grasp_batch.cpp
  parallel.cpp
  quality_indices.cpp
  pose_models.cpp
  pose_comparison.cpp
  evaluation.cpp
  reference_scene.cpp
  grasp_simulator.cpp
  detail/contact_geometry.cpp
  detail/contact_forces.cpp
  detail/contact_forces_implicit.cpp
  detail/gripper_forces.cpp
  detail/grasp_system.cpp
  detail/keyframe_recorder.cpp
  detail/grasp_outcome.cpp
  detail/kinematic_moves.cpp
  detail/step_loop.cpp
  detail/semi_explicit_euler.cpp
  detail/implicit_forces.cpp)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim PUBLIC geometry PRIVATE Qhull::qhull_r SimTKsimbody SimTKmath SimTKcommon Threads::Threads
                      gripperlab_warnings)
