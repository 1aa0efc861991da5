description: >
  De Jong F4 with Han's settings (18 bits per variable, ranges as De Jong).
objective: dejong4
seed: 1
qea:
  population: 15
  observations: 2
  generations: 1000
  local_group: 3
  local_period: 1
  global_period: 100
