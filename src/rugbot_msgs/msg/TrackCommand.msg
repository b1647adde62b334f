# Command to the tracked base.
std_msgs/Header header
float64 left       # left track speed [m/s], positive drives forward
float64 right      # right track speed [m/s], positive drives forward
float64 flipper    # front flipper angle [rad], 0 = level with the tracks, positive raises the tips
