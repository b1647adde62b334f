std_msgs/Header header   # frame world
SimVictim[] victims
