solver:
  t_end: 3
  factorization: mumsp
