materials:
  alu: {young: seventy, poisson: 0.3, density: 2700}
