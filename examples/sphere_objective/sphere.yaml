description: >
  The user objective of examples/sphere_objective: QEA on the 4-D shifted sphere, minimum 0
  at x_i = 1. Run it with the evocpg-sphere this example builds.
objective: sphere
sphere:
  dimensions: 4
  center: 1.0
qea:
  population: 10
  observations: 2
  generations: 150
