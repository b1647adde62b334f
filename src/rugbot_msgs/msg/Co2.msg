# CO2 concentration at the robot's sensor.
std_msgs/Header header
float32 ppm   # concentration [parts per million]
