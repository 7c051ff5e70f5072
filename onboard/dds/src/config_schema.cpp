#include "snbv/dds/config_schema.hpp"

namespace snbv::dds {

const config::TypedSection<DdsConfig>& ddsSchema() {
  static const auto schema = [] {
    config::TypedSection<DdsConfig> s("dds", "DDS telemetry and camera input (Cyclone DDS, ROS 2 wire types)");
    s.add("enabled", &DdsConfig::enabled).doc("Run the DDS participant (false: no DDS at all)");
    s.add("domain_id", &DdsConfig::domain_id).range(0, 232).doc("DDS domain; the ground station's ROS_DOMAIN_ID");
    s.add("topic_prefix", &DdsConfig::topic_prefix).items(1, 64)
        .doc("Topics are rt/<prefix>/<name>, seen by ROS 2 as /<prefix>/<name>");
    s.add("map_frame", &DdsConfig::map_frame).items(1, 63).doc("frame_id of pose, path and mesh (W, ENU)");
    s.add("camera_frame", &DdsConfig::camera_frame).items(1, 63).doc("frame_id of published depth images");
    s.add("reader_depth", &DdsConfig::reader_depth).range(1, 64).unit("samples")
        .doc("KEEP_LAST history depth of every reader; older samples are replaced");
    s.add("writer_depth", &DdsConfig::writer_depth).range(1, 64).unit("samples")
        .doc("KEEP_LAST history depth of every writer");
    s.add("max_samples_per_take", &DdsConfig::max_samples_per_take).range(1, 64).unit("samples")
        .doc("Samples one poll takes from one reader, at most (bounds the poll's cost)");
    s.add("writer_max_blocking_s", &DdsConfig::writer_max_blocking_s).range(0.0, 0.1).unit("s")
        .doc("A reliable write waits at most this long for queue space, then fails and is counted");
    s.add("reliable", &DdsConfig::reliable).doc("RELIABLE delivery (true) or BEST_EFFORT (false)");
    s.add("max_width_px", &DdsConfig::max_width_px).range(16, 8192).unit("px")
        .doc("Widest depth or mask image accepted (buffers are sized for it)");
    s.add("max_height_px", &DdsConfig::max_height_px).range(16, 8192).unit("px")
        .doc("Tallest depth or mask image accepted");
    s.add("max_pending_frames", &DdsConfig::max_pending_frames).range(1, 16).unit("frames")
        .doc("Depth images and mask sets held while waiting for their partner");
    s.add("match_tolerance_s", &DdsConfig::match_tolerance_s).range(0.0, 0.1).unit("s")
        .doc("Depth and masks pair when their stamps differ by at most this");
    s.add("require_camera_pose", &DdsConfig::require_camera_pose)
        .doc("Reject frames whose instance-mask message carries no camera pose T_W_C");
    s.addChoice("depth_encoding", &DdsConfig::depth_encoding,
                {{"32FC1", DepthEncoding::k32FC1}, {"16UC1", DepthEncoding::k16UC1}})
        .doc("Encoding a frame publisher writes: metres as float, or millimetres as uint16");
    s.add("max_path_poses", &DdsConfig::max_path_poses).range(2, 100000).unit("poses")
        .doc("Longer planned paths are truncated (counted)");
    s.add("max_mesh_triangles", &DdsConfig::max_mesh_triangles).range(1, 2000000).unit("triangles")
        .doc("Larger map meshes are truncated (counted)");
    s.add("max_targets", &DdsConfig::max_targets).range(1, 64).doc("Targets in one status message");
    return s;
  }();
  return schema;
}

}  // namespace snbv::dds
