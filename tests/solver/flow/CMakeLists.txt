# tests of solver/flow
add_subdirectory(turbulence)
