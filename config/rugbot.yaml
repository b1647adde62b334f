# Parameters of the Rugbot stack, SI units. Each top-level key is a nodelet's private
# namespace. Table I of the paper (Pathak et al., SSRR 2007) with its values converted to SI.

situation:                  # rugbot_perception/situation
  front_laser:              # Table I, Algorithms III.1 and III.2
    f_right_min: 0.0
    f_right_max: 0.375      # 3/8
    f_front_min: 0.375
    f_front_max: 0.625      # 5/8
    f_left_min: 0.625
    f_left_max: 1.0
    d_min: 0.28             # d^F_min [m]
    d_max: 0.60             # d^F_max [m]
    d_ignore_side: 0.60     # d^F_IgnoreSide [m]
    d_sd: 0.31              # d^F_SD [m]
    d_shd: 0.60             # d^F_SHD [m]; gamma = 0.693 / (d_shd - d_sd)
    d_side_max: 0.70        # d^F_SideMax [m]
  priorities:               # static flag priorities S.f_i.p
    obstacle: 0.5
    ditch: 0.9
    roll_pitch: 0.9
    stuck: 0.8
    motors_stalling: 0.8
    ir_detected_victim: 1.0
    motion_detector_detected_victim: 1.0
    detected_victim_waiting_for_user: 1.0
    planner_timer: 0.3
