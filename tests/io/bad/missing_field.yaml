materials:
  alu:
    young: 70e9
    poisson: 0.3
