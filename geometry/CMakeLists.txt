# geometry: meshes (import, repair, mass properties), built-in objects, the finger and its feasibility indices.
add_library(geometry
  mesh.cpp
  mass_properties.cpp
  mesh_repair.cpp
  mesh_io.cpp
  shapes.cpp
  objects.cpp
  finger.cpp
  feasibility.cpp
  detail/polygon.cpp
  detail/arrangement.cpp)
target_include_directories(geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(geometry PUBLIC Eigen3::Eigen PRIVATE assimp::assimp gripperlab_warnings)
