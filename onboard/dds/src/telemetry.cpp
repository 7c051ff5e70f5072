#include "snbv/dds/telemetry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "internal.hpp"

namespace snbv::dds {

namespace {

using detail::copyString;
using detail::fromRosTime;
using detail::toRosTime;
using PoseStamped = geometry_msgs_msg_dds__PoseStamped_;
using Path = nav_msgs_msg_dds__Path_;
using StatusMsg = snbv_msgs_msg_dds__Status_;
using Marker = visualization_msgs_msg_dds__Marker_;
using Point = geometry_msgs_msg_dds__Point_;

constexpr std::int32_t kTriangleList = 11;  // visualization_msgs/Marker TRIANGLE_LIST
constexpr std::int32_t kAdd = 0;            // visualization_msgs/Marker ADD
constexpr std::size_t kModeChars = 32;
constexpr std::size_t kLinkChars = 16;
constexpr std::size_t kClassChars = 32;
char kEmpty[] = "";

Status writeStatus(dds_entity_t w, const void* sample, std::uint64_t& failures,
                   std::uint64_t& written) noexcept {
  const dds_return_t r = dds_write(w, sample);
  if (r != DDS_RETCODE_OK) {
    ++failures;
    return {StatusCode::kResourceExhausted, "telemetry: a write timed out or failed"};
  }
  ++written;
  return Status::ok();
}

/// Writers (or readers) on the telemetry topics, in this order.
enum Topic : std::size_t { kPose, kPath, kStatus, kMesh, kTopicCount };
using TelemetryEndpoints = std::array<dds_entity_t, kTopicCount>;

/// The telemetry topics of `participant` with a writer (`writer`) or a reader on each.
Result<TelemetryEndpoints, std::string> createEndpoints(Participant& participant, bool writer) {
  const TopicNames& t = participant.topics();
  const DdsQosConfig& q = participant.config().qos;
  return detail::createEndpoints<kTopicCount>(
      participant,
      {&geometry_msgs_msg_dds__PoseStamped__desc, &nav_msgs_msg_dds__Path__desc,
       &snbv_msgs_msg_dds__Status__desc, &visualization_msgs_msg_dds__Marker__desc},
      {&t.pose, &t.path, &t.status, &t.map_mesh}, {&q.pose, &q.path, &q.status, &q.map_mesh}, writer,
      "telemetry");
}

}  // namespace

// ---------------------------------------------------------------------------------------
// TelemetryPublisher

struct TelemetryPublisher::Impl {
  DdsConfig config;
  TelemetryEndpoints writers;

  PoseStamped pose{};
  Path path{};
  std::vector<PoseStamped> path_poses;
  StatusMsg status{};
  std::array<char, kModeChars> mode{};
  std::array<char, kLinkChars> link{};
  std::vector<std::array<char, kClassChars>> class_names;
  std::vector<char*> class_ptrs;
  std::vector<std::uint8_t> target_state;
  std::vector<Point> target_p;
  Marker mesh{};
  std::vector<Point> mesh_points;
  std::vector<std_msgs_msg_dds__ColorRGBA_> mesh_colours;
  char ns[16] = "snbv_map";
  TelemetryPublisherStats stats;
};

Result<std::unique_ptr<TelemetryPublisher>, std::string> TelemetryPublisher::create(
    Participant& participant) {
  const DdsConfig& c = participant.config();
  auto impl = std::make_unique<Impl>();
  impl->config = c;
  auto writers = createEndpoints(participant, true);
  if (!writers) return Err{writers.error()};
  impl->writers = writers.value();

  Impl& m = *impl;
  char* map_frame = const_cast<char*>(m.config.map_frame.c_str());  // read only by dds_write
  m.pose.header.frame_id = map_frame;
  m.path.header.frame_id = map_frame;
  m.path_poses.resize(static_cast<std::size_t>(c.max_path_poses));
  for (auto& p : m.path_poses) p.header.frame_id = map_frame;
  m.path.poses._buffer = m.path_poses.data();
  m.path.poses._maximum = static_cast<std::uint32_t>(m.path_poses.size());

  const auto targets = static_cast<std::size_t>(c.max_targets);
  m.status.header.frame_id = map_frame;
  m.status.mode = m.mode.data();
  m.status.link_state = m.link.data();
  m.class_names.resize(targets);
  m.class_ptrs.resize(targets);
  for (std::size_t i = 0; i < targets; ++i) m.class_ptrs[i] = m.class_names[i].data();
  m.target_state.resize(targets);
  m.target_p.resize(targets);
  m.status.target_classes._buffer = m.class_ptrs.data();
  m.status.target_classes._maximum = static_cast<std::uint32_t>(targets);
  m.status.target_state._buffer = m.target_state.data();
  m.status.target_state._maximum = static_cast<std::uint32_t>(targets);
  m.status.target_position._buffer = m.target_p.data();
  m.status.target_position._maximum = static_cast<std::uint32_t>(targets);

  const std::size_t vertices = static_cast<std::size_t>(c.max_mesh_triangles) * 3u;
  m.mesh_points.resize(vertices);
  m.mesh_colours.resize(vertices);
  Marker& k = m.mesh;
  k.header.frame_id = map_frame;
  k.ns = m.ns;
  k.id = 0;
  k.type = kTriangleList;
  k.action = kAdd;
  k.pose.orientation.w = 1.0;
  k.scale = {1.0, 1.0, 1.0};
  k.color = {0.7f, 0.7f, 0.7f, 1.0f};
  k.frame_locked = false;
  k.points._buffer = m.mesh_points.data();
  k.points._maximum = static_cast<std::uint32_t>(vertices);
  k.colors._buffer = m.mesh_colours.data();
  k.colors._maximum = static_cast<std::uint32_t>(vertices);
  k.texture_resource = kEmpty;
  k.texture.header.frame_id = kEmpty;
  k.texture.format = kEmpty;
  k.text = kEmpty;
  k.mesh_resource = kEmpty;
  k.mesh_file.filename = kEmpty;
  k.mesh_use_embedded_materials = false;
  return std::unique_ptr<TelemetryPublisher>(new TelemetryPublisher(std::move(impl)));
}

TelemetryPublisher::TelemetryPublisher(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
TelemetryPublisher::~TelemetryPublisher() = default;

Status TelemetryPublisher::publishPose(TimePoint stamp, const Eigen::Vector3d& p_W_B,
                                       const Eigen::Quaterniond& q_W_B) noexcept {
  Impl& m = *impl_;
  m.pose.header.stamp = toRosTime(stamp);
  m.pose.pose.position = {p_W_B.x(), p_W_B.y(), p_W_B.z()};
  m.pose.pose.orientation = {q_W_B.x(), q_W_B.y(), q_W_B.z(), q_W_B.w()};
  return writeStatus(m.writers[kPose], &m.pose, m.stats.write_failures, m.stats.poses);
}

Status TelemetryPublisher::publishPath(TimePoint stamp, std::span<const Eigen::Vector3d> p_W,
                                       std::span<const double> yaw_rad) noexcept {
  Impl& m = *impl_;
  const auto ros_stamp = toRosTime(stamp);
  m.path.header.stamp = ros_stamp;
  std::size_t n = p_W.size();
  if (n > m.path_poses.size()) {
    n = m.path_poses.size();
    ++m.stats.path_truncated;
  }
  for (std::size_t i = 0; i < n; ++i) {
    PoseStamped& p = m.path_poses[i];
    p.header.stamp = ros_stamp;
    p.pose.position = {p_W[i].x(), p_W[i].y(), p_W[i].z()};
    const double yaw = i < yaw_rad.size() ? yaw_rad[i] : 0.0;
    p.pose.orientation = {0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)};
  }
  m.path.poses._length = static_cast<std::uint32_t>(n);
  return writeStatus(m.writers[kPath], &m.path, m.stats.write_failures, m.stats.paths);
}

Status TelemetryPublisher::publishStatus(const StatusReport& s) noexcept {
  Impl& m = *impl_;
  StatusMsg& msg = m.status;
  msg.header.stamp = toRosTime(s.stamp);
  ++msg.seq;
  copyString(m.mode.data(), m.mode.size(), s.mode);
  copyString(m.link.data(), m.link.size(), s.link_state);
  msg.target_index = s.target_index;
  std::size_t n = s.targets.size();
  if (n > m.class_names.size()) {
    n = m.class_names.size();
    ++m.stats.targets_truncated;
  }
  for (std::size_t i = 0; i < n; ++i) {
    copyString(m.class_names[i].data(), kClassChars, s.targets[i].class_name);
    m.target_state[i] = static_cast<std::uint8_t>(s.targets[i].state);
    m.target_p[i] = {s.targets[i].p_W.x(), s.targets[i].p_W.y(), s.targets[i].p_W.z()};
  }
  const auto count = static_cast<std::uint32_t>(n);
  msg.target_classes._length = count;
  msg.target_state._length = count;
  msg.target_position._length = count;
  msg.frames_integrated = s.frames_integrated;
  msg.frames_dropped = s.frames_dropped;
  msg.plans = s.plans;
  msg.overruns = s.overruns;
  return writeStatus(m.writers[kStatus], &msg, m.stats.write_failures, m.stats.statuses);
}

Status TelemetryPublisher::publishMesh(TimePoint stamp, std::span<const Eigen::Vector3f> vertices_W,
                                       std::span<const std::array<std::uint8_t, 3>> colours) noexcept {
  Impl& m = *impl_;
  std::size_t n = vertices_W.size() - vertices_W.size() % 3u;
  if (n > m.mesh_points.size()) {
    n = m.mesh_points.size();
    ++m.stats.mesh_truncated;
  }
  for (std::size_t i = 0; i < n; ++i) {
    m.mesh_points[i] = {vertices_W[i].x(), vertices_W[i].y(), vertices_W[i].z()};
  }
  const bool coloured = colours.size() >= n && n > 0;
  for (std::size_t i = 0; coloured && i < n; ++i) {
    m.mesh_colours[i] = {static_cast<float>(colours[i][0]) / 255.0f,
                         static_cast<float>(colours[i][1]) / 255.0f,
                         static_cast<float>(colours[i][2]) / 255.0f, 1.0f};
  }
  m.mesh.header.stamp = toRosTime(stamp);
  m.mesh.points._length = static_cast<std::uint32_t>(n);
  m.mesh.colors._length = coloured ? static_cast<std::uint32_t>(n) : 0u;
  return writeStatus(m.writers[kMesh], &m.mesh, m.stats.write_failures, m.stats.meshes);
}

const TelemetryPublisherStats& TelemetryPublisher::stats() const noexcept {
  return impl_->stats;
}

// ---------------------------------------------------------------------------------------
// TelemetrySubscriber (ground side: Cyclone's loaned samples, copied out)

struct TelemetrySubscriber::Impl {
  DdsConfig config;
  TelemetryEndpoints readers;
  std::optional<PoseSample> pose;
  std::optional<PathSample> path;
  std::optional<StatusSample> status;
  std::optional<MeshSample> mesh;
  TelemetrySubscriberStats stats;
  bool have_seq = false;
  std::uint32_t last_seq = 0;

  /// Takes up to max_samples_per_take loaned samples and hands the valid ones to `use`.
  template <typename T, typename F>
  std::size_t take(dds_entity_t reader, F&& use) {
    const auto n = static_cast<std::size_t>(config.max_samples_per_take);
    std::vector<void*> buf(n, nullptr);
    std::vector<dds_sample_info_t> info(n);
    const dds_return_t got = dds_take(reader, buf.data(), info.data(), n, static_cast<std::uint32_t>(n));
    if (got <= 0) return 0;
    for (dds_return_t i = 0; i < got; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (info[k].valid_data) use(*static_cast<const T*>(buf[k]));
    }
    (void)dds_return_loan(reader, buf.data(), got);
    return static_cast<std::size_t>(got);
  }
};

Result<std::unique_ptr<TelemetrySubscriber>, std::string> TelemetrySubscriber::create(
    Participant& participant) {
  const DdsConfig& c = participant.config();
  auto impl = std::make_unique<Impl>();
  impl->config = c;
  auto readers = createEndpoints(participant, false);
  if (!readers) return Err{readers.error()};
  impl->readers = readers.value();
  return std::unique_ptr<TelemetrySubscriber>(new TelemetrySubscriber(std::move(impl)));
}

TelemetrySubscriber::TelemetrySubscriber(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
TelemetrySubscriber::~TelemetrySubscriber() = default;

std::size_t TelemetrySubscriber::poll() {
  Impl& m = *impl_;
  std::size_t taken = 0;
  taken += m.take<PoseStamped>(m.readers[kPose], [&](const PoseStamped& s) {
    PoseSample p;
    p.stamp = fromRosTime(s.header.stamp);
    p.frame_id = s.header.frame_id != nullptr ? s.header.frame_id : "";
    p.p_W = {s.pose.position.x, s.pose.position.y, s.pose.position.z};
    p.q_W = Eigen::Quaterniond(s.pose.orientation.w, s.pose.orientation.x, s.pose.orientation.y,
                               s.pose.orientation.z);
    m.pose = std::move(p);
    ++m.stats.poses;
  });
  taken += m.take<Path>(m.readers[kPath], [&](const Path& s) {
    PathSample p;
    p.stamp = fromRosTime(s.header.stamp);
    p.frame_id = s.header.frame_id != nullptr ? s.header.frame_id : "";
    for (std::uint32_t i = 0; i < s.poses._length; ++i) {
      const auto& q = s.poses._buffer[i].pose;
      p.p_W.emplace_back(q.position.x, q.position.y, q.position.z);
      p.yaw_rad.push_back(2.0 * std::atan2(q.orientation.z, q.orientation.w));
    }
    m.path = std::move(p);
    ++m.stats.paths;
  });
  taken += m.take<StatusMsg>(m.readers[kStatus], [&](const StatusMsg& s) {
    StatusSample p;
    p.stamp = fromRosTime(s.header.stamp);
    p.seq = s.seq;
    if (m.have_seq && s.seq > m.last_seq + 1u) m.stats.status_seq_gaps += s.seq - m.last_seq - 1u;
    m.have_seq = true;
    m.last_seq = s.seq;
    p.mode = s.mode != nullptr ? s.mode : "";
    p.target_index = s.target_index;
    for (std::uint32_t i = 0; i < s.target_classes._length; ++i)
      p.target_classes.emplace_back(s.target_classes._buffer[i]);
    for (std::uint32_t i = 0; i < s.target_state._length; ++i) {
      p.target_state.push_back(
          static_cast<TargetState>(std::min<std::uint8_t>(s.target_state._buffer[i], 3)));
    }
    for (std::uint32_t i = 0; i < s.target_position._length; ++i) {
      const auto& q = s.target_position._buffer[i];
      p.target_p_W.emplace_back(q.x, q.y, q.z);
    }
    p.link_state = s.link_state != nullptr ? s.link_state : "";
    p.frames_integrated = s.frames_integrated;
    p.frames_dropped = s.frames_dropped;
    p.plans = s.plans;
    p.overruns = s.overruns;
    m.status = std::move(p);
    ++m.stats.statuses;
  });
  taken += m.take<Marker>(m.readers[kMesh], [&](const Marker& s) {
    MeshSample p;
    p.stamp = fromRosTime(s.header.stamp);
    p.frame_id = s.header.frame_id != nullptr ? s.header.frame_id : "";
    p.marker_type = s.type;
    p.vertices_W.reserve(s.points._length);
    for (std::uint32_t i = 0; i < s.points._length; ++i) {
      const auto& q = s.points._buffer[i];
      p.vertices_W.emplace_back(static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z));
    }
    for (std::uint32_t i = 0; i < s.colors._length; ++i) {
      const auto& c = s.colors._buffer[i];
      p.colours.push_back({c.r, c.g, c.b, c.a});
    }
    m.mesh = std::move(p);
    ++m.stats.meshes;
  });
  return taken;
}

const std::optional<PoseSample>& TelemetrySubscriber::pose() const noexcept {
  return impl_->pose;
}
const std::optional<PathSample>& TelemetrySubscriber::path() const noexcept {
  return impl_->path;
}
const std::optional<StatusSample>& TelemetrySubscriber::status() const noexcept {
  return impl_->status;
}
const std::optional<MeshSample>& TelemetrySubscriber::mesh() const noexcept {
  return impl_->mesh;
}
const TelemetrySubscriberStats& TelemetrySubscriber::stats() const noexcept {
  return impl_->stats;
}

}  // namespace snbv::dds
