# A slower profile for small arenas (RoboCup Rescue's yellow arena, the simulator's worlds): loaded
# after rugbot.yaml, it overrides only speeds. Table I's V_Fwd = 1.75 m/s crosses a 2 m corridor in
# about a second, faster than the 10 Hz laser lets Eq. (2)-(3) react before the flippers touch.
autonomy:
  obstacle_avoidance:
    v_fwd: 0.45             # V_Fwd [m/s]
    v_rot: 0.40             # V_Rot [m/s]
  motion_planner:
    speed: 0.30
