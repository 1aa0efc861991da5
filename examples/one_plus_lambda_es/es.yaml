description: >
  The user optimiser of examples/one_plus_lambda_es: the (1+lambda) evolution strategy on De
  Jong F2 (Rosenbrock's valley), minimum 0 at (1, 1). Run it with the evocpg-es this example
  builds.
objective: dejong2
optimizer:
  kind: one_plus_lambda
  evaluations: 2000
es:
  offspring: 4
  step: 0.2
