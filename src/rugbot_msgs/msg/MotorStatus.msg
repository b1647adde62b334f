# State of the base's motors, as the CubeSystem (or the simulator) reports it.
std_msgs/Header header
float32 left_current      # [A]
float32 right_current     # [A]
float32 flipper_current   # [A]
bool left_stalled         # current at the stall limit while commanded to move
bool right_stalled
bool flipper_stalled
float32 battery_voltage   # [V]
bool emergency_stop       # the e-stop is pressed; the motors are off
uint16 error_code         # 0 = none; codes in docs/cube_protocol.md
