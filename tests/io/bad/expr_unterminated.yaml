parameters:
  radius: 0.05
  circ: ${2 * pi # radius}
