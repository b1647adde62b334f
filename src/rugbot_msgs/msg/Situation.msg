# The robot's current situation as perception analysed it (paper Sec. III-C and III-D).
# flags holds exactly SituationFlag.NUM_FLAGS entries, flags[i].type == i.
std_msgs/Header header   # stamp of the newest sensor sample used; frame base_link
SituationFlag[] flags
