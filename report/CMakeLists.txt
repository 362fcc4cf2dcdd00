# report: HTML reports with off-screen (OSMesa) snapshots. It reads results and geometry and never drives a
# simulation. Its sources arrive with the report issue; until then it is an interface target that pins its
# dependencies, so the build already proves they are found.
add_library(report INTERFACE)
target_link_libraries(report INTERFACE geometry PkgConfig::OSMesa)
