# sources of solver/tank
