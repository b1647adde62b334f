# The search mission: loaded after rugbot.yaml and the profile by `sim.launch search:=true`, as the
# run command (`make run`) and test/mission.test do. The planner explores what the victim cameras
# have not looked at, not only what the lasers have not mapped, and goes where the robot can turn.
# Not the defaults of rugbot.yaml: the package rostests measure the robot without them.
# In test/mission.test (the yellow arena, 600 sim-s) 10 runs of 10 found every victim with these.
autonomy:
  search:
    enabled: true
  planner:
    turn_cost: 0.4            # [m per rad] goals ahead are cheaper than goals behind
    turn_clearance: 0.75      # [m] a frontier is looked at from where the robot can still turn round
    view_range: 2.5           # [m] a pocket too narrow to enter is looked into from up to this far
  motion_planner:
    reverse_distance: 2.5     # [m] back along the path out of a dead end where no turn fits
    yield_while_turning: 0    # the turn onto the path does not yield: cut short, it left
                              # Obstacle Avoidance facing into the dead end it turned from
