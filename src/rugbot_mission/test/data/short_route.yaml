# sim_log.test's route: the symmetric building's first room and back, then 4 m along the corridor.
symmetric_building:
  start: [-12, 0, 0]
  waypoints:
    - [-10, 0]
    - [-10, 3]
    - [-10, 0]
    - [-6, 0]
