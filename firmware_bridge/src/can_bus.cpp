#include "snbv/firmware_bridge/can_bus.hpp"

#include <algorithm>

namespace snbv {

RingCanBus::RingCanBus(const Clock& clock, const RingCanBusOptions& options)
    : clock_(clock), retry_timeout_(options.tx_retry_timeout), tx_(options.tx_ring), rx_(options.rx_ring) {}

Status RingCanBus::send(const CanFrame& frame) noexcept {
  if (!tx_.tryPush(TxItem{frame, clock_.now() + retry_timeout_})) {
    ++stats_.tx_dropped_full;
    flush();
    return {StatusCode::kResourceExhausted, "CAN TX ring full"};
  }
  stats_.tx_high_water = std::max(stats_.tx_high_water, tx_.size() + (has_pending_ ? 1u : 0u));
  flush();
  return Status::ok();
}

void RingCanBus::flush() noexcept {
  const TimePoint now = clock_.now();
  while (true) {
    if (!has_pending_) {
      if (!tx_.tryPop(pending_)) return;
      has_pending_ = true;
    }
    if (now > pending_.deadline) {
      ++stats_.tx_dropped_timeout;
      has_pending_ = false;
      continue;
    }
    switch (writeOne(pending_.frame)) {
      case WriteResult::kOk:
        ++stats_.tx_frames;
        has_pending_ = false;
        break;
      case WriteResult::kBusy:
        ++stats_.tx_busy;
        return;  // kept; retried on the next flush until its deadline
      case WriteResult::kError:
        ++stats_.tx_errors;
        has_pending_ = false;
        break;
    }
  }
}

bool RingCanBus::receive(CanFrame& out) noexcept {
  if (rx_.size() == 0) {
    beforeRead();
    CanFrame f;
    while (rx_.size() < rx_.capacity()) {
      const ReadResult r = readOne(f);
      if (r == ReadResult::kFrame) {
        (void)rx_.tryPush(f);  // cannot fail: size checked, single thread
        continue;
      }
      if (r == ReadResult::kSkipped) continue;
      if (r == ReadResult::kError) ++stats_.rx_errors;
      break;
    }
    stats_.rx_high_water = std::max(stats_.rx_high_water, rx_.size());
  }
  if (!rx_.tryPop(out)) return false;
  ++stats_.rx_frames;
  return true;
}

BusStats RingCanBus::stats() const noexcept {
  return stats_;
}

}  // namespace snbv
