# tests of solver/flow
