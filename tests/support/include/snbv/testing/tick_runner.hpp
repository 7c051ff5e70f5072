#pragma once
/// run() and runUntil() for a test rig that advances simulated time one step at a time: the
/// rig (CRTP) has a `clock` (e.g. snbv::ManualClock) and a `tick()` that steps everything and
/// advances that clock. Test support only.

#include "snbv/common/clock.hpp"

namespace snbv::testing {

template <class Rig>
struct TickRunner {
  /// Ticks for `d` of the rig's clock.
  void run(Duration d) {
    Rig& rig = static_cast<Rig&>(*this);
    const TimePoint end = rig.clock.now() + d;
    while (rig.clock.now() < end) rig.tick();
  }
  /// Ticks until `pred()` holds after a tick (true) or `limit` of the rig's clock passes (false).
  template <typename Pred>
  bool runUntil(Pred pred, Duration limit) {
    Rig& rig = static_cast<Rig&>(*this);
    const TimePoint end = rig.clock.now() + limit;
    while (rig.clock.now() < end) {
      rig.tick();
      if (pred()) return true;
    }
    return false;
  }
};

}  // namespace snbv::testing
