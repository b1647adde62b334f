# A tracked victim: detections fused into one numbered victim on the map.
uint8 PENDING = 0     # detected, the operator has not answered
uint8 CONFIRMED = 1   # the operator accepted it
uint8 DISCARDED = 2   # the operator rejected it; later detections here join it

uint32 id                        # 1, 2, 3 ... stable for the victim's lifetime
uint8 state                      # PENDING, CONFIRMED or DISCARDED
geometry_msgs/Point position     # [m] in the map frame
float32 motion_evidence          # accumulated evidence per sensor [0..1]
float32 thermal_evidence
float32 co2_evidence
uint32 detections                # number of detections fused
float32 temperature              # highest seen [deg C], NaN if none
time first_seen
time last_seen
