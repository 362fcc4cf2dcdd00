# sim: dynamic grasp simulation on Simbody (paper Section 3.2). Its sources arrive with the simulation issue; until
# then it is an interface target that pins its dependencies, so the build already proves they are found.
add_library(sim INTERFACE)
target_link_libraries(sim INTERFACE geometry SimTKsimbody SimTKmath SimTKcommon fcl)
