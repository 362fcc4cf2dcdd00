# report: what a user reads of a results database (results/): the HTML report, off-screen OSMesa snapshots (PNG via
# libpng) and SVG charts in one file, its interactive 3D views (three.js), the comparison of two runs, and a design's
# printable sheet. It reads results and geometry, never writes the database and never drives a simulation.
find_package(PNG REQUIRED)

# The 3D views' scripts, compiled in so that a report is one file: three.js's module build and its OrbitControls from
# GRIPPERLAB_THREE_DIR (the root CMakeLists.txt), and our viewer, report/web/view3d.js.
set(_viewer "${CMAKE_CURRENT_SOURCE_DIR}/web/view3d.js")
set(_scripts "${CMAKE_CURRENT_BINARY_DIR}/view_scripts.cpp")
if(GRIPPERLAB_THREE_DIR)
  set(_three "${GRIPPERLAB_THREE_DIR}/build/three.module.min.js")
  set(_orbit "${GRIPPERLAB_THREE_DIR}/examples/jsm/controls/OrbitControls.js")
  if(NOT EXISTS "${_three}" OR NOT EXISTS "${_orbit}")
    message(FATAL_ERROR "GRIPPERLAB_THREE_DIR is '${GRIPPERLAB_THREE_DIR}', which has no build/three.module.min.js or "
                        "examples/jsm/controls/OrbitControls.js; rule: the npm package three, installed by "
                        "`./setup.sh install` (npm ci in report/web), or empty for a report without 3D views")
  endif()
else()
  set(_three "${CMAKE_CURRENT_SOURCE_DIR}/web/empty.txt")
  set(_orbit "${CMAKE_CURRENT_SOURCE_DIR}/web/empty.txt")
endif()
add_custom_command(OUTPUT "${_scripts}"
                   COMMAND ${CMAKE_COMMAND} -DOUT=${_scripts} -DNAMESPACE=glab::embedded
                           "-DITEMS=three_module=${_three}|orbit_controls=${_orbit}|view3d=${_viewer}"
                           -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
                   DEPENDS "${_three}" "${_orbit}" "${_viewer}" ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
                   COMMENT "Embedding the report's 3D view scripts" VERBATIM)

add_library(report snapshot.cpp svg_chart.cpp detail/report_pictures.cpp detail/grasp_section.cpp
                   detail/scene_view.cpp detail/sweep_section.cpp html_report.cpp compare.cpp design_sheet.cpp "${_scripts}")
target_include_directories(report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(report PUBLIC geometry results nlohmann_json::nlohmann_json PRIVATE PNG::PNG PkgConfig::OSMesa
                      gripperlab_warnings)
