# A ROS 2 package for the ground station only (colcon build); snbv's own build does not
# include this folder. The wire types match ../../idl/snbv_ros2.idl.
cmake_minimum_required(VERSION 3.8)
project(snbv_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Detection.msg" "msg/InstanceMasks.msg" "msg/Status.msg"
  DEPENDENCIES std_msgs geometry_msgs)
ament_package()
