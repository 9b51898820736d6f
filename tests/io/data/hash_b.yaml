nodes:
  hub:
    position: [0.0, 0, 0]     # same numbers, other spelling
parameters: {e: 7.0e10}
materials:
  alu:
    density: 2700
    young: 70000000000
    poisson: 0.30
