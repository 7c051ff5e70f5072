#include "snbv/firmware_bridge/candump.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <vector>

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

// The JSON of every line: nlohmann/json keeps the keys in the order written, escapes the
// strings (bytes that are not UTF-8 become U+FFFD) and writes NaN and infinities as null.
// Numbers of MAVLink's float fields are floats (number_float_t = float): they are printed
// as the shortest text that reads back as the same float, not with double's 17 digits.
using Json = nlohmann::basic_json<nlohmann::ordered_map, std::vector, std::string, bool, std::int64_t,
                                  std::uint64_t, float>;

std::string dumpJson(const Json& j) {
  return j.dump(-1, ' ', true, Json::error_handler_t::replace);
}

// One output line: the time stamp as candump wrote it (exact to the nanosecond, trailing zeros
// kept, which a binary float cannot carry), then `object`'s members.
void appendLine(std::string& out, const std::string& stamp, const Json& object) {
  out += "{\"t\":";
  out += stamp;
  out += ',';
  out += dumpJson(object).substr(1);
  out += '\n';
}

std::string hexText(const std::uint8_t* d, std::size_t n) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s;
  s.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    s.push_back(kDigits[d[i] >> 4]);
    s.push_back(kDigits[d[i] & 0xF]);
  }
  return s;
}

std::string fixedText(const char* s, std::size_t n) {
  return std::string(s, ::strnlen(s, n));
}

// time_boot_ms and the local position x, y, z and velocity vx, vy, vz of a MAVLink message.
template <typename Message>
void addTimePositionVelocity(Json& j, const Message& m) {
  j["time_boot_ms"] = m.time_boot_ms;
  j["x"] = m.x;
  j["y"] = m.y;
  j["z"] = m.z;
  j["vx"] = m.vx;
  j["vy"] = m.vy;
  j["vz"] = m.vz;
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

void addPositionTarget(Json& j, const mavlink::PositionTarget& t) {
  addTimePositionVelocity(j, t);
  j["afx"] = t.afx;
  j["afy"] = t.afy;
  j["afz"] = t.afz;
  j["yaw"] = t.yaw;
  j["yaw_rate"] = t.yaw_rate;
  j["type_mask"] = t.type_mask;
  j["coordinate_frame"] = t.coordinate_frame;
}

void addSysStatus(Json& j, const mavlink::SysStatus& ss) {
  j["sensors_present"] = ss.sensors_present;
  j["sensors_enabled"] = ss.sensors_enabled;
  j["sensors_health"] = ss.sensors_health;
  j["load"] = ss.load;
  j["voltage_battery"] = ss.voltage_battery_mv;
  j["current_battery"] = ss.current_battery_ca;
  j["battery_remaining"] = ss.battery_remaining;
  j["drop_rate_comm"] = ss.drop_rate_comm;
  j["errors_comm"] = ss.errors_comm;
  for (std::size_t i = 0; i < 4; ++i) j["errors_count" + std::to_string(i + 1)] = ss.errors_count[i];
  j["sensors_present_extended"] = ss.sensors_present_extended;
  j["sensors_enabled_extended"] = ss.sensors_enabled_extended;
  j["sensors_health_extended"] = ss.sensors_health_extended;
}

void addAttitude(Json& j, const mavlink::AttitudeQuaternion& aq) {
  j["time_boot_ms"] = aq.time_boot_ms;
  const float q[] = {aq.q1, aq.q2, aq.q3, aq.q4};
  for (std::size_t i = 0; i < 4; ++i) j["q" + std::to_string(i + 1)] = q[i];
  j["rollspeed"] = aq.rollspeed;
  j["pitchspeed"] = aq.pitchspeed;
  j["yawspeed"] = aq.yawspeed;
  for (std::size_t i = 0; i < 4; ++i) j["repr_offset_q" + std::to_string(i + 1)] = aq.repr_offset_q[i];
}

void addMavlinkFields(Json& j, const mavlink::Frame& f) {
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
  if (unpack(f, hb)) {
    j["custom_mode"] = hb.custom_mode;
    j["type"] = hb.type;
    j["autopilot"] = hb.autopilot;
    j["base_mode"] = hb.base_mode;
    j["system_status"] = hb.system_status;
    j["mavlink_version"] = hb.mavlink_version;
  } else if (unpack(f, ss)) {
    addSysStatus(j, ss);
  } else if (unpack(f, cl)) {
    j["command"] = cl.command;
    j["target_system"] = cl.target_system;
    j["target_component"] = cl.target_component;
    j["confirmation"] = cl.confirmation;
    for (std::size_t i = 0; i < 7; ++i) j["param" + std::to_string(i + 1)] = cl.param[i];
  } else if (unpack(f, ca)) {
    j["command"] = ca.command;
    j["result"] = ca.result;
    j["progress"] = ca.progress;
    j["result_param2"] = ca.result_param2;
    j["target_system"] = ca.target_system;
    j["target_component"] = ca.target_component;
  } else if (unpack(f, lp)) {
    addTimePositionVelocity(j, lp);
  } else if (unpack(f, aq)) {
    addAttitude(j, aq);
  } else if (unpack(f, sp)) {
    addPositionTarget(j, sp);
    j["target_system"] = sp.target_system;
    j["target_component"] = sp.target_component;
  } else if (unpack(f, pt)) {
    addPositionTarget(j, pt);
  } else if (unpack(f, st)) {
    j["severity"] = st.severity;
    j["text"] = fixedText(st.text.data(), st.text.size());
    j["id"] = st.id;
    j["chunk_seq"] = st.chunk_seq;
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
  // The members every object of this line starts with (after "t").
  Json head;
  head["iface"] = iface;
  const auto unknown_before = rx_.stats().unknown_type;
  const auto dropped_before = rx_.stats().dropped();
  dronecan::Transfer t;
  const auto outcome = rx_.accept(f, t);
  if (rx_.stats().unknown_type != unknown_before && f.len > 0 && (f.data[f.len - 1] & 0x80u) != 0) {
    ++stats_.unknown_types;
    const auto m = dronecan::parseFrameId(f.id);
    Json j = head;
    j["kind"] = kindName(m.kind);
    j["type"] = nullptr;
    j["type_id"] = m.type_id;
    j["source"] = m.source;
    j["first_frame"] = hexText(f.data.data(), f.len);
    appendLine(out, stamp, j);
  }
  if (outcome != dronecan::Reassembler::Outcome::kComplete) {
    stats_.frames_dropped += rx_.stats().dropped() - dropped_before;
    return true;
  }
  ++stats_.transfers;
  const auto& m = t.meta;
  const char* type = "?";
  Json fields = Json::object();
  using namespace dronecan;
  bool ok = true;
  if (m.kind == TransferKind::kMessage && m.type_id == NodeStatus::kTypeId) {
    type = "uavcan.protocol.NodeStatus";
    NodeStatus ns;
    ok = decode(t.payload, t.size, ns);
    if (ok) {
      fields["uptime_sec"] = ns.uptime_sec;
      fields["health"] = ns.health;
      fields["mode"] = ns.mode;
      fields["sub_mode"] = ns.sub_mode;
      fields["vendor_specific_status_code"] = ns.vendor_specific_status_code;
    }
  } else if (m.kind == TransferKind::kMessage && m.type_id == ArmingStatus::kTypeId) {
    type = "uavcan.equipment.safety.ArmingStatus";
    ArmingStatus as;
    ok = decode(t.payload, t.size, as);
    if (ok) fields["status"] = as.status;
  } else if (m.type_id == GetNodeInfoResponse::kTypeId && m.kind == TransferKind::kRequest) {
    type = "uavcan.protocol.GetNodeInfo";
    ok = t.size == 0;
  } else if (m.type_id == GetNodeInfoResponse::kTypeId && m.kind == TransferKind::kResponse) {
    type = "uavcan.protocol.GetNodeInfo";
    auto info = std::make_unique<GetNodeInfoResponse>();
    ok = decode(t.payload, t.size, *info);
    if (ok) {
      fields["uptime_sec"] = info->status.uptime_sec;
      fields["health"] = info->status.health;
      fields["mode"] = info->status.mode;
      fields["sub_mode"] = info->status.sub_mode;
      fields["vendor_specific_status_code"] = info->status.vendor_specific_status_code;
      fields["sw_version"] =
          std::to_string(info->software.major) + "." + std::to_string(info->software.minor);
      fields["sw_optional_field_flags"] = info->software.optional_field_flags;
      fields["vcs_commit"] = info->software.vcs_commit;
      fields["image_crc"] = info->software.image_crc;
      fields["hw_version"] =
          std::to_string(info->hardware.major) + "." + std::to_string(info->hardware.minor);
      fields["unique_id"] = hexText(info->hardware.unique_id.data(), info->hardware.unique_id.size());
      fields["certificate_of_authenticity"] = hexText(info->hardware.coa.data(), info->hardware.coa_len);
      fields["name"] = fixedText(info->name.data(), info->name_len);
    }
  } else if (m.kind == TransferKind::kMessage && m.type_id == Targetted::kTypeId) {
    type = "uavcan.tunnel.Targetted";
    Targetted tg;
    ok = decode(t.payload, t.size, tg);
    if (ok) {
      fields["protocol"] = tg.protocol;
      fields["target_node"] = tg.target_node;
      fields["serial_id"] = tg.serial_id;
      fields["options"] = tg.options;
      fields["baudrate"] = tg.baudrate;
      fields["buffer_len"] = tg.buffer_len;
      fields["buffer"] = hexText(tg.buffer.data(), tg.buffer_len);
    }
    // ArduPilot marks its tunnel UNDEFINED (255); MAVLink (0) and MAVLINK2 (1) are parsed too.
    const bool mavlink_stream = tg.protocol == Targetted::kProtocolMavlink2 ||
                                tg.protocol == Targetted::kProtocolMavlink ||
                                tg.protocol == Targetted::kProtocolUndefined;
    if (ok && mavlink_stream) {
      // The transfer line first, then the MAVLink messages it completed.
      Json j = head;
      j["kind"] = "message";
      j["type"] = type;
      j["type_id"] = m.type_id;
      j["priority"] = m.priority;
      j["source"] = m.source;
      j["transfer_id"] = m.transfer_id;
      j["fields"] = std::move(fields);
      appendLine(out, stamp, j);
      mavlink::Parser& p = streamFor(m.source, tg.target_node);
      p.push(tg.buffer.data(), tg.buffer_len);
      mavlink::Frame mf;
      while (p.poll(mf)) {
        ++stats_.mavlink;
        const mavlink::MessageInfo* info = mavlink::messageInfo(mf.header.msgid);
        Json message = head;
        message["from_node"] = m.source;
        message["to_node"] = tg.target_node;
        message["mavlink"] = info != nullptr ? info->name : "?";
        message["msgid"] = mf.header.msgid;
        message["sysid"] = mf.header.sysid;
        message["compid"] = mf.header.compid;
        message["seq"] = mf.header.seq;
        Json message_fields;
        message_fields["len"] = mf.len;
        addMavlinkFields(message_fields, mf);
        message["fields"] = std::move(message_fields);
        appendLine(out, stamp, message);
      }
      return true;
    }
  }
  Json j = head;
  j["kind"] = kindName(m.kind);
  j["type"] = type;
  j["type_id"] = m.type_id;
  j["priority"] = m.priority;
  j["source"] = m.source;
  if (m.kind == TransferKind::kRequest || m.kind == TransferKind::kResponse) j["destination"] = m.destination;
  j["transfer_id"] = m.transfer_id;
  if (ok) {
    j["fields"] = std::move(fields);
  } else {
    j["fields"] = Json{{"undecodable_payload", hexText(t.payload, t.size)}};
  }
  appendLine(out, stamp, j);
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
  const auto& r = rx_.stats();
  Json j;
  j["lines"] = stats_.lines;
  j["bad_lines"] = stats_.bad_lines;
  j["frames"] = stats_.frames;
  j["transfers"] = stats_.transfers;
  j["mavlink"] = stats_.mavlink;
  j["unknown_types"] = stats_.unknown_types;
  j["frames_dropped"] = stats_.frames_dropped;
  j["crc_mismatch"] = r.crc_mismatch;
  j["duplicate"] = r.duplicate;
  j["missed_start"] = r.missed_start;
  j["long_lines"] = stats_.long_lines;
  return dumpJson(j);
}

}  // namespace snbv
