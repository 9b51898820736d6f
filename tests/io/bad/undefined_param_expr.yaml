parameters:
  radius: 0.05
nodes:
  hub: {position: [0, '${2*pi*radius + offset}', 0]}
