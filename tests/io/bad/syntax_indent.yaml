materials:
  alu:
    young: 1
   poisson: 0.3
