# Coupling sketches (docs/coupling.md): how LAMMPS, Yade and MercuryDPM would hold the per-pair
# bridge and per-particle liquid. Compiled (not run) against the stand-in types in stubs/,
# which use the hosts' names but are not their headers; the build fails if a sketch stops
# compiling against the library.
add_library(capillary_coupling_sketches OBJECT lammps_pair_capillary.cpp yade_law2_capillary.cpp
                                               mercurydpm_capillary_interaction.cpp)
target_include_directories(capillary_coupling_sketches PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(capillary_coupling_sketches PRIVATE capillary::capillary capillary_project_flags)
target_compile_features(capillary_coupling_sketches PRIVATE cxx_std_17)
