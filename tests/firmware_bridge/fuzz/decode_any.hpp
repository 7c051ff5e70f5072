#pragma once
// Test support shared by the fuzz targets and the random-input tests: every MAVLink message
// decoder tried on one parsed frame, every DroneCAN codec on one completed transfer.

#include "snbv/firmware_bridge/dronecan.hpp"
#include "snbv/firmware_bridge/dronecan_types.hpp"
#include "snbv/firmware_bridge/mavlink.hpp"

namespace snbv::mavlink::test_support {

/// Tries every message decoder on `f` (until one accepts it); true if one did.
inline bool unpackAny(const Frame& f) {
  Heartbeat a;
  SysStatus b;
  CommandLong c;
  CommandAck d;
  LocalPositionNed e;
  AttitudeQuaternion g;
  SetPositionTargetLocalNed h;
  PositionTargetLocalNed i;
  StatusText j;
  return unpack(f, a) || unpack(f, b) || unpack(f, c) || unpack(f, d) || unpack(f, e) || unpack(f, g) ||
         unpack(f, h) || unpack(f, i) || unpack(f, j);
}

}  // namespace snbv::mavlink::test_support

namespace snbv::dronecan::test_support {

/// Decodes `t` with every codec (Targetted and GetNodeInfo also without the tail array
/// optimisation); true if any accepted it.
inline bool decodeAny(const Transfer& t) {
  NodeStatus a;
  Targetted b;
  ArmingStatus c;
  GetNodeInfoResponse d;
  bool any = decode(t.payload, t.size, a);
  any = decode(t.payload, t.size, b) || any;
  any = decode(t.payload, t.size, c) || any;
  any = decode(t.payload, t.size, d) || any;
  any = decode(t.payload, t.size, b, false) || any;
  any = decode(t.payload, t.size, d, false) || any;
  return any;
}

}  // namespace snbv::dronecan::test_support
