materials:
  alu: {young: 70e9, poisson: 0.5, density: 2700}
