materials:
  steel: {young: 2.1e11, poisson: 0.3, density: 7850}
nodes:
  a: {position: [0, 0, 0]}
substructures:
  arm:
    mesh: {generator: line, length: 1, n_axial: 4}
    placement:
      origin: [1, zero, 0]
    material: steel
    section: {area: 1e-4, iy: 1e-8, iz: 1e-8, torsion_j: 2e-8}
