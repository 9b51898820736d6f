materials:
  alu: {young: 70e9, poisson: 0.3, density: 2700}
nodes:
  hub: {position: [0, 0, 0]}
  tip: {position: [1, 0, 0]}
substructures:
  tube:
    mesh: {generator: tube, radius: 0.05, length: 1, n_circ: 8, n_axial: 4}
    material: alu
    thickness: 0.001
    interfaces:
      root: {set: root, node: hub}
      tip: {set: tip, node: tip}
    reduction: {strategy: model1, stress_pairs: constrain}
