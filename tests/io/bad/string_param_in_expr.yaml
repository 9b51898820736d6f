parameters:
  symmetry: half
  n: ${2 * symmetry}
