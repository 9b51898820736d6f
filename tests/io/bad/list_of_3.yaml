nodes:
  hub: {position: [0, 0]}
