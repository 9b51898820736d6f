parameters:
  w: 4
