# include test: second base, in a subfolder; its own include is relative to it
include: inc_d.yaml
parameters:
  y: 2
  z: 2
