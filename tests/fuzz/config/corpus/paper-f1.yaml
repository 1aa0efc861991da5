description: >
  First QEA process of the paper (Sec. III-D): the free weights w1, w2 of Table I against
  f1 (eq 23), a quarter-period lag of y3-y4 behind y1-y2 and unit amplitudes. No physics.
objective: f1
seed: 1
cpg:
  tau: 1.0        # s, the paper's A_tau (Fig. 7)
  tau_ratio: 0.5  # tau/tau' (paper)
  beta: 2.5       # not in the paper; see experiments/README.md, Interpretation
  u0: 1.7886      # not in the paper; 1/0.5591: the paper's weights then give unit amplitude
f1:
  kp: 5.0         # paper
  ka: 1.0         # the paper's "1.0" printed as k_r in Sec. IV-A
qea:
  population: 10
  observations: 2
  generations: 100
parameters:
  cpg.w1: {min: 0.0, max: 8.0, bits: 16}
  cpg.w2: {min: -8.0, max: 0.0, bits: 16}
