# An OctoMap as a message (Debian has no octomap_msgs; same fields as octomap_msgs/Octomap,
# so octomap's conversions read it). data is OcTree::writeBinaryData output when binary,
# else OcTree::write (full probabilities).
std_msgs/Header header
bool binary
string id           # tree type, e.g. "OcTree"
float64 resolution  # [m]
int8[] data
