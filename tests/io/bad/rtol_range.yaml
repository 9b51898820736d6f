solver:
  t_end: 3
  rtol: 1.5
