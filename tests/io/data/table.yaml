motions:
  accel: {law: table, quantity: acceleration, time: [0, 10], value: [2, 2]}
  angle: {law: table, quantity: angle, file: table.csv, axis: [1, 0, 0]}
