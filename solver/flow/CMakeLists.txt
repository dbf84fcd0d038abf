# sources of solver/flow
