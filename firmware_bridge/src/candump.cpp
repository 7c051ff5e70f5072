#include "snbv/firmware_bridge/candump.hpp"

#include <cinttypes>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <initializer_list>

#include "snbv/firmware_bridge/dronecan_types.hpp"

namespace snbv {
namespace {

int hexValue(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string_view nextToken(std::string_view& s) {
  std::size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  std::size_t j = i;
  while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r' && s[j] != '\n') ++j;
  const std::string_view tok = s.substr(i, j - i);
  s.remove_prefix(j);
  return tok;
}

void appendf(std::string& out, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
void appendf(std::string& out, const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (n > 0) out.append(buf, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buf - 1));
}

void appendFloat(std::string& out, const char* key, double v) {
  if (std::isfinite(v)) {
    appendf(out, ",\"%s\":%.9g", key, v);
  } else {
    appendf(out, ",\"%s\":null", key);
  }
}

struct FloatField {
  const char* key;
  double value;
};

void appendFloats(std::string& out, std::initializer_list<FloatField> fields) {
  for (const FloatField& field : fields) appendFloat(out, field.key, field.value);
}

// time_boot_ms and the local position x, y, z and velocity vx, vy, vz of a MAVLink message.
template <typename Message>
void appendTimePositionVelocity(std::string& out, const Message& m) {
  appendf(out, ",\"time_boot_ms\":%" PRIu32, m.time_boot_ms);
  appendFloats(out, {{"x", m.x}, {"y", m.y}, {"z", m.z}, {"vx", m.vx}, {"vy", m.vy}, {"vz", m.vz}});
}

void appendString(std::string& out, const char* key, const char* s, std::size_t n) {
  appendf(out, ",\"%s\":\"", key);
  for (std::size_t i = 0; i < n && s[i] != '\0'; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '"' || c == '\\') {
      out.push_back('\\');
      out.push_back(static_cast<char>(c));
    } else if (c < 0x20 || c >= 0x7F) {
      appendf(out, "\\u%04x", c);
    } else {
      out.push_back(static_cast<char>(c));
    }
  }
  out.push_back('"');
}

void appendHex(std::string& out, const char* key, const std::uint8_t* d, std::size_t n) {
  appendf(out, ",\"%s\":\"", key);
  for (std::size_t i = 0; i < n; ++i) appendf(out, "%02x", d[i]);
  out.push_back('"');
}

const char* kindName(dronecan::TransferKind k) {
  switch (k) {
    case dronecan::TransferKind::kMessage: return "message";
    case dronecan::TransferKind::kAnonymous: return "anonymous";
    case dronecan::TransferKind::kRequest: return "request";
    case dronecan::TransferKind::kResponse: return "response";
  }
  return "?";
}

void appendMavlinkFields(std::string& out, const mavlink::Frame& f) {
  using namespace mavlink;
  Heartbeat hb;
  SysStatus ss;
  CommandLong cl;
  CommandAck ca;
  LocalPositionNed lp;
  AttitudeQuaternion aq;
  SetPositionTargetLocalNed sp;
  PositionTargetLocalNed pt;
  StatusText st;
  auto target = [&](const PositionTarget& t) {
    appendTimePositionVelocity(out, t);
    appendFloats(out,
                 {{"afx", t.afx}, {"afy", t.afy}, {"afz", t.afz}, {"yaw", t.yaw}, {"yaw_rate", t.yaw_rate}});
    appendf(out, ",\"type_mask\":%u,\"coordinate_frame\":%u", t.type_mask, t.coordinate_frame);
  };
  if (unpack(f, hb)) {
    appendf(out,
            ",\"custom_mode\":%" PRIu32
            ",\"type\":%u,\"autopilot\":%u,\"base_mode\":%u,\"system_status\":%u,"
            "\"mavlink_version\":%u",
            hb.custom_mode, hb.type, hb.autopilot, hb.base_mode, hb.system_status, hb.mavlink_version);
  } else if (unpack(f, ss)) {
    appendf(out,
            ",\"sensors_present\":%" PRIu32 ",\"sensors_enabled\":%" PRIu32 ",\"sensors_health\":%" PRIu32
            ",\"load\":%u,\"voltage_battery\":%u,\"current_battery\":%d,\"battery_remaining\":%d,"
            "\"drop_rate_comm\":%u,\"errors_comm\":%u,\"errors_count1\":%u,\"errors_count2\":%u,"
            "\"errors_count3\":%u,\"errors_count4\":%u,\"sensors_present_extended\":%" PRIu32
            ",\"sensors_enabled_extended\":%" PRIu32 ",\"sensors_health_extended\":%" PRIu32,
            ss.sensors_present, ss.sensors_enabled, ss.sensors_health, ss.load, ss.voltage_battery_mv,
            ss.current_battery_ca, ss.battery_remaining, ss.drop_rate_comm, ss.errors_comm,
            ss.errors_count[0], ss.errors_count[1], ss.errors_count[2], ss.errors_count[3],
            ss.sensors_present_extended, ss.sensors_enabled_extended, ss.sensors_health_extended);
  } else if (unpack(f, cl)) {
    appendf(out, ",\"command\":%u,\"target_system\":%u,\"target_component\":%u,\"confirmation\":%u",
            cl.command, cl.target_system, cl.target_component, cl.confirmation);
    for (std::size_t i = 0; i < 7; ++i) {
      char key[8];
      std::snprintf(key, sizeof key, "param%zu", i + 1);
      appendFloat(out, key, cl.param[i]);
    }
  } else if (unpack(f, ca)) {
    appendf(out,
            ",\"command\":%u,\"result\":%u,\"progress\":%u,\"result_param2\":%d,\"target_system\":%u,"
            "\"target_component\":%u",
            ca.command, ca.result, ca.progress, ca.result_param2, ca.target_system, ca.target_component);
  } else if (unpack(f, lp)) {
    appendTimePositionVelocity(out, lp);
  } else if (unpack(f, aq)) {
    appendf(out, ",\"time_boot_ms\":%" PRIu32, aq.time_boot_ms);
    appendFloats(out, {{"q1", aq.q1},
                       {"q2", aq.q2},
                       {"q3", aq.q3},
                       {"q4", aq.q4},
                       {"rollspeed", aq.rollspeed},
                       {"pitchspeed", aq.pitchspeed},
                       {"yawspeed", aq.yawspeed},
                       {"repr_offset_q1", aq.repr_offset_q[0]},
                       {"repr_offset_q2", aq.repr_offset_q[1]},
                       {"repr_offset_q3", aq.repr_offset_q[2]},
                       {"repr_offset_q4", aq.repr_offset_q[3]}});
  } else if (unpack(f, sp)) {
    target(sp);
    appendf(out, ",\"target_system\":%u,\"target_component\":%u", sp.target_system, sp.target_component);
  } else if (unpack(f, pt)) {
    target(pt);
  } else if (unpack(f, st)) {
    appendf(out, ",\"severity\":%u", st.severity);
    appendString(out, "text", st.text.data(), st.text.size());
    appendf(out, ",\"id\":%u,\"chunk_seq\":%u", st.id, st.chunk_seq);
  }
}

}  // namespace

bool parseCandumpLine(std::string_view line, CanFrame& frame, std::string& stamp_text, std::string& iface,
                      std::string& error) {
  std::string_view s = line;
  const std::string_view stamp = nextToken(s);
  if (stamp.size() < 3 || stamp.front() != '(' || stamp.back() != ')') {
    error = "expected '(seconds.micros)' time stamp";
    return false;
  }
  const std::string_view num = stamp.substr(1, stamp.size() - 2);
  std::int64_t sec = 0;
  std::int64_t frac_ns = 0;
  std::size_t i = 0;
  for (; i < num.size() && num[i] != '.'; ++i) {
    if (num[i] < '0' || num[i] > '9' || i >= 10) {  // 10 digits: fits int64 nanoseconds
      error = "bad time stamp";
      return false;
    }
    sec = sec * 10 + (num[i] - '0');
  }
  if (i == 0 || i == num.size() || i + 1 == num.size() || sec > 9'000'000'000) {
    error = "bad time stamp";
    return false;
  }
  std::int64_t scale = 100000000;
  for (std::size_t j = i + 1; j < num.size(); ++j) {
    if (num[j] < '0' || num[j] > '9' || j - i > 9) {
      error = "bad time stamp";
      return false;
    }
    frac_ns += (num[j] - '0') * scale;
    scale /= 10;
  }
  const std::string_view ifname = nextToken(s);
  if (ifname.empty() || ifname.size() > 15) {
    error = "missing interface name";
    return false;
  }
  const std::string_view tok = nextToken(s);
  const std::size_t hash = tok.find('#');
  if (hash == std::string_view::npos || hash == 0) {
    error = "expected ID#DATA";
    return false;
  }
  const std::string_view trailing = nextToken(s);  // newer candump adds a direction flag
  if (!(trailing.empty() || trailing == "R" || trailing == "T") || !nextToken(s).empty()) {
    error = "unexpected text after the frame";
    return false;
  }
  const std::string_view id_text = tok.substr(0, hash);
  if (id_text.size() != 3 && id_text.size() != 8) {
    error = "CAN id must have 3 (standard) or 8 (extended) hex digits";
    return false;
  }
  std::uint32_t id = 0;
  for (char c : id_text) {
    const int v = hexValue(c);
    if (v < 0) {
      error = "bad hex digit in the CAN id";
      return false;
    }
    id = (id << 4) | static_cast<std::uint32_t>(v);
  }
  CanFrame f;
  f.flags = 0;
  if (id_text.size() == 8) {
    f.flags |= CanFrame::kExtended;
    if ((id & 0x20000000u) != 0) f.flags |= CanFrame::kError;
    id &= kCanExtIdMask;
  } else if (id > 0x7FF) {
    error = "standard CAN id above 0x7FF";
    return false;
  }
  f.id = id;
  std::string_view data = tok.substr(hash + 1);
  std::size_t max_len = kCanClassicMaxLen;
  if (!data.empty() && data.front() == '#') {  // CAN FD: ID##<flags nibble><data>
    if (data.size() < 2 || hexValue(data[1]) < 0) {
      error = "CAN FD frame without its flags nibble";
      return false;
    }
    f.flags |= CanFrame::kFd;
    if ((hexValue(data[1]) & 1) != 0) f.flags |= CanFrame::kBrs;
    data.remove_prefix(2);
    max_len = kCanFdMaxLen;
  } else if (!data.empty() && (data.front() == 'R' || data.front() == 'r')) {
    f.flags |= CanFrame::kRemote;
    f.len = 0;
    frame = f;
    stamp_text.assign(num);
    iface.assign(ifname);
    frame.stamp = TimePoint{Duration{sec * 1'000'000'000 + frac_ns}};
    return true;
  }
  std::size_t n = 0;
  for (std::size_t k = 0; k < data.size();) {
    if (data[k] == '.') {
      ++k;
      continue;
    }
    if (k + 1 >= data.size() || hexValue(data[k]) < 0 || hexValue(data[k + 1]) < 0) {
      error = "data must be pairs of hex digits";
      return false;
    }
    if (n >= max_len) {
      error = "too many data bytes for the frame type";
      return false;
    }
    f.data[n++] = static_cast<std::uint8_t>(hexValue(data[k]) * 16 + hexValue(data[k + 1]));
    k += 2;
  }
  f.len = static_cast<std::uint8_t>(n);
  f.stamp = TimePoint{Duration{sec * 1'000'000'000 + frac_ns}};
  frame = f;
  stamp_text.assign(num);
  iface.assign(ifname);
  return true;
}

CandumpDecoder::CandumpDecoder()
    : rx_(
          0,
          [] {
            std::size_t n = 0;
            return dronecan::linkTypes(n);
          }(),
          [] {
            std::size_t n = 0;
            (void)dronecan::linkTypes(n);
            return n;
          }()),
      streams_(std::make_unique<std::array<Stream, 32>>()) {}

mavlink::Parser& CandumpDecoder::streamFor(std::uint8_t from, std::uint8_t to) {
  Stream* free_slot = nullptr;
  for (Stream& s : *streams_) {
    if (s.used && s.from == from && s.to == to) return s.parser;
    if (!s.used && free_slot == nullptr) free_slot = &s;
  }
  if (free_slot == nullptr) free_slot = &(*streams_)[(from * 31u + to) % streams_->size()];
  free_slot->used = true;
  free_slot->from = from;
  free_slot->to = to;
  free_slot->parser = mavlink::Parser{};
  return free_slot->parser;
}

bool CandumpDecoder::feed(std::string_view line, std::string& out, std::string& error) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || line.back() == ' '))
    line.remove_suffix(1);
  std::size_t lead = 0;
  while (lead < line.size() && (line[lead] == ' ' || line[lead] == '\t')) ++lead;
  line.remove_prefix(lead);
  if (line.empty()) return true;
  ++stats_.lines;
  CanFrame f;
  std::string stamp;
  std::string iface;
  if (!parseCandumpLine(line, f, stamp, iface, error)) {
    ++stats_.bad_lines;
    return false;
  }
  ++stats_.frames;
  // `"t":<stamp>,"iface":"<escaped name>"`, shared by every object of this line.
  std::string head;
  appendf(head, "\"t\":%s", stamp.c_str());
  appendString(head, "iface", iface.data(), iface.size());
  const auto unknown_before = rx_.stats().unknown_type;
  const auto dropped_before = rx_.stats().dropped();
  dronecan::Transfer t;
  const auto outcome = rx_.accept(f, t);
  if (rx_.stats().unknown_type != unknown_before && f.len > 0 && (f.data[f.len - 1] & 0x80u) != 0) {
    ++stats_.unknown_types;
    const auto m = dronecan::parseFrameId(f.id);
    appendf(out, "{%s,\"kind\":\"%s\",\"type\":null,\"type_id\":%u,\"source\":%u", head.c_str(),
            kindName(m.kind), m.type_id, m.source);
    appendHex(out, "first_frame", f.data.data(), f.len);
    out += "}\n";
  }
  if (outcome != dronecan::Reassembler::Outcome::kComplete) {
    stats_.frames_dropped += rx_.stats().dropped() - dropped_before;
    return true;
  }
  ++stats_.transfers;
  const auto& m = t.meta;
  const char* type = "?";
  std::string fields;
  using namespace dronecan;
  bool ok = true;
  if (m.kind == TransferKind::kMessage && m.type_id == NodeStatus::kTypeId) {
    type = "uavcan.protocol.NodeStatus";
    NodeStatus ns;
    ok = decode(t.payload, t.size, ns);
    if (ok) {
      appendf(fields,
              ",\"uptime_sec\":%" PRIu32
              ",\"health\":%u,\"mode\":%u,\"sub_mode\":%u,"
              "\"vendor_specific_status_code\":%u",
              ns.uptime_sec, ns.health, ns.mode, ns.sub_mode, ns.vendor_specific_status_code);
    }
  } else if (m.kind == TransferKind::kMessage && m.type_id == ArmingStatus::kTypeId) {
    type = "uavcan.equipment.safety.ArmingStatus";
    ArmingStatus as;
    ok = decode(t.payload, t.size, as);
    if (ok) appendf(fields, ",\"status\":%u", as.status);
  } else if (m.type_id == GetNodeInfoResponse::kTypeId && m.kind == TransferKind::kRequest) {
    type = "uavcan.protocol.GetNodeInfo";
    ok = t.size == 0;
  } else if (m.type_id == GetNodeInfoResponse::kTypeId && m.kind == TransferKind::kResponse) {
    type = "uavcan.protocol.GetNodeInfo";
    auto info = std::make_unique<GetNodeInfoResponse>();
    ok = decode(t.payload, t.size, *info);
    if (ok) {
      appendf(fields,
              ",\"uptime_sec\":%" PRIu32
              ",\"health\":%u,\"mode\":%u,\"sub_mode\":%u,\"vendor_specific_status_code\":%u,"
              "\"sw_version\":\"%u.%u\",\"sw_optional_field_flags\":%u,\"vcs_commit\":%" PRIu32
              ",\"image_crc\":%" PRIu64 ",\"hw_version\":\"%u.%u\"",
              info->status.uptime_sec, info->status.health, info->status.mode, info->status.sub_mode,
              info->status.vendor_specific_status_code, info->software.major, info->software.minor,
              info->software.optional_field_flags, info->software.vcs_commit, info->software.image_crc,
              info->hardware.major, info->hardware.minor);
      appendHex(fields, "unique_id", info->hardware.unique_id.data(), info->hardware.unique_id.size());
      appendHex(fields, "certificate_of_authenticity", info->hardware.coa.data(), info->hardware.coa_len);
      appendString(fields, "name", info->name.data(), info->name_len);
    }
  } else if (m.kind == TransferKind::kMessage && m.type_id == Targetted::kTypeId) {
    type = "uavcan.tunnel.Targetted";
    Targetted tg;
    ok = decode(t.payload, t.size, tg);
    if (ok) {
      appendf(fields,
              ",\"protocol\":%u,\"target_node\":%u,\"serial_id\":%d,\"options\":%u,\"baudrate\":%" PRIu32
              ",\"buffer_len\":%u",
              tg.protocol, tg.target_node, tg.serial_id, tg.options, tg.baudrate, tg.buffer_len);
      appendHex(fields, "buffer", tg.buffer.data(), tg.buffer_len);
    }
    // ArduPilot marks its tunnel UNDEFINED (255); MAVLink (0) and MAVLINK2 (1) are parsed too.
    const bool mavlink_stream = tg.protocol == Targetted::kProtocolMavlink2 ||
                                tg.protocol == Targetted::kProtocolMavlink ||
                                tg.protocol == Targetted::kProtocolUndefined;
    if (ok && mavlink_stream) {
      // The transfer line first, then the MAVLink messages it completed.
      appendf(out,
              "{%s,\"kind\":\"message\",\"type\":\"%s\",\"type_id\":%u,\"priority\":%u,"
              "\"source\":%u,\"transfer_id\":%u,\"fields\":{",
              head.c_str(), type, m.type_id, m.priority, m.source, m.transfer_id);
      out.append(fields.size() > 0 ? fields.substr(1) : fields);
      out += "}}\n";
      mavlink::Parser& p = streamFor(m.source, tg.target_node);
      p.push(tg.buffer.data(), tg.buffer_len);
      mavlink::Frame mf;
      while (p.poll(mf)) {
        ++stats_.mavlink;
        const mavlink::MessageInfo* info = mavlink::messageInfo(mf.header.msgid);
        appendf(out,
                "{%s,\"from_node\":%u,\"to_node\":%u,\"mavlink\":\"%s\",\"msgid\":%" PRIu32
                ",\"sysid\":%u,\"compid\":%u,\"seq\":%u,\"fields\":{\"len\":%u",
                head.c_str(), m.source, tg.target_node, info != nullptr ? info->name : "?", mf.header.msgid,
                mf.header.sysid, mf.header.compid, mf.header.seq, mf.len);
        appendMavlinkFields(out, mf);
        out += "}}\n";
      }
      return true;
    }
  }
  appendf(out, "{%s,\"kind\":\"%s\",\"type\":\"%s\",\"type_id\":%u,\"priority\":%u,\"source\":%u",
          head.c_str(), kindName(m.kind), type, m.type_id, m.priority, m.source);
  if (m.kind == TransferKind::kRequest || m.kind == TransferKind::kResponse) {
    appendf(out, ",\"destination\":%u", m.destination);
  }
  appendf(out, ",\"transfer_id\":%u,\"fields\":{", m.transfer_id);
  if (ok) {
    out.append(fields.size() > 0 ? fields.substr(1) : fields);
  } else {
    std::string hex;
    appendHex(hex, "undecodable_payload", t.payload, t.size);
    out.append(hex.substr(1));
  }
  out += "}}\n";
  return true;
}

LineReader::Next LineReader::next(std::string_view& line) noexcept {
  // fgets stops at '\n' or a full buffer; a line that fills it is too long (one byte of
  // the buffer is spare so that exactly kMaxLineBytes plus '\n' still fits).
  if (std::fgets(buf_, static_cast<int>(sizeof buf_), in_) == nullptr) return Next::kEnd;
  std::size_t n = std::strlen(buf_);
  if (n > 0 && buf_[n - 1] == '\n') {
    line = std::string_view(buf_, n - 1);
    return Next::kLine;
  }
  if (n <= kMaxLineBytes && std::feof(in_)) {  // the last line, without '\n'
    line = std::string_view(buf_, n);
    return Next::kLine;
  }
  // Too long: drop the rest of it in buffer-sized pieces.
  while (std::fgets(buf_, static_cast<int>(sizeof buf_), in_) != nullptr) {
    n = std::strlen(buf_);
    if (n > 0 && buf_[n - 1] == '\n') break;
  }
  return Next::kTooLong;
}

std::string CandumpDecoder::summary() const {
  std::string s;
  const auto& r = rx_.stats();
  appendf(s,
          "{\"lines\":%" PRIu64 ",\"bad_lines\":%" PRIu64 ",\"frames\":%" PRIu64 ",\"transfers\":%" PRIu64
          ",\"mavlink\":%" PRIu64 ",\"unknown_types\":%" PRIu64 ",\"frames_dropped\":%" PRIu64
          ",\"crc_mismatch\":%" PRIu64 ",\"duplicate\":%" PRIu64 ",\"missed_start\":%" PRIu64
          ",\"long_lines\":%" PRIu64 "}",
          stats_.lines, stats_.bad_lines, stats_.frames, stats_.transfers, stats_.mavlink,
          stats_.unknown_types, stats_.frames_dropped, r.crc_mismatch, r.duplicate, r.missed_start,
          stats_.long_lines);
  return s;
}

}  // namespace snbv
