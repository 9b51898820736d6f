materials:
  alu: {young: 70e9, poisson: 0.3, density: 2700}
nodes:
  hub: {position: [0, 0, 0]}
substructures:
  tube:
    mesh: {generator: tube, radius: 0.05, length: 1, n_circ: 8, n_axial: 4, symmetry: half}
    placement: {rotation: {axis: [1, 0, 0], angle: 0.3}}
    material: alu
    thickness: 0.001
