# One flag of a Situation (paper Sec. III-C, Fig. 9): whether it is set, its static
# priority S.f_i.p and its runtime severity S.f_i.s, overall and per direction.

# Flag types; Situation.flags[i].type == i.
uint8 OBSTACLE = 0
uint8 DITCH = 1
uint8 ROLL_PITCH = 2
uint8 STUCK = 3
uint8 MOTORS_STALLING = 4
uint8 IR_DETECTED_VICTIM = 5
uint8 MOTION_DETECTOR_DETECTED_VICTIM = 6
uint8 DETECTED_VICTIM_WAITING_FOR_USER = 7
uint8 PLANNER_TIMER = 8
uint8 NUM_FLAGS = 9

# Indices into `directional`.
uint8 FRONT = 0
uint8 LEFT = 1
uint8 RIGHT = 2
uint8 BACK = 3
uint8 NUM_DIRECTIONS = 4

uint8 type            # one of the flag types above
bool set              # S.f_i
float32 priority      # S.f_i.p, static, from config [0..1]
float32 severity      # S.f_i.s, runtime [0..1]; the maximum over directions where directional
float32[4] directional  # S.f_i.s[Direction] [0..1], indexed by FRONT, LEFT, RIGHT, BACK
