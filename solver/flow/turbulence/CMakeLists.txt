# sources of solver/flow/turbulence
