# Instance masks of one RGB frame, matched by stamp to the depth image (sensor_msgs/Image)
# of the same camera. mask_index holds, per RGB pixel (row-major), the index into
# detections of the mask covering it, 255 where none.
std_msgs/Header header
uint32 seq
uint32 height
uint32 width
float64 fx
float64 fy
float64 cx
float64 cy
uint8[] mask_index
Detection[] detections
geometry_msgs/Pose rgb_in_depth
