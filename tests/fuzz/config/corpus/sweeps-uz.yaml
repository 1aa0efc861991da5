description: >
  The Fig. 7 walk (configs/paper/fig7-uz04.yaml: A_x = 1.5 cm, A_y = 3 cm, A_z = 1 cm,
  A_tau = 1) at u_z = 0, 0.2, 0.4 and 0.6, three seeds each. The walk itself has no
  randomness, so each point is a QEA run (seeded) of the FSR feedback gains k1..k5 against
  f2 (eq 24), the paper's second process, on 10 s walks: how much feedback can recover at
  each width of the double-support band. `evocpg sweep configs/sweeps/uz.yaml --out DIR`.
objective: f2
cpg:
  tau: 1.0
  w1: 4.718
  w2: -3.907
gait:
  ax: 0.015
  ay: 0.03
  az: 0.01
  uz: 0.4
feedback:
  enabled: true
walk:
  duration: 10.0
f2:
  kp: 5.0
  kr: 1.0
qea:
  population: 5
  observations: 2
  generations: 10
parameters:
  feedback.k1: {min: -0.005, max: 0.005, bits: 8}
  feedback.k2: {min: -0.005, max: 0.005, bits: 8}
  feedback.k3: {min: -0.005, max: 0.005, bits: 8}
  feedback.k4: {min: -0.005, max: 0.005, bits: 8}
  feedback.k5: {min: -0.005, max: 0.005, bits: 8}
sweep:
  grid:
    gait.uz: [0.0, 0.2, 0.4, 0.6]
    seed: [1, 2, 3]
