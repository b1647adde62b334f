# One autonomy cycle, so that a bag shows why the robot did what it did (Algorithm III.3).
std_msgs/Header header
uint8 mode              # AutonomyState's modes
string[] behaviours     # every behaviour, in the order of the config's list
float32[] suitability   # Algorithm III.3's score of each, this cycle (empty unless RUNNING)
string winner           # the behaviour that ran, empty when none did
bool unfinished         # its motion sequence is not finished (it asks to run again)
string[] flags_set      # the Situation flags set this cycle
bool guarded            # the collision guard changed the winner's command
bool blocked            # the collision guard let nothing move (for guard/stuck_after: Stuck)
float32 left            # the command sent [m/s]
float32 right
float32 flipper         # [rad]
