# sources of solver/geometry
