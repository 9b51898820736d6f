parameters:
  radius: 0.05
  area: ${pi*(radius^2 - 0.04^2}
