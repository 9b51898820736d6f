materials:
  alu: {young: 70e9, poisson: 0.3, densitY: 2700}
nodes:
  hub: {position: [0, 0, 0]}
  tip: {position: [1, 0, 0]}
substructures:
  tube:
    mesh: {generator: tube, radius: 0.05, length: 1, n_circ: ''''''''''''''''''''''''''''''''''''''8, n_axial: 4}
    mate
  tip: {positihickness: 0
