parameters:
  e: 70e9
materials:
  alu: {young: $e, poisson: 0.3, density: 2701}
nodes:
  hub: {position: [0, 0, 0]}
