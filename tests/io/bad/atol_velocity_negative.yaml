solver:
  atol_velocity: -1
