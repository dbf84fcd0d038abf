# tests of solver/tank
