materials:
  alu: {young: 70e9, poisson: 0.3, density: 2700}
nodes:
  hub: {position: [0, 0, 0]}
  tip: {position: [1, 0, 0]}
point_masses:
  m: {node: tip, mass: -55}
