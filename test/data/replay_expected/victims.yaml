victims:
- id: 1
  x: 0.7854
  y: 0.1067
