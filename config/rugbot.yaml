# Parameters of the Rugbot stack, SI units. Each top-level key is a nodelet's private
# namespace. Table I of the paper (Pathak et al., SSRR 2007) with its values converted to SI.

ground_filter:              # rugbot_perception/ground_filter: scan_front -> scan_front_level for the Situation
                            # and the autonomy (the SLAM keeps scan_front)
  margin: 0.1               # [m] a return this far or more below the ground the robot stands on (level frame, by
                            # the IMU) is the ground lower down, not an obstacle: +Inf (0: off)
  imu_max_age: 0.5          # [s] without an attitude this recent the scan passes unchanged
  base_frame: base_link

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
    beams: 682              # what scan_front should carry; another count is warned about, and
                            # the sectors follow the real count
  inclined_laser:           # Eq. (1) and Remark 3.2; the mount comes from tf (urdf/rugbot.urdf)
    max_beam_angle: 0.8727  # only beams within +-50 deg [rad]
    front_half_angle: 0.2618  # |a| < 15 deg is the front, beyond left or right [rad]
    obstacle_min: 0.03      # h_l^o [m]
    obstacle_max: 0.13      # h_u^o [m]
    fall_min: 0.04          # h_l^f [m]
    fall_max: 0.18          # h_u^f [m]
    swath_half_width: 0.40  # [m] a fall raises DITCH only this near the centre line (in the way forward); further out
                            # (past a ramp's open side) it is a side severity only
    median_beams: 5         # heights are the median of this many neighbouring beams (1: off)
    max_slope: 0.364        # [m a metre driven] a rise or fall that grew no faster is a slope (a ramp's crest or
                            # foot), not a ditch or a step: tan 20 deg (0: off)
    slope_flat: 0.02        # [m] heights within this are flat ground
    beams: 682
    max_age: 0.3            # [s] an inclined scan further behind the front scan is not applied ...
    silent_after: 1.0       # [s] ... and none for this long: the inclined laser counts as blind (fail closed)
    calibration_scans: 20   # scans averaged by ~calibrate_inclined_laser
    calibration_timeout: 10.0  # [s] wall time to wait for them
    calibration_file: ""    # "" = $ROS_HOME/rugbot/inclined_laser_calibration.txt
  stuck:                    # Sec. III-D.1
    sample_period: 0.5      # Delta T_S [s], Table I
    window: 10              # N_w samples
    min_translation: 0.05   # [m] over the window
    min_rotation: 0.10      # [rad] over the window
    min_drive_speed: 0.0    # [m/s] a command at or below this is a deliberate stop, not trying to move
  attitude:                 # RollPitch from the gyro [rad]
    roll_warn: 0.35
    roll_max: 0.61
    pitch_warn: 0.44
    pitch_max: 0.70
  victims:                  # the victim flags, from rugbot_victims/victim_tracker's `victims`
    recent: 2.0             # [s] IrDetectedVictim / MotionDetectorDetectedVictim last this long
    wait_timeout: 60.0      # [s] DetectedVictimWaitingForUser: how long a pending victim waits
    obstacle_radius: 0.4    # [m] found victims are discs this wide in the front scan: they lie below the
                            # front laser, and the inclined laser meets them only at the flippers (0: off)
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

swissranger_filter:         # rugbot_perception/cloud_filter on swissranger/points (time of flight)
  target_frame: odom        # 'map' once SLAM publishes map -> odom
  min_range: 0.15           # [m]
  max_range: 5.0            # [m]
  jump_abs: 0.05            # [m] neighbour support: within jump_abs + jump_rel * range
  jump_rel: 0.03
  min_support: 3            # of 8 neighbours (flying pixels have none)
  voxel: 0.025              # [m] PCL VoxelGrid leaf (0: off)
  body_min: [-0.30, -0.32, -0.05]  # [m] the robot's box in base_link, cut out
  body_max: [0.56, 0.32, 0.45]

stereo_filter:              # rugbot_perception/cloud_filter on stereo/points
  target_frame: odom
  min_range: 0.3            # [m] stereo has no depth this close
  max_range: 3.5            # [m] depth noise grows with range squared: beyond, it speckles the map
  jump_abs: 0.05
  jump_rel: 0.05
  min_support: 3            # speckle is a lone depth
  voxel: 0.025
  body_min: [-0.30, -0.32, -0.05]
  body_max: [0.56, 0.32, 0.45]

octomap:                    # rugbot_perception/octomap
  frame: odom
  resolution: 0.05          # [m]
  prob_hit: 0.7
  prob_miss: 0.4
  clamping_min: 0.12
  clamping_max: 0.97
  max_range: 5.0            # [m] longer rays mark free space only up to this
  clouds: [swissranger/points_filtered, stereo/points_filtered]
  sensor_frames: [swissranger_link, stereo_link]  # where each cloud's rays start
  chunk_voxels: 16          # markers are sent per chunk of 16^3 voxels that changed
  points_rate: 1.0          # [Hz] octomap_points (every occupied voxel)
  grid_rate: 1.0            # [Hz] octomap_grid (the 2D projection)
  binary_rate: 0.2          # [Hz] octomap_binary
  floor_z: 0.05             # [m] projection: voxels within +-floor_z are floor
  obstacle_min_z: 0.10      # [m] voxels from here ...
  obstacle_max_z: 0.50      # ... to here block the robot (higher ones are overhangs it passes under)
  drop_z: 0.10              # [m] voxels this far below the floor are a drop-off
  prune_every: 100          # clouds between prunes (memory only)
  path: ""                  # ~save's default file; "" = $ROS_HOME/rugbot/octomap.bt

autonomy:                   # rugbot_autonomy/autonomy
  rate: 10.0                # [Hz] watchdog: cycles run on every Situation, and at this rate without
  stale_timeout: 0.5        # [s] without a Situation, scan or odometry (once each came): zero speed
  last_repeat_priority: 0.5 # LastRepeatPriority of Algorithm III.3
  default_behaviour: obstacle_avoidance
  odom_frame: odom
  behaviours:               # Algorithm III.3 scores each; a tie goes to the first listed
    - {name: victim_found, type: rugbot_autonomy/VictimFound}
    - {name: back_off, type: rugbot_autonomy/BackOff}
    - {name: motion_planner, type: rugbot_autonomy/MotionPlanner}
    - {name: obstacle_avoidance, type: rugbot_autonomy/ObstacleAvoidance}
  obstacle_avoidance:       # Eq. (2) and (3)
    priority: 0.5
    flags: {obstacle: 1.0}
    v_fwd: 1.75             # V_Fwd [m/s], Table I
    v_rot: 1.25             # V_Rot [m/s], Table I
  victim_found:             # stops and waits for the operator; not interruptible
    priority: 1.0
    flags: {ir_detected_victim: 1.0, motion_detector_detected_victim: 1.0, detected_victim_waiting_for_user: 1.0}
    timeout: 60.0           # [s] without an answer it drives on (situation/victims/wait_timeout too)
  back_off:                 # reverse along the trail, then Largest Opening
    priority: 0.8
    flags: {stuck: 1.0, ditch: 1.0, roll_pitch: 1.0, motors_stalling: 1.0}
    distance: 0.4           # [m] reversed
    max_distance: 2.4       # [m] in all, reversing further while a turn would swing a corner into something: out
                            # of a dead end 2 m deep and too narrow to turn in (within the 3 m trail kept)
    speed: 0.25             # [m/s] reversing
    max_time: 6.0           # [s] reversing ends after this even if short of distance
    lookahead: 0.25         # [m] of trail taken beyond distance, to steer by at its end
    max_turn_rate: 1.0      # [rad/s]
    retries: 3              # a 5th start that ran (1 + 3 retries) within retry_window stops autonomy, asks for help
    retry_window: 30.0      # [s]
    exclude_half: 0.6       # [rad] openings this near the trouble's direction are left out
    track_width: 0.42       # [m] the belts' centre lines (urdf, rugbot_driver::TrackDriveParams)
    sweep_radius: 0.7       # [m] the turn to the opening stops when a corner would hit something
    opening: {open_range: 1.2, min_width: 0.7, turn_rate: 0.8, min_turn_rate: 0.3, tolerance: 0.1, timeout: 8.0}
    # Wedged where neither a way back nor a turn is free: slow arcs out, planned on the guard
    # (speed [m/s], turn_rate [rad/s], duration [s] each arc, reach [m] from the start, max_poses)
    escape: {speed: 0.2, turn_rate: 0.3, duration: 0.3, reach: 0.5, max_poses: 120}
  motion_planner:           # turns onto, then follows, the path to the best frontier
    priority: 1.0
    flags: {planner_timer: 1.0}
    speed: 0.35             # [m/s] along the path, times (1 - front obstacle severity)
    follow_distance: 1.5    # [m] per run (0: turn onto the path only, as in the paper)
    lookahead: 0.4          # [m]
    max_turn_rate: 0.8      # [rad/s]
    turn_tolerance: 0.25    # [rad] facing the path this closely, it starts to follow
    goal_tolerance: 0.3     # [m]
    max_plan_age: 3.0       # [s] an older plan is not used
    timeout: 12.0           # [s] per run
    yield_severity: 0.6     # obstacle severity (front, left or right) that hands over to Obstacle Avoidance
    yield_while_turning: 1  # 0: only while following the path (the turn onto it does not yield)
    avoid_rate: 0.3         # [m/s] Eq. (2)-(3)'s turning term added to the path's command
    min_run_time: 2.0       # [s] a run that yields sooner was not a try at its goal
    reverse_distance: 0.0   # [m] per run, backing along a path that leads behind where no turn fits
                            #   (out of a dead end narrower than a turn); 0: off, it yields
    reverse_speed: 0.25     # [m/s]
    dead_end_range: 1.5     # [m] only where a wall is this close ahead (base_link); in the open it yields
    sweep_radius: 0.7       # [m] a turn in place needs this circle around base_link free
    min_progress: 0.15      # [m] closer to the goal per run, or the run failed
    max_failures: 2         # failed runs in a row on one goal blacklist it
    track_width: 0.42
  track_width: 0.42         # [m] between the belts' centre lines (urdf, rugbot_driver::TrackDriveParams)
  guard:                    # the collision guard under every behaviour (not teleop)
    min_x: -0.30            # [m] the body's box in base_link, flippers included
    max_x: 0.56
    min_y: -0.32
    max_y: 0.32
    margin: 0.03            # [m]
    horizon: 0.6            # [s] a command is checked this far along its arc
    memory: 60.0            # [s] scans remembered at most (the laser does not see beside and behind)
    memory_distance: 3.0    # [m] and until the robot has travelled this far: drift grows with travel
    drift: 0.08             # [m a metre travelled] added to a remembered point's margin (measured in the
                            # arena's corners: 6-10 cm of odometry drift in about 1.2 m of reversing and turning)
    relearn_distance: 0.3   # [m] after the guard held the robot 3 x stuck_after and forgot its memory, only
    relearn_radius: 1.0     # [m] forward arcs this gentle, until the laser has driven this far ahead
    relearn_speed: 0.1      # [m/s] and when the behaviour's command is refused, a straight creep (not towards a ditch)
    stuck_after: 2.0        # [s] the guard holding the robot (nothing, or under 2 cm/s), or an interruptible
                            # behaviour standing still, this long raises Stuck
    victim_radius: 0.4      # [m] found victims (not rejected) are kept off as discs this wide (0: off)
    view_tolerance: 0.05    # [m] a newer scan supersedes a remembered point only where its beam there is valid
                            # and reaches within this of it; an invalid beam (NaN, an error code) keeps it
    map_wall_radius: 2.5    # [m] the SLAM map's walls this near are kept off too where the latest scan does
                            # not look: the memory ends after memory_distance, the map does not (0: off)
    # What lies below the front laser's plane (a victim not yet found, a low box): the SwissRanger's
    # points on steep surfaces between these heights, remembered beside the scans. "" turns it off.
    depth_cloud: swissranger/points
    depth_horizontal_fov: 0.829   # [rad] the camera's view: a newer cloud drops older points only within it
    depth_vertical_fov: 0.691
    depth_min_range: 0.3          # [m]
    depth_hold: 1.0               # [s] and only points at least this old: one frame that misses a lying
                                  # victim's head (its steepness flickers near the camera) keeps it
    obstacle_min_height: 0.17     # [m] above the 15 cm steps the flippers climb
    obstacle_max_height: 0.50     # [m] the body's height
    obstacle_min_rise: 0.06       # [m] steepness is judged over this rise, above the depth noise
    obstacle_max_run: 1.0         # [m run per m rise] steeper than 45 deg is an obstacle; a 15 deg ramp runs 3.7
  planner:                  # the motion planner thread, on `map` (frontier exploration)
    period: 3.0             # [s] PlannerTimer is raised this long after the planner last ran
    occupied_threshold: 50  # [%]
    inscribed_radius: 0.40  # [m] half the robot's width and a margin: paths keep this off walls
    inflation_radius: 0.8   # [m] and prefer this
    inflation_cost: 4.0
    escape_radius: 0.5      # [m]
    min_frontier_cells: 6
    min_goal_distance: 0.5  # [m]
    blacklist_radius: 0.5   # [m]
    blacklist_time: 120.0   # [s] a failed goal is left out this long (0: for ever)
    turn_cost: 0.0          # [m per rad] of turning onto a frontier's path: goals ahead are cheaper (0.4 with search)
    turn_clearance: 0.0     # [m] a frontier's goal is the last cell on the way to it this far from walls and
                            # unexplored cells, where the robot turns round (0.75 with search: 0.7 m sweep
                            # radius): a narrow dead end is looked into from its mouth (0: off)
    view_range: 0.0         # [m] a mapped frontier no path reaches (a pocket narrower than the robot) is looked
                            # into from the cheapest reachable cell within this range that sees it, facing it
                            # (2.5 with search; 0: off, such frontiers are left out)
  search:                   # where the victim cameras have looked; the planner also explores the rest
    enabled: false          # opt in: it finds the victims the lasers map from afar, but sends the robot into
                            # dead ends it cannot turn round in (docs/design-decisions.md, "Search coverage");
                            # config/search.yaml turns it on with the planner's rules for it (make run does)
    range: 3.5              # [m] the detectors find a victim this far off (a torso is 300 px of the
                            # thermal image at 4 m; the SwissRanger places it to 5 m)
    fov: 0.785              # [rad] the thermal camera's (every victim is warm; the webcam's is wider)
    footprint_radius: 0.6   # [m] around the robot counts as looked at
    victim_radius: 0.3      # [m] a victim centred this near a looked-at cell shows part of itself there

slam:                       # rugbot_mapping/slam; the one parameter set, also of scripts/slam-offline and
                            # bench slam_bench (docs: src/rugbot_mapping/README.md, "Parameters")
  matching: true            # scan matching and loop closure (false: odometry alone, the baseline)
  map_rate: 1.0             # [Hz] the live map's publication
  resolution: 0.05          # [m] the map's cells
  max_range: 30.0           # [m] longer returns only clear space
  max_free_range: 8.0       # [m] a beam without a return clears this far (a SICK sees 10 % black to 10 m;
                            # beyond, no return means glass or a window as often as free space)
  max_tilt: 0.17            # [rad] scans taken tilted more (a ramp) are skipped
  matcher_levels: 3         # the grid matcher's coarse-to-fine levels
  matcher_max_correction: 0.5  # [m] a grid match moving the prior further is refused
  icp_iterations: 20        # point-to-line ICP after the grid match
  icp_max_distance: 0.25    # [m] ICP's pairing gate, first iterations ...
  icp_min_distance: 0.08    # [m] ... shrinking to this ...
  icp_gate_per_metre: 0.02  # [m/m] ... but never below this times the hit's range (far walls' points lie apart)
  icp_huber: 0.02           # [m] residuals beyond count linearly
  icp_prior_weight: 0.01    # the odometry's pull on the match, per pair, as a share of one pair's
  icp_max_correction: 0.3   # [m] an ICP result this far from its start is refused
  icp_keyframes: 8          # the front end's ICP reference: the last keyframes' lines
  recover_below: 0.7        # a front-end match with fewer ICP inliers is searched again ...
  recover_window: 0.3       # [m] ... this far around the prior ...
  recover_angle_window: 0.6 # [rad] ... and this far in heading
  doubt_below: 0.3          # fewer inliers even then: the scan stays out of the map ...
  doubt_jump: 0.3           # [m] ... as does one matched this far from its prior ...
  doubt_turn: 0.35          # [rad] ... or turned this far ...
  doubt_max_run: 5          # ... unless this many in a row were (new ground, not a glitch)
  keyframe_distance: 0.25   # [m] a keyframe after this much travel ...
  keyframe_angle: 0.25      # [rad] ... or turning
  local_keyframes: 20       # the front end's local map: the last keyframes
  loop_min_separation: 40   # keyframes between a loop's two ends, at least
  loop_radius: 3.5          # [m] loop candidates within this of the estimate
  loop_candidates: 3        # tried per search (0: no loop closure)
  loop_every: 2             # keyframes between searches
  loop_window: 0.4          # [m] the correlative search's half width ... (right after a closure)
  loop_window_growth: 0.02  # ... widened this much per metre since the last closure ...
  loop_max_window: 2.5      # [m] ... up to this
  loop_angle_window: 0.4    # [rad]
  loop_min_score: 0.68      # mean occupancy at the scan's endpoints to accept a closure ...
  loop_min_inliers: 0.6     # ... and share of them on the submap's lines after ICP
  loop_sigma: 0.05          # [m] a closure's error in a room
  loop_max_chi2: 25.0       # a closure this far out after optimising is dropped

victim_tracker:             # rugbot_victims/victim_tracker
  map_frame: map            # victims on the SLAM's map: odometry's drift would move them
  merge_distance: 0.5       # [m]
  min_detections: 2         # a place detected this often is a victim (one detection is mostly noise)
  sight_depth: 1.0          # [m] a blob on a victim's line of sight this near it is that victim (0: off)
  behind_wall: 0.35         # [m] a detection this far beyond a wall of the map on its line of sight is the depth
                            # of the blob's fringe, not of the body: dropped (0: off)
  co2_radius: 1.5           # [m] CO2 at the robot supports victims this close to it
  report_directory: ""      # "" = $ROS_HOME/rugbot/victims/<start time>/ (victims.md and images)

motion_detector:            # rugbot_victims/motion_detector (webcam, Sec. III-B)
  work_width: 160           # [px] frames are reduced to this width first
  calibration_frames: 4     # frame differences that measure the noise (0.8 s at 5 Hz)
  k_sigma: 5.0              # change beyond k_sigma noise sigmas is motion
  min_threshold: 6.0        # [grey levels]
  min_area: 0.002           # fraction of the image
  confirm_frames: 3         # frames in a row with motion at the same place
  max_jump: 0.15            # [fraction of the width] between them
  max_gap: 1                # frames without motion a streak survives (turning points)
  horizontal_fov: 1.047     # [rad] of the webcam
  centre_beyond: 0.15       # [m] the depth behind a blob is the body's near side: its centre is this much farther
  min_coverage: 0.3         # the depth points' density behind a blob against where the SwissRanger sees (about 1
                            # for a blob in its view); less, and the blob lies mostly outside its view: no place
  surface_gap: 0.2          # [m] the points behind a blob split into surfaces at range jumps this large; the one
                            # deepest inside the blob is the body (not the wall beyond it or a frame before it)
  frame_rate: 5.0           # [Hz] for victims/motion_still_time
  still_speed: 0.02         # [m/s] below this (and still_turn) the robot stands still
  still_turn: 0.03          # [rad/s]

thermal_detector:           # rugbot_victims/thermal_detector (Sec. III-D.4)
  min_temperature: 30.0     # [deg C] the human band
  max_temperature: 40.0
  decoy_temperature: 45.0   # a warm region touching anything hotter is a heater
  min_area: 0.003           # fraction of the image
  decoy_margin: 2           # [px]
  horizontal_fov: 0.785     # [rad] of the thermal camera
  centre_beyond: 0.15       # [m] as motion_detector
  min_coverage: 0.3         # as motion_detector
  surface_gap: 0.2          # [m] as motion_detector

co2_monitor:                # rugbot_victims/co2_monitor
  rise: 300.0               # [ppm] above the background that counts as evidence
  full_evidence: 1500.0     # [ppm] above the background for confidence 1
  background_rate: 5.0      # [ppm/s] the background climbs at most this fast
  fresh_air: 420.0          # [ppm] starting background, unless the first reading is lower
