# What the autonomy is doing, published every cycle.
uint8 STOPPED = 0    # autonomy off; the base gets zero speeds unless teleoperated
uint8 RUNNING = 1    # a behaviour drives the robot
uint8 TELEOP = 2     # the operator drives; autonomy resumes only on autonomy/start
uint8 STALE = 3      # running, but sensor data is stale: zero speeds

std_msgs/Header header
uint8 mode
string behaviour     # the winning behaviour's name, empty when none runs
string[] flags_set   # names of the Situation flags set this cycle
string message       # why autonomy stopped on its own (a behaviour asked for help), else empty
