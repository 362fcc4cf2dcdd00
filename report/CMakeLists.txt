# report: the results database (report/results_db.hpp: the runner writes it, reports and exports read it) and the
# reports drawn from it. It reads results and geometry and never drives a simulation. OSMesa snapshots and charts
# arrive with the report issue; the dependency is pinned here so the build already proves it is found.
find_package(SQLite3 REQUIRED)
add_library(report results_db.cpp summary_report.cpp)
target_include_directories(report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(report PUBLIC geometry nlohmann_json::nlohmann_json PRIVATE SQLite::SQLite3 PkgConfig::OSMesa
                      gripperlab_warnings)
