# include test: the first base file
parameters:
  x: 1
  y: 1
  z: 1
materials:
  alu: {young: 70e9, poisson: 0.3, density: 2700}
