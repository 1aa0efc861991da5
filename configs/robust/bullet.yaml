description: >
  Robust walking in Bullet (configs/robust/mujoco.yaml in the other engine): the feedback gains of eqs 17-22 and the gait's own parameters
  (double-support band, stride, sway, step height, pelvis height, period, arm swing)
  evolved against the mean eq 24 over 8 walks a candidate, each under a disturbance drawn
  from the ranges below, a new set each generation (common random numbers within one).
  `evocpg experiment robust` trains on it and measures the result on held-out scenarios
  and edge curves (experiments/README.md, "Evolving robustness").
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
  duration: 8.0
sim:
  engine: bullet
# 240 candidates (1 920 walks) a run; experiment robust gives random search and CMA-ES the
# same budget (optimizer.evaluations) and CMA-ES a population of 12.
qea:
  population: 6
  observations: 2
  generations: 19
scenarios:
  count: 8
  seed: 1
  redraw_every: 1
  min_speed: 0.045     # m/s the gait commands at least (Fig. 8's: 0.051)

  push:
    count: 1
    impulse_min: 0.5
    impulse_max: 4.0
    time_min: 2.0
    time_max: 5.0
    duration: 0.1
  slope:
    angle_max: 0.07      # 4 degrees, rising towards any direction
  friction_min: 0.5
  friction_max: 1.0
  model:
    mass_scale_min: 0.9
    mass_scale_max: 1.1
    servo_gain_scale_min: 0.8
    servo_gain_scale_max: 1.2
    effort_scale_min: 0.8
    control_delay_max: 2
  fsr:
    noise_max: 1.0
    bias: 0.5
parameters:
  feedback.k1: {min: -0.03, max: 0.03, bits: 8}
  feedback.k2: {min: -0.03, max: 0.03, bits: 8}
  feedback.k3: {min: -0.03, max: 0.03, bits: 8}
  feedback.k4: {min: -0.03, max: 0.03, bits: 8}
  feedback.k5: {min: -0.03, max: 0.03, bits: 8}
  gait.uz: {min: 0.2, max: 0.85, bits: 8}
  gait.ax: {min: 0.005, max: 0.035, bits: 8}
  gait.ay: {min: 0.01, max: 0.07, bits: 8}
  gait.az: {min: 0.002, max: 0.03, bits: 8}
  gait.zc: {min: 0.17, max: 0.245, bits: 8}
  cpg.tau: {min: 0.6, max: 3.0, bits: 8}
  gait.a_theta: {min: 0.0, max: 0.4, bits: 8}
