description: >
  Fig. 8 of the paper: the second QEA process. A 30 s walk with A_x = 3 cm, A_y = 3 cm,
  A_z = 1 cm, A_tau = 1.7 and u_z = 0.6, whose FSR feedback gains k1..k5 (eqs 17-22) are
  optimised by QEA against f2 (eq 24). Without the parameters section (or with
  feedback.enabled=false) `evocpg eval` gives the walk without feedback.
objective: f2
cpg:
  tau: 1.7        # A_tau
  w1: 4.718       # Table I, from the f1 process
  w2: -3.907
gait:
  ax: 0.03        # A_x = 3.0 cm
  ay: 0.03        # A_y = 3.0 cm
  az: 0.01        # A_z = 1.0 cm
  uz: 0.6
feedback:
  enabled: true
walk:
  duration: 30.0
f2:
  kp: 5.0         # paper
  kr: 1.0         # paper
qea:
  population: 10
  observations: 2
  generations: 30
# Gains in 1/N: the posture signals are tens of newtons and eq 1's inputs are of order 1;
# |k| <= 0.005 moves a neuron's input by a fraction of a unit (wider ranges mostly fall).
parameters:
  feedback.k1: {min: -0.005, max: 0.005, bits: 8}
  feedback.k2: {min: -0.005, max: 0.005, bits: 8}
  feedback.k3: {min: -0.005, max: 0.005, bits: 8}
  feedback.k4: {min: -0.005, max: 0.005, bits: 8}
  feedback.k5: {min: -0.005, max: 0.005, bits: 8}
