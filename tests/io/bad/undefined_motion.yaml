materials:
  alu: {young: 70e9, poisson: 0.3, density: 2700}
nodes:
  hub: {position: [0, 0, 0]}
  tip: {position: [1, 0, 0]}
motions:
  spin: {law: spinup, omega_s: 4, t_s: 15}
joints:
  drive: {type: prescribed_rotation, node: hub, motion: spn}
