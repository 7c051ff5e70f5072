#include "snbv/firmware_bridge/dronecan.hpp"

#include <algorithm>
#include <cstring>

#include "snbv/firmware_bridge/crc.hpp"

namespace snbv::dronecan {

TransferMeta parseFrameId(std::uint32_t id) noexcept {
  TransferMeta m;
  m.priority = static_cast<std::uint8_t>((id >> 24) & 0x1Fu);
  m.source = static_cast<std::uint8_t>(id & 0x7Fu);
  const bool service = (id & 0x80u) != 0;
  if (service) {
    m.kind = (id & 0x8000u) != 0 ? TransferKind::kRequest : TransferKind::kResponse;
    m.type_id = static_cast<std::uint16_t>((id >> 16) & 0xFFu);
    m.destination = static_cast<std::uint8_t>((id >> 8) & 0x7Fu);
  } else if (m.source == 0) {
    m.kind = TransferKind::kAnonymous;
    m.type_id = static_cast<std::uint16_t>((id >> 8) & 0x3u);
    m.discriminator = static_cast<std::uint16_t>((id >> 10) & 0x3FFFu);
  } else {
    m.kind = TransferKind::kMessage;
    m.type_id = static_cast<std::uint16_t>((id >> 8) & 0xFFFFu);
  }
  return m;
}

std::uint32_t frameIdFor(const TransferMeta& m) noexcept {
  switch (m.kind) {
    case TransferKind::kMessage: return messageFrameId(m.priority, m.type_id, m.source);
    case TransferKind::kAnonymous: return anonymousFrameId(m.priority, m.discriminator, m.type_id);
    case TransferKind::kRequest:
      return serviceFrameId(m.priority, static_cast<std::uint8_t>(m.type_id), true, m.destination, m.source);
    case TransferKind::kResponse:
      return serviceFrameId(m.priority, static_cast<std::uint8_t>(m.type_id), false, m.destination, m.source);
  }
  return 0;
}

BitWriter::BitWriter(std::uint8_t* buffer, std::size_t capacity_bytes) noexcept
    : buf_(buffer), cap_bits_(capacity_bytes * 8) {
  std::memset(buf_, 0, capacity_bytes);
}

void BitWriter::put(std::uint64_t value, unsigned bits) noexcept {
  if (!ok_ || bits == 0 || bits > 64) return;
  if (bit_ + bits > cap_bits_) {
    ok_ = false;
    return;
  }
  // libcanard's canardEncodeScalar: little-endian bytes, the partial last byte
  // left-aligned, then the first `bits` bits copied MSB-first.
  std::uint8_t storage[8];
  for (unsigned i = 0; i < 8; ++i) storage[i] = static_cast<std::uint8_t>(value >> (8 * i));
  if (bits % 8 != 0) {
    storage[bits / 8] = static_cast<std::uint8_t>(storage[bits / 8] << (8 - bits % 8));
  }
  for (unsigned i = 0; i < bits; ++i) {
    const bool set = ((static_cast<unsigned>(storage[i / 8]) >> (7 - i % 8)) & 1u) != 0;
    const std::size_t dst = bit_ + i;
    const auto mask = static_cast<std::uint8_t>(1u << (7 - dst % 8));
    if (set) {
      buf_[dst / 8] = static_cast<std::uint8_t>(buf_[dst / 8] | mask);
    } else {
      buf_[dst / 8] = static_cast<std::uint8_t>(buf_[dst / 8] & ~mask);
    }
  }
  bit_ += bits;
}

std::uint64_t BitReader::get(unsigned bits) noexcept {
  if (!ok_ || bits == 0 || bits > 64) return 0;
  if (bit_ + bits > size_bits_) {
    ok_ = false;
    return 0;
  }
  std::uint8_t storage[8] = {};
  for (unsigned i = 0; i < bits; ++i) {
    const std::size_t src = bit_ + i;
    if (((static_cast<unsigned>(data_[src / 8]) >> (7 - src % 8)) & 1u) != 0) {
      storage[i / 8] = static_cast<std::uint8_t>(storage[i / 8] | (1u << (7 - i % 8)));
    }
  }
  if (bits % 8 != 0) storage[bits / 8] = static_cast<std::uint8_t>(storage[bits / 8] >> (8 - bits % 8));
  bit_ += bits;
  std::uint64_t v = 0;
  for (unsigned i = 0; i < 8; ++i) v |= std::uint64_t{storage[i]} << (8 * i);
  return v;
}

std::int64_t BitReader::getSigned(unsigned bits) noexcept {
  const std::uint64_t raw = get(bits);
  if (bits == 0 || bits >= 64) return static_cast<std::int64_t>(raw);
  const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
  return static_cast<std::int64_t>((raw ^ sign)) - static_cast<std::int64_t>(sign);
}

std::size_t encodeTransfer(const TransferMeta& meta, std::uint64_t signature, const std::uint8_t* payload,
                           std::size_t size, CanFrame* frames, std::size_t max_frames) noexcept {
  if (meta.priority > 31 || meta.source > kMaxNodeId || meta.destination > kMaxNodeId) return 0;
  if (meta.kind != TransferKind::kAnonymous && meta.source == 0) return 0;
  const std::size_t n = framesForPayload(size);
  if (n > max_frames || (n > 1 && meta.kind == TransferKind::kAnonymous) ||
      (size > 0 && payload == nullptr)) {
    return 0;
  }
  const std::uint32_t id = frameIdFor(meta);
  const std::uint8_t tid = meta.transfer_id & kTransferIdMask;
  if (n == 1) {
    CanFrame& f = frames[0];
    f = CanFrame{};
    f.id = id;
    f.flags = CanFrame::kExtended;
    if (size > 0) std::memcpy(f.data.data(), payload, size);
    f.data[size] = tailByte(true, true, false, tid);
    f.len = static_cast<std::uint8_t>(size + 1);
    return 1;
  }
  const std::uint16_t crc = dronecanTransferCrc(signature, payload, size);
  const std::size_t stream = size + 2;
  auto byteAt = [&](std::size_t i) -> std::uint8_t {
    if (i == 0) return static_cast<std::uint8_t>(crc & 0xFF);
    if (i == 1) return static_cast<std::uint8_t>(crc >> 8);
    return payload[i - 2];
  };
  std::size_t pos = 0;
  bool toggle = false;
  for (std::size_t k = 0; k < n; ++k) {
    CanFrame& f = frames[k];
    f = CanFrame{};
    f.id = id;
    f.flags = CanFrame::kExtended;
    const std::size_t chunk = std::min(kClassicPayloadPerFrame, stream - pos);
    for (std::size_t j = 0; j < chunk; ++j) f.data[j] = byteAt(pos + j);
    pos += chunk;
    f.data[chunk] = tailByte(k == 0, k + 1 == n, toggle, tid);
    f.len = static_cast<std::uint8_t>(chunk + 1);
    toggle = !toggle;
  }
  return n;
}

Reassembler::Reassembler(std::uint8_t local_node, const TypeEntry* types, std::size_t type_count,
                         Duration timeout) noexcept
    : local_node_(local_node), timeout_(timeout) {
  type_count_ = std::min(type_count, kMaxTypes);
  for (std::size_t i = 0; i < type_count_; ++i) {
    types_[i] = types[i];
    types_[i].max_payload =
        static_cast<std::uint16_t>(std::min<std::size_t>(types_[i].max_payload, kMaxPayload));
  }
}

const TypeEntry* Reassembler::findType(bool service, std::uint16_t type_id) const noexcept {
  for (std::size_t i = 0; i < type_count_; ++i) {
    if (types_[i].service == service && types_[i].type_id == type_id) return &types_[i];
  }
  return nullptr;
}

std::size_t Reassembler::activeSessions() const noexcept {
  return static_cast<std::size_t>(
      std::count_if(sessions_.begin(), sessions_.end(), [](const Session& s) { return s.used && s.active; }));
}

Reassembler::Session* Reassembler::findSession(const TransferMeta& m, TimePoint now, bool create) noexcept {
  Session* free_slot = nullptr;
  Session* oldest_idle = nullptr;
  for (Session& s : sessions_) {
    if (s.used && s.kind == m.kind && s.type_id == m.type_id && s.source == m.source &&
        s.destination == m.destination) {
      return &s;
    }
    if (!s.used) {
      if (free_slot == nullptr) free_slot = &s;
    } else if (!s.active || now - s.last > timeout_) {
      if (oldest_idle == nullptr || s.last < oldest_idle->last) oldest_idle = &s;
    }
  }
  if (!create) return nullptr;
  Session* slot = free_slot != nullptr ? free_slot : oldest_idle;
  if (slot == nullptr) return nullptr;
  slot->used = true;
  slot->kind = m.kind;
  slot->type_id = m.type_id;
  slot->source = m.source;
  slot->destination = m.destination;
  slot->active = false;
  slot->has_completed = false;
  slot->out_of_order_streak = 0;
  slot->last = now;
  return slot;
}

Reassembler::Outcome Reassembler::accept(const CanFrame& frame, Transfer& out) noexcept {
  ++stats_.frames;
  if (!frame.extended() || (frame.flags & (CanFrame::kRemote | CanFrame::kError)) != 0) {
    ++stats_.not_extended;
    return Outcome::kDropped;
  }
  const std::size_t len = std::min<std::size_t>(frame.len, frame.fd() ? kCanFdMaxLen : kCanClassicMaxLen);
  if (len == 0) {
    ++stats_.empty;
    return Outcome::kDropped;
  }
  const Tail tail = parseTail(frame.data[len - 1]);
  TransferMeta meta = parseFrameId(frame.id & kCanExtIdMask);
  meta.transfer_id = tail.transfer_id;
  const std::size_t data_len = len - 1;
  const TimePoint now = frame.stamp;

  if (tail.start && tail.toggle) {
    ++stats_.malformed;
    return Outcome::kDropped;
  }
  if (meta.kind == TransferKind::kAnonymous) {
    if (!(tail.start && tail.end)) {
      ++stats_.anonymous_multi;
      return Outcome::kDropped;
    }
    // Anonymous frames carry only the low two bits of the type id: match on those.
    const TypeEntry* t = nullptr;
    for (std::size_t i = 0; i < type_count_; ++i) {
      if (!types_[i].service && (types_[i].type_id & 0x3u) == meta.type_id) t = &types_[i];
    }
    if (t == nullptr || data_len > t->max_payload) {
      ++stats_.unknown_type;
      return Outcome::kDropped;
    }
    std::memcpy(single_.data(), frame.data.data(), std::min(data_len, single_.size()));
    out = Transfer{meta, single_.data(), std::min(data_len, single_.size()), now};
    ++stats_.transfers;
    return Outcome::kComplete;
  }
  const bool service = meta.kind != TransferKind::kMessage;
  const TypeEntry* type = findType(service, meta.type_id);
  if (type == nullptr) {
    ++stats_.unknown_type;
    return Outcome::kDropped;
  }
  if (service && local_node_ != 0 && meta.destination != local_node_) {
    ++stats_.not_for_us;
    return Outcome::kDropped;
  }
  if (local_node_ != 0 && meta.source == local_node_) {
    ++stats_.own_source;
    return Outcome::kDropped;
  }
  if (!tail.end && len != kCanClassicMaxLen && !frame.fd()) {
    ++stats_.malformed;  // every frame but the last is full
    return Outcome::kDropped;
  }

  Session* s = findSession(meta, now, tail.start);
  if (s == nullptr) {
    if (tail.start) {
      ++stats_.no_session;
    } else {
      ++stats_.missed_start;
    }
    return Outcome::kDropped;
  }
  if (now - s->last > timeout_) {
    if (s->active) ++stats_.timed_out;
    s->active = false;
    s->has_completed = false;
    s->out_of_order_streak = 0;
  }

  if (tail.start) {
    // Replays and stale start frames are refused before they can disturb a transfer in
    // progress.
    if (s->has_completed) {
      const auto distance =
          static_cast<std::uint8_t>((meta.transfer_id - s->last_completed) & kTransferIdMask);
      if (distance == 0) {
        ++stats_.duplicate;
        return Outcome::kDropped;
      }
      if (distance > 16) {
        if (++s->out_of_order_streak < kResyncAfter) {
          ++stats_.out_of_order;
          return Outcome::kDropped;
        }
        ++stats_.resync;
      }
    }
    if (s->active) {
      if (s->transfer_id == meta.transfer_id) {
        ++stats_.duplicate;
        return Outcome::kDropped;
      }
      ++stats_.incomplete;
      s->active = false;
    }
    s->out_of_order_streak = 0;
    s->last = now;
    s->start_stamp = now;
    s->priority = meta.priority;
    s->transfer_id = meta.transfer_id;
    s->max_payload = type->max_payload;
    s->signature = type->signature;
    if (tail.end) {
      if (data_len > type->max_payload) {
        ++stats_.too_long;
        return Outcome::kDropped;
      }
      std::memcpy(s->buf.data(), frame.data.data(), data_len);
      s->has_completed = true;
      s->last_completed = meta.transfer_id;
      meta.destination = service ? meta.destination : 0;
      out = Transfer{meta, s->buf.data(), data_len, now};
      ++stats_.transfers;
      return Outcome::kComplete;
    }
    if (data_len < 2) {
      ++stats_.malformed;
      return Outcome::kDropped;
    }
    s->crc = static_cast<std::uint16_t>(frame.data[0] | (frame.data[1] << 8));
    s->size = 0;
    const std::size_t chunk = data_len - 2;
    if (chunk > s->max_payload) {
      ++stats_.too_long;
      return Outcome::kDropped;
    }
    std::memcpy(s->buf.data(), frame.data.data() + 2, chunk);
    s->size = static_cast<std::uint16_t>(chunk);
    s->active = true;
    s->next_toggle = true;
    return Outcome::kPending;
  }

  // Continuation frame.
  if (!s->active) {
    ++stats_.missed_start;
    return Outcome::kDropped;
  }
  if (s->transfer_id != meta.transfer_id) {
    ++stats_.wrong_transfer_id;
    return Outcome::kDropped;
  }
  if (tail.toggle != s->next_toggle) {
    ++stats_.wrong_toggle;
    return Outcome::kDropped;
  }
  if (s->size + data_len > s->max_payload) {
    ++stats_.too_long;
    s->active = false;
    return Outcome::kDropped;
  }
  std::memcpy(s->buf.data() + s->size, frame.data.data(), data_len);
  s->size = static_cast<std::uint16_t>(s->size + data_len);
  s->next_toggle = !s->next_toggle;
  s->last = now;
  if (!tail.end) return Outcome::kPending;

  s->active = false;
  if (dronecanTransferCrc(s->signature, s->buf.data(), s->size) != s->crc) {
    ++stats_.crc_mismatch;
    return Outcome::kDropped;
  }
  s->has_completed = true;
  s->last_completed = s->transfer_id;
  meta.priority = s->priority;
  out = Transfer{meta, s->buf.data(), s->size, s->start_stamp};
  ++stats_.transfers;
  ++stats_.multi_frame;
  return Outcome::kComplete;
}

std::uint8_t TransferIdCounter::next(TransferKind kind, std::uint16_t type_id,
                                     std::uint8_t destination) noexcept {
  Slot* free_slot = nullptr;
  for (Slot& s : slots_) {
    if (s.used && s.kind == kind && s.type_id == type_id && s.destination == destination) {
      const std::uint8_t tid = s.next;
      s.next = static_cast<std::uint8_t>((s.next + 1) & kTransferIdMask);
      return tid;
    }
    if (!s.used && free_slot == nullptr) free_slot = &s;
  }
  if (free_slot == nullptr) free_slot = &slots_[0];  // more streams than slots: reuse (ids restart)
  *free_slot = Slot{true, kind, type_id, destination, 1};
  return 0;
}

}  // namespace snbv::dronecan
