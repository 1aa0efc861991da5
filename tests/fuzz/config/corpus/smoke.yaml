description: >
  CI smoke optimisation: QEA of the Fig. 8 walk's feedback gains against f2 (eq 24), shortened
  to 3 s walks, 3 generations of 4 x 2 candidates, evaluated over Cyclone DDS by 2 local
  workers on loopback. `scripts/test` runs it (ctest label `smoke`) with a kill-and-resume.
objective: f2
cpg:
  tau: 1.7
  w1: 4.718
  w2: -3.907
gait:
  ax: 0.03
  ay: 0.03
  az: 0.01
  uz: 0.6
feedback:
  enabled: true
walk:
  duration: 3.0
f2:
  kp: 5.0
  kr: 1.0
qea:
  population: 4
  observations: 2
  generations: 2
evaluator:
  kind: dds
  spawn: 2
  min_workers: 2
  dds_config: dds/loopback.xml
parameters:
  feedback.k1: {min: -0.005, max: 0.005, bits: 8}
  feedback.k2: {min: -0.005, max: 0.005, bits: 8}
  feedback.k3: {min: -0.005, max: 0.005, bits: 8}
  feedback.k4: {min: -0.005, max: 0.005, bits: 8}
  feedback.k5: {min: -0.005, max: 0.005, bits: 8}
