# include test: later includes override earlier ones, this file overrides both
include: [inc_a.yaml, sub/inc_b.yaml]
parameters:
  z: 3
  derived: ${x + 10 * y}
materials:
  alu: {density: 2800}
