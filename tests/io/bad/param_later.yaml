parameters:
  area: ${pi * radius^2}
  radius: 0.05
