description: >
  The robust-walking problem at its smallest, for tests and a first look: Fig. 8's gait on
  2 s walks in MuJoCo, its feedback gains optimised against the mean eq 24 over 3 disturbed
  walks a candidate (pushes from any direction, slopes, a late controller), a new scenario
  set each generation.
objective: f2
cpg:
  tau: 1.7
gait:
  ax: 0.03
  ay: 0.03
  az: 0.01
  uz: 0.6
feedback:
  enabled: true
walk:
  duration: 2.0
sim:
  engine: mujoco
qea:
  population: 3
  observations: 2
  generations: 2
scenarios:
  count: 3
  redraw_every: 1
  push:
    impulse_min: 0.5
    impulse_max: 1.5
    time_min: 0.5
    time_max: 1.5
  slope:
    angle_max: 0.03
  model:
    control_delay_max: 2
parameters:
  feedback.k1: {min: -0.005, max: 0.005, bits: 8}
  feedback.k2: {min: -0.005, max: 0.005, bits: 8}
  feedback.k3: {min: -0.005, max: 0.005, bits: 8}
  feedback.k4: {min: -0.005, max: 0.005, bits: 8}
  feedback.k5: {min: -0.005, max: 0.005, bits: 8}
