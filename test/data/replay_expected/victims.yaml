victims:
- id: 1
  x: -0.9853
  y: -0.1066
