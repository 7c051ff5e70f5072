#pragma once
// Inside of the DDS module: Cyclone's C API, the generated types and small helpers.
// Never included by a public header.

#include <dds/dds.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "snbv/common/clock.hpp"
#include "snbv/common/status.hpp"
#include "snbv/dds/config.hpp"
#include "snbv/dds/participant.hpp"
#include "snbv_ros2.h"

namespace snbv::dds::detail {

/// QoS of an snbv reader/writer on a topic: KEEP_LAST `t.history_depth`, `t.reliability`
/// (a reliable write blocks at most writer_max_blocking_s), `t.durability`. Caller deletes
/// it (dds_delete_qos).
inline dds_qos_t* makeQos(const DdsConfig& c, const TopicQos& t) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, t.history_depth);
  const auto blocking_ns = static_cast<dds_duration_t>(c.writer_max_blocking_s * 1e9);
  dds_qset_reliability(
      q, t.reliability == Reliability::kReliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
      blocking_ns);
  dds_qset_durability(q, t.durability == Durability::kTransientLocal ? DDS_DURABILITY_TRANSIENT_LOCAL
                                                                     : DDS_DURABILITY_VOLATILE);
  return q;
}

/// Topics `names[i]` of types `types[i]` on `participant`, and a writer (`writer`) or a
/// reader on each with QoS makeQos(config, *qos[i]), in order. The error names `what` (e.g.
/// "camera") and Cyclone's code. Start-up only.
template <std::size_t N>
Result<std::array<dds_entity_t, N>, std::string> createEndpoints(
    Participant& participant, const std::array<const dds_topic_descriptor_t*, N>& types,
    const std::array<const std::string*, N>& names, const std::array<const TopicQos*, N>& qos, bool writer,
    const char* what) {
  const dds_entity_t pp = participant.handle();
  std::array<dds_entity_t, N> topics{};
  for (std::size_t i = 0; i < N; ++i)
    topics[i] = dds_create_topic(pp, types[i], names[i]->c_str(), nullptr, nullptr);
  dds_return_t r = *std::min_element(topics.begin(), topics.end());
  std::array<dds_entity_t, N> out{};
  if (r >= 0) {
    for (std::size_t i = 0; i < N; ++i) {
      dds_qos_t* q = makeQos(participant.config(), *qos[i]);
      out[i] = writer ? dds_create_writer(pp, topics[i], q, nullptr)
                      : dds_create_reader(pp, topics[i], q, nullptr);
      dds_delete_qos(q);
    }
    r = *std::min_element(out.begin(), out.end());
  }
  if (r < 0) {
    return Err{std::string("DDS: cannot create the ") + what +
               (writer ? " topics or writers: " : " topics or readers: ") + dds_strretcode(r)};
  }
  return out;
}

inline builtin_interfaces_msg_dds__Time_ toRosTime(TimePoint t) noexcept {
  const std::int64_t ns = t.time_since_epoch().count();
  std::int64_t sec = ns / 1000000000;
  std::int64_t rem = ns % 1000000000;
  if (rem < 0) {
    rem += 1000000000;
    --sec;
  }
  return {static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(rem)};
}

inline TimePoint fromRosTime(const builtin_interfaces_msg_dds__Time_& t) noexcept {
  return TimePoint{
      Duration{static_cast<std::int64_t>(t.sec) * 1000000000 + static_cast<std::int64_t>(t.nanosec)}};
}

/// A string field preallocated for reads: Cyclone reuses it when the incoming string is
/// no longer than the current content, so it is refilled to capacity before each take.
struct ReadString {
  static constexpr std::size_t kCapacity = 64;
  static char* make() {
    char* s = static_cast<char*>(dds_alloc(kCapacity));
    fill(s);
    return s;
  }
  static void fill(char* s) noexcept {
    std::memset(s, 'x', kCapacity - 1);
    s[kCapacity - 1] = '\0';
  }
};

/// Copies `v` into a fixed buffer of `n` bytes, cut to fit, NUL-terminated.
inline void copyString(char* dst, std::size_t n, std::string_view v) noexcept {
  const std::size_t len = v.size() < n - 1 ? v.size() : n - 1;
  if (len > 0) std::memcpy(dst, v.data(), len);  // an empty view may have data() == nullptr
  dst[len] = '\0';
}

template <typename Seq>
void reserveSeq(Seq& s, std::size_t n) {
  using Elem = std::remove_pointer_t<decltype(s._buffer)>;
  s._buffer = static_cast<Elem*>(dds_alloc(sizeof(Elem) * (n == 0 ? 1 : n)));
  std::memset(s._buffer, 0, sizeof(Elem) * (n == 0 ? 1 : n));
  s._maximum = static_cast<std::uint32_t>(n);
  s._length = 0;
  s._release = true;
}

inline bool finite(double x) noexcept {
  return std::isfinite(x);
}

}  // namespace snbv::dds::detail
