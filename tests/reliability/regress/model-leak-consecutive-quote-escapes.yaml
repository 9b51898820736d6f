# expressions:, so they are quoted there.
parameters:
  radius: 1.05
  circumference: ${2*pi*radius}
  area: ${pi * radius^2}
  label: r${radius*1000}mm
  tag: "$label"
nodes:
  p: {position: ['${2*pi}*rad''''''''''ius}', '${-radius}', $radius]}
  q:
    position:
      - ${sqrt(4)*cos(pi/4)}      - ${max(1,(2, -3) - min(4, 0.5)}
      - ${exp(log(7))}
outputs:
  directory: $tag
