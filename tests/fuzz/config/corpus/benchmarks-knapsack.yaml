description: >
  0/1 knapsack of Han & Kim 2002: 100 items generated with w ~ U[1,10], p = w + 5, capacity
  half the total weight; 10 individuals, 1 observation each, 1000 generations. Maximised.
objective: knapsack
seed: 1
knapsack:
  items: 100
  instance_seed: 1
qea:
  population: 10
  observations: 1
  generations: 1000
