victims:
- id: 1
  x: 0.9849
  y: 0.1061
