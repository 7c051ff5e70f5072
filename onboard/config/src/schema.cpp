#include "snbv/config/schema.hpp"

#include <charconv>
#include <cmath>

namespace snbv::config {

namespace {

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == std::trunc(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string rangeText(const Entry& e) {
  const bool lo = std::isfinite(e.min);
  const bool hi = std::isfinite(e.max);
  if (lo && hi) return " in [" + number(e.min) + ", " + number(e.max) + "]";
  if (lo) return " >= " + number(e.min);
  if (hi) return " <= " + number(e.max);
  return "";
}

std::string unitText(const Entry& e) {
  return e.units.empty() ? "" : " " + e.units;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) {
    if (!out.empty()) out += ", ";
    out += w;
  }
  return out;
}

std::string countText(const Entry& e, const char* what) {
  if (e.min_items == e.max_items) return "a list of " + std::to_string(e.min_items) + " " + what;
  if (e.max_items == std::numeric_limits<std::size_t>::max()) {
    return "a list of at least " + std::to_string(e.min_items) + " " + what;
  }
  return "a list of " + std::to_string(e.min_items) + " to " + std::to_string(e.max_items) + " " + what;
}

}  // namespace

std::string Entry::allowed() const {
  switch (kind) {
    case Kind::kBool: return "true or false";
    case Kind::kInt:
      if (!choices.empty()) return "one of: " + joined(choices) + unitText(*this);
      return "an integer" + rangeText(*this) + unitText(*this);
    case Kind::kFloat: return "a number" + rangeText(*this) + unitText(*this);
    case Kind::kString:
      if (!choices.empty()) return "one of: " + joined(choices);
      return "a string of " + std::to_string(min_items) + " to " + std::to_string(max_items) + " characters";
    case Kind::kFloatArray: {
      std::string each = rangeText(*this);
      return countText(*this, "numbers") + (each.empty() ? "" : ", each" + each) + unitText(*this);
    }
    case Kind::kStringList:
      return countText(*this, "strings") + (choices.empty() ? "" : ", each one of: " + joined(choices));
    case Kind::kSection: return "a map with keys: " + (child ? child->keyList() : std::string());
    case Kind::kSectionList:
      return countText(*this, "maps") + " with keys: " + (child ? child->keyList() : std::string());
  }
  return "";
}

const Entry* Section::find(std::string_view key) const noexcept {
  for (const auto& e : entries_) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

std::string Section::keyList() const {
  std::string out;
  for (const auto& e : entries_) {
    if (!out.empty()) out += ", ";
    out += e.key;
  }
  return out;
}

KeyValue readKey(const Section& schema, const void* object, std::string_view dotted) {
  const std::size_t dot = dotted.find('.');
  const Entry* e = schema.find(dotted.substr(0, dot));
  if (e == nullptr) return {};
  if (dot == std::string_view::npos) {
    if (e->kind == Kind::kSection || e->kind == Kind::kSectionList) return {};
    return {e, e->read(object)};
  }
  if (e->kind != Kind::kSection) return {};
  return readKey(*e->child, e->cmember(object), dotted.substr(dot + 1));
}

Entry& Section::push(Entry e) {
  entries_.push_back(std::move(e));
  return entries_.back();
}

}  // namespace snbv::config
