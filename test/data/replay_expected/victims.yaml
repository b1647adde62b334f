victims:
- id: 1
  x: 0.6415
  y: 0.0713
