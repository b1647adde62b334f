# One detector's evidence of a victim, before tracking.
uint8 MOTION = 0
uint8 THERMAL = 1
uint8 CO2 = 2

std_msgs/Header header          # frame of `position`
uint8 source                    # MOTION, THERMAL or CO2
geometry_msgs/Point position    # where the victim is [m], in header.frame_id
bool has_position               # false when the detector cannot locate it (CO2)
float32 confidence              # [0..1]
float32 temperature             # [deg C], NaN when not measured
sensor_msgs/Image image         # camera or thermal image at detection; may be empty
