#pragma once
// Test support shared by the MAVLink fuzz target and the parser's random-input test: every
// message decoder tried on one parsed frame.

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
