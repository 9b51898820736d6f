materials:
  alu: {young: 70e9, poisson: 0.3, density: 2700}
  steel: {young: 210e9, poisson: 0.3, density: 7800}
  alu: {young: 71e9, poisson: 0.3, density: 2700}
