# tests of solver/core
