# report: the results database (report/results_db.hpp: the runner writes it, reports and exports read it) and the
# reports drawn from it: off-screen OSMesa snapshots (PNG via libpng) and SVG charts in one HTML file. It reads
# results and geometry and never drives a simulation.
find_package(SQLite3 REQUIRED)
find_package(PNG REQUIRED)
add_library(report results_db.cpp results_export.cpp snapshot.cpp svg_chart.cpp detail/report_pictures.cpp detail/grasp_section.cpp detail/grasp_codec.cpp detail/keyframe_codec.cpp html_report.cpp compare.cpp)
target_include_directories(report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(report PUBLIC geometry nlohmann_json::nlohmann_json PRIVATE SQLite::SQLite3 PNG::PNG PkgConfig::OSMesa
                      gripperlab_warnings)
