# tests of solver/geometry
