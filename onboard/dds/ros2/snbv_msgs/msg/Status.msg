# What the snbv onboard service is doing.
std_msgs/Header header
uint32 seq
string mode
uint32 target_index
string[] target_classes
uint8[] target_state
geometry_msgs/Point[] target_position
string link_state
uint64 frames_integrated
uint64 frames_dropped
uint64 plans
uint64 overruns
