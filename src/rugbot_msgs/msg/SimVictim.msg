# A victim as the simulator's world file places it: the truth detections are scored against.
uint32 id                      # 1, 2, 3 ... in file order
string name                    # the SDF model's name
geometry_msgs/Point position   # [m] in the world frame, moving victims where they are now
float32 temperature            # [deg C]
float32 motion                 # amplitude of its movement [m], 0 = still
float32 co2                    # ppm above background at the source
