#pragma once
// Test support shared by the fuzz targets and the random-input tests: every MAVLink message
// decoder tried on one parsed frame, every DroneCAN codec on one completed transfer.

#include "snbv/firmware_bridge/dronecan.hpp"
#include "snbv/firmware_bridge/dronecan_types.hpp"
#include "snbv/firmware_bridge/mavlink.hpp"

namespace snbv::mavlink::test_support {

/// True if `f` decodes as a `Message`.
template <typename Message>
bool unpacksAs(const Frame& f) {
  Message m;
  return unpack(f, m);
}

/// Tries the decoders of `Messages` on `f` in order until one accepts it; true if one did.
template <typename... Messages>
bool unpackFirstOf(const Frame& f) {
  return (unpacksAs<Messages>(f) || ...);
}

/// Tries every message decoder on `f` (until one accepts it); true if one did.
inline bool unpackAny(const Frame& f) {
  return unpackFirstOf<Heartbeat, SysStatus, CommandLong, CommandAck, LocalPositionNed, AttitudeQuaternion,
                       SetPositionTargetLocalNed, PositionTargetLocalNed, StatusText>(f);
}

}  // namespace snbv::mavlink::test_support

namespace snbv::dronecan::test_support {

/// Decodes `t` with every codec (Targetted and GetNodeInfo also without the tail array
/// optimisation); true if any accepted it.
inline bool decodeAny(const Transfer& t) {
  const auto as = [&t](auto message, auto... tail_array_optimization) {
    return decode(t.payload, t.size, message, tail_array_optimization...);
  };
  const bool accepted[] = {as(NodeStatus{}),       as(Targetted{}),
                           as(ArmingStatus{}),     as(GetNodeInfoResponse{}),
                           as(Targetted{}, false), as(GetNodeInfoResponse{}, false)};
  bool any = false;
  for (const bool a : accepted) any = any || a;
  return any;
}

}  // namespace snbv::dronecan::test_support
