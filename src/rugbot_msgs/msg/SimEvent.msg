# Something the simulator saw happen to the robot (for tests and the mission scorecard).
uint8 COLLISION = 0   # started touching a body other than by standing on it
uint8 FALL = 1        # landed after a drop; height says how far
uint8 TIP_OVER = 2    # stayed tilted past 60 degrees
std_msgs/Header header
uint8 type
string what           # the body hit (model::link::collision) or a description
float32 height        # [m] of a fall
