description: >
  De Jong F2 (Rosenbrock, 2 variables in [-2.048, 2.048], 25 bits each) with the settings of
  Han's own QEA harness: 15 individuals, 2 observations, local migration every generation in
  groups of 3, global migration every 100, 1000 generations. Checks the optimiser.
objective: dejong2
seed: 1
qea:
  population: 15
  observations: 2
  generations: 1000
  local_group: 3
  local_period: 1
  global_period: 100
