# tests of solver/motion
