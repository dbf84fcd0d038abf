# sources of solver/motion
