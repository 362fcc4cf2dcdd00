# sim: grasp planning (paper Section 3.1) and, with the simulation issue, dynamic grasp simulation on Simbody
# (Section 3.2). It uses geometry; runner drives it.
add_library(sim
  grasp_filter.cpp
  grasp_planner.cpp)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim PUBLIC geometry SimTKsimbody SimTKmath SimTKcommon PRIVATE gripperlab_warnings)
find_package(Threads REQUIRED)
target_link_libraries(sim PRIVATE Threads::Threads)
