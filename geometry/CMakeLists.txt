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
  ray_caster.cpp
  collision.cpp
  convex_hull.cpp
  stable_pose.cpp
  scene.cpp
  signed_distance.cpp
  mesh_boolean.cpp
  molded_finger.cpp
  detail/polygon.cpp
  detail/arrangement.cpp)
target_include_directories(geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(geometry PUBLIC Eigen3::Eigen PRIVATE assimp::assimp embree fcl Qhull::qhull_r CGAL::CGAL gripperlab_warnings)
