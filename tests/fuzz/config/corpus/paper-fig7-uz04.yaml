description: >
  Fig. 7 of the paper, u_z = 0.4: a 30 s open-loop walk of HSR-IX with A_x = 1.5 cm,
  A_y = 3 cm, A_z = 1 cm, A_tau = 1, no feedback. `evocpg eval` reports f2 (eq 24) and the
  walk's metrics; `evocpg trace` its time series.
objective: f2
cpg:
  tau: 1.0        # A_tau
  w1: 4.718       # Table I, from the f1 process
  w2: -3.907
gait:
  ax: 0.015       # A_x = 1.5 cm
  ay: 0.03        # A_y = 3.0 cm
  az: 0.01        # A_z = 1.0 cm
  uz: 0.4
feedback:
  enabled: false
walk:
  duration: 30.0
