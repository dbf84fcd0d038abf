# tests of solver/flow/turbulence
