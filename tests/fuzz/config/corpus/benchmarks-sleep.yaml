description: >
  The sleep benchmark objective: each evaluation sleeps 20-200 ms (uniform, drawn from the
  task's seed) and returns the sphere of its 3 values, so a run over DDS workers measures
  what distribution costs at that task length, with no computation. Generations of 64 tasks
  (qea.population x qea.observations); benchmarks/scale_bench.py overrides the sizes.
objective: sleep
seed: 1
sleep:
  min_ms: 20
  max_ms: 200
  spread: uniform
  dimensions: 3
qea:
  population: 32
  observations: 2
  generations: 5
