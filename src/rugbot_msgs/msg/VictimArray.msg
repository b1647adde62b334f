std_msgs/Header header   # frame map
Victim[] victims
