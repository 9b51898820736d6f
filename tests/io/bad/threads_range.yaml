solver:
  t_end: 3
  threads: 0
