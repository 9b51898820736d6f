parameters:
  radius: 0.05
nodes:
  hub: {position: [$radiu, 0, 0]}
