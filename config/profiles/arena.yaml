# A profile for small arenas (RoboCup Rescue's yellow arena, the simulator's worlds): loaded
# after rugbot.yaml, it overrides only what it names.
#
# Speeds: Table I's V_Fwd = 1.75 m/s crosses a 2 m corridor in about a second, faster than the
# 10 Hz laser lets Eq. (2)-(3) react before the flippers touch.
autonomy:
  obstacle_avoidance:
    v_fwd: 0.45             # V_Fwd [m/s]
    v_rot: 0.40             # V_Rot [m/s]
  motion_planner:
    speed: 0.30
    # In 1-2 m corridors the body-measured side severities pass 0.6 whenever the robot is off the
    # centre line, so the planner yielded within a metre and Obstacle Avoidance wandered: 9 % of
    # the cycles planned, and the robot never left the arena's left half. The collision guard
    # under every behaviour keeps the body off the walls; the planner yields only close to one.
    yield_severity: 0.85
    follow_distance: 3.0    # [m] per run
    timeout: 20.0           # [s] per run
  planner:
    period: 1.5             # [s] PlannerTimer again this soon after a run

# Distances: Table I's are measured from the laser and fit the paper's robot. This model's front
# laser sits 0.36 m behind the flipper tips and 0.32 m from either side (urdf/rugbot.urdf), so
# with Table I's d_min = 0.28 m the front severity reaches 1 only 8 cm inside a wall, and with
# d_sd = 0.31 m a side is at severity 1 only when it touches: Eq. (2)-(3) then drive along walls
# within centimetres and into corners. The same thresholds, measured from the body instead:
situation:
  front_laser:
    d_min: 0.46             # d^F_min: 10 cm before the flippers touch
    d_max: 0.90             # d^F_max
    d_ignore_side: 0.90     # d^F_IgnoreSide (= d_max, as in Table I)
    d_sd: 0.40              # d^F_SD: 8 cm off the side
    d_shd: 0.65             # d^F_SHD
    d_side_max: 0.80        # d^F_SideMax
