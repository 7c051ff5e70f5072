#pragma once
// The frame path of the DDS tests: a world participant and an onboard one, a
// FrameSubscriber on the onboard one that counts the frames it delivers, and (if asked)
// a FramePublisher on the world one, matched with the subscriber.

#include <cstdint>
#include <memory>

#include "loopback_env.hpp"
#include "snbv/dds/frames.hpp"
#include "snbv/dds/participant.hpp"

namespace snbv::dds::testing {

struct FrameLink {
  /// Creates everything on `c`; with a publisher, waits (up to 5 s) until it matches.
  /// `ready` says whether all of it worked. Not movable (the callback holds `this`).
  FrameLink(const DdsConfig& c, bool with_publisher) {
    auto w = Participant::create(c);
    auto o = Participant::create(c);
    if (!w || !o) return;
    world = std::move(w).value();
    onboard = std::move(o).value();
    auto s =
        FrameSubscriber::create(*onboard, [this](const DepthImage&, const InstanceMasks&) { ++delivered; });
    if (!s) return;
    sub = std::move(s).value();
    if (with_publisher) {
      auto p = FramePublisher::create(*world);
      if (!p) return;
      pub = std::move(p).value();
      if (!waitUntil([&] { return pub->matchedReaders() > 0; }, [] {})) return;
    }
    ready = true;
  }
  FrameLink(const FrameLink&) = delete;
  FrameLink& operator=(const FrameLink&) = delete;

  std::unique_ptr<Participant> world;
  std::unique_ptr<Participant> onboard;
  std::unique_ptr<FrameSubscriber> sub;
  std::unique_ptr<FramePublisher> pub;
  std::uint64_t delivered = 0;  ///< frames the subscriber handed on
  bool ready = false;
};

}  // namespace snbv::dds::testing
