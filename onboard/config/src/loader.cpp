// The only translation unit in snbv that includes yaml-cpp.
#include "snbv/config/loader.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>

#include "snbv/common/bounded_file.hpp"

namespace snbv::config {

std::string ConfigError::message() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!key.empty()) out += key + ": ";
  out += problem;
  if (!allowed.empty()) out += "; allowed: " + allowed;
  return out;
}

namespace {

struct Failure {
  ConfigError error;
};

class Walker {
 public:
  explicit Walker(std::string file, std::vector<Setting>* settings = nullptr)
      : file_(std::move(file)), settings_(settings) {}

  [[noreturn]] void fail(ErrorKind kind, const YAML::Node& at, const std::string& key, std::string problem,
                         std::string allowed) const {
    ConfigError e;
    e.kind = kind;
    e.file = file_;
    e.line = at.IsDefined() ? at.Mark().line + 1 : 0;
    e.key = key;
    e.problem = std::move(problem);
    e.allowed = std::move(allowed);
    throw Failure{std::move(e)};
  }

  void section(const YAML::Node& node, const Section& schema, void* object, const std::string& path) {
    if (node.IsNull()) return;  // an empty document or "key:" with nothing under it
    if (!node.IsMap()) {
      fail(ErrorKind::kWrongType, node, path.empty() ? std::string("(top level)") : path,
           "expected a map, found " + shape(node), "a map with keys: " + schema.keyList());
    }
    std::map<std::string, int, std::less<>> seen;
    for (const auto& kv : node) {
      const YAML::Node& k = kv.first;
      const std::string key_path = join(path, k.IsScalar() ? k.Scalar() : std::string("?"));
      if (!k.IsScalar()) {
        fail(ErrorKind::kWrongType, k, key_path, "a key must be a plain word", "keys: " + schema.keyList());
      }
      const std::string& key = k.Scalar();
      const int line = k.Mark().line + 1;
      if (auto [it, fresh] = seen.emplace(key, line); !fresh) {
        fail(ErrorKind::kDuplicateKey, k, key_path,
             "duplicate key (first given at line " + std::to_string(it->second) + ")",
             "each key at most once");
      }
      const Entry* entry = schema.find(key);
      if (entry == nullptr) {
        std::string problem = "unknown key";
        if (const std::string near = nearest(schema, key); !near.empty()) {
          problem += " (did you mean '" + near + "'?)";
        }
        fail(ErrorKind::kUnknownKey, k, key_path, problem,
             "keys of " + (path.empty() ? std::string("the top level") : "'" + path + "'") + ": " +
                 schema.keyList());
      }
      value(kv.second, k, *entry, object, key_path);
    }
    for (const auto& check : schema.checks()) {
      if (std::string problem = check.test(object); !problem.empty()) {
        const YAML::Node at = find(node, check.key);
        fail(ErrorKind::kOutOfRange, at.IsDefined() ? at : node, join(path, check.key), problem, check.rule);
      }
    }
  }

 private:
  static std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

  /// The node of a dotted key below `node` ("link.setpoint_rate_hz"), undefined if absent.
  static YAML::Node find(const YAML::Node& node, const std::string& dotted) {
    YAML::Node at = node;
    std::size_t start = 0;
    while (start <= dotted.size()) {
      const std::size_t end = std::min(dotted.find('.', start), dotted.size());
      if (!at.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
      at = at[dotted.substr(start, end - start)];
      if (!at.IsDefined()) return at;
      start = end + 1;
    }
    return at;
  }

  static std::string shape(const YAML::Node& n) {
    if (n.IsMap()) return "a map";
    if (n.IsSequence()) return "a list";
    if (n.IsNull()) return "nothing";
    return "'" + n.Scalar() + "'";
  }

  static std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
        diag = up;
      }
    }
    return row[b.size()];
  }

  static std::string nearest(const Section& schema, const std::string& key) {
    std::string best;
    std::size_t best_d = std::max<std::size_t>(2, key.size() / 3) + 1;
    for (const auto& e : schema.entries()) {
      const std::size_t d = editDistance(key, e.key);
      if (d < best_d) {
        best_d = d;
        best = e.key;
      }
    }
    return best;
  }

  // A value YAML spells without quotes; quoted scalars ("5", '5') and scalars tagged as
  // strings (!!str 5) are strings, never numbers or booleans.
  static bool plain(const YAML::Node& n) {
    return n.IsScalar() && n.Tag() != "!" && n.Tag() != "tag:yaml.org,2002:str";
  }

  static bool parseDouble(const std::string& s, double& out) {
    if (s == ".inf" || s == "+.inf" || s == ".Inf" || s == "+.Inf") {
      out = INFINITY;
      return true;
    }
    if (s == "-.inf" || s == "-.Inf") {
      out = -INFINITY;
      return true;
    }
    if (s == ".nan" || s == ".NaN" || s == ".NAN") {
      out = NAN;
      return true;
    }
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (b != e && *b == '+') ++b;
    if (b == e) return false;
    const auto r = std::from_chars(b, e, out);
    return r.ec == std::errc() && r.ptr == e;
  }

  static bool parseInt(const std::string& s, std::int64_t& out) {
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (b != e && *b == '+') ++b;
    if (b == e) return false;
    const auto r = std::from_chars(b, e, out);
    return r.ec == std::errc() && r.ptr == e;
  }

  double number(const YAML::Node& n, const Entry& entry, const std::string& path, bool integer) {
    double v = 0.0;
    if (integer) {
      std::int64_t i = 0;
      if (!plain(n) || !parseInt(n.Scalar(), i)) {
        fail(ErrorKind::kWrongType, n, path, shape(n) + " is not an integer", entry.allowed());
      }
      v = static_cast<double>(i);
      if (!entry.choices.empty() &&
          std::find(entry.choices.begin(), entry.choices.end(), std::to_string(i)) == entry.choices.end()) {
        fail(ErrorKind::kOutOfRange, n, path, n.Scalar() + " is not an allowed value", entry.allowed());
      }
    } else if (!plain(n) || !parseDouble(n.Scalar(), v)) {
      fail(ErrorKind::kWrongType, n, path, shape(n) + " is not a number", entry.allowed());
    }
    if (!std::isfinite(v) || v < entry.min || v > entry.max) {
      fail(ErrorKind::kOutOfRange, n, path, n.Scalar() + " is out of range", entry.allowed());
    }
    return v;
  }

  std::string word(const YAML::Node& n, const Entry& entry, const std::string& path) {
    if (!n.IsScalar()) fail(ErrorKind::kWrongType, n, path, shape(n) + " is not a string", entry.allowed());
    const std::string& s = n.Scalar();
    if (!entry.choices.empty()) {
      if (std::find(entry.choices.begin(), entry.choices.end(), s) == entry.choices.end()) {
        fail(ErrorKind::kOutOfRange, n, path, "'" + s + "' is not a known choice", entry.allowed());
      }
    } else if (entry.kind == Kind::kString && (s.size() < entry.min_items || s.size() > entry.max_items)) {
      fail(ErrorKind::kOutOfRange, n, path, "string of " + std::to_string(s.size()) + " characters",
           entry.allowed());
    }
    return s;
  }

  void listLength(const YAML::Node& n, const Entry& entry, const std::string& path) {
    if (!n.IsSequence()) fail(ErrorKind::kWrongType, n, path, shape(n) + " is not a list", entry.allowed());
    if (n.size() < entry.min_items || n.size() > entry.max_items) {
      fail(ErrorKind::kOutOfRange, n, path, "a list of " + std::to_string(n.size()) + " items",
           entry.allowed());
    }
  }

  void value(const YAML::Node& n, const YAML::Node& key_node, const Entry& entry, void* object,
             const std::string& path) {
    if (n.IsNull() && entry.kind != Kind::kSection) {
      fail(ErrorKind::kWrongType, key_node, path, "has no value", entry.allowed());
    }
    if (settings_ != nullptr && entry.kind != Kind::kSection && entry.kind != Kind::kSectionList) {
      settings_->push_back({path, key_node.Mark().line + 1});
    }
    switch (entry.kind) {
      case Kind::kBool: {
        static const char* const kTrue[] = {"true", "True", "TRUE"};
        static const char* const kFalse[] = {"false", "False", "FALSE"};
        const std::string s = plain(n) ? n.Scalar() : std::string();
        bool v = false;
        if (std::any_of(std::begin(kTrue), std::end(kTrue), [&](const char* w) { return s == w; })) {
          v = true;
        } else if (!std::any_of(std::begin(kFalse), std::end(kFalse),
                                [&](const char* w) { return s == w; })) {
          fail(ErrorKind::kWrongType, n, path, shape(n) + " is not a boolean", entry.allowed());
        }
        entry.assign(object, Value(v));
        return;
      }
      case Kind::kInt:
        entry.assign(object, Value(static_cast<std::int64_t>(number(n, entry, path, true))));
        return;
      case Kind::kFloat: entry.assign(object, Value(number(n, entry, path, false))); return;
      case Kind::kString: entry.assign(object, Value(word(n, entry, path))); return;
      case Kind::kFloatArray: {
        listLength(n, entry, path);
        std::vector<double> v;
        for (std::size_t i = 0; i < n.size(); ++i) {
          v.push_back(number(n[i], entry, path + "[" + std::to_string(i) + "]", false));
        }
        entry.assign(object, Value(std::move(v)));
        return;
      }
      case Kind::kStringList: {
        listLength(n, entry, path);
        std::vector<std::string> v;
        for (std::size_t i = 0; i < n.size(); ++i) {
          v.push_back(word(n[i], entry, path + "[" + std::to_string(i) + "]"));
        }
        entry.assign(object, Value(std::move(v)));
        return;
      }
      case Kind::kSection: section(n, *entry.child, entry.member(object), path); return;
      case Kind::kSectionList: {
        listLength(n, entry, path);
        auto* items = static_cast<unsigned char*>(entry.resize_list(object, n.size()));
        for (std::size_t i = 0; i < n.size(); ++i) {
          section(n[i], *entry.child, items + i * entry.item_stride, path + "[" + std::to_string(i) + "]");
        }
        return;
      }
    }
  }

  std::string file_;
  std::vector<Setting>* settings_;
};

}  // namespace

namespace {

ConfigError fileError(ErrorKind kind, const std::string& file, std::string problem, std::string allowed) {
  ConfigError e;
  e.kind = kind;
  e.file = file;
  e.problem = std::move(problem);
  e.allowed = std::move(allowed);
  return e;
}

/// Counts the documents of a stream, at most two, without building nodes.
class DocumentCounter final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { starts[std::min<std::size_t>(count++, 1)] = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
  }
  void OnMapEnd() override {}
  std::size_t count = 0;
  YAML::Mark starts[2];
};

/// The one document of `text` (a null node for an empty stream); throws YAML exceptions.
/// Not YAML::LoadAll: yaml-cpp 0.7's LoadAll loops for ever, allocating, on a document
/// that starts with a token its parser never consumes, e.g. a "," outside a flow
/// collection (jbeder/yaml-cpp#1040, fixed upstream by #1319 after 0.8). Each
/// HandleNextDocument() returns; a second document that starts where the first did is
/// that stuck parser, reported as a syntax error. `second_line`: 1-based line of a real
/// second document, 0 when there is none.
YAML::Node loadOneDocument(const std::string& text, int* second_line) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCounter counter;
  for (int i = 0; i < 2 && parser.HandleNextDocument(counter); ++i) {
  }
  *second_line = 0;
  if (counter.count >= 2) {
    const YAML::Mark& a = counter.starts[0];
    const YAML::Mark& b = counter.starts[1];
    if (a.pos == b.pos) throw YAML::ParserException(a, "unexpected character (e.g. ',' outside [ ] or { })");
    *second_line = b.line + 1;
  }
  return YAML::Load(text);
}

/// `need_settings`: a document that is empty, null or only comments is an error (a file
/// meant to configure something that configures nothing is a mistake, not the defaults).
Result<Loaded, ConfigError> loadDocument(std::string_view text, const std::string& name,
                                         const Section& schema, void* object, bool need_settings,
                                         std::vector<Setting>* settings = nullptr) {
  try {
    int second_line = 0;
    const YAML::Node doc = loadOneDocument(std::string(text), &second_line);
    if (second_line > 0) {
      ConfigError e =
          fileError(ErrorKind::kSyntax, name, "more than one YAML document", "one document per config file");
      e.line = second_line;
      return Err{std::move(e)};
    }
    if (need_settings && (!doc.IsDefined() || doc.IsNull())) {
      return Err{fileError(ErrorKind::kEmpty, name, "holds no settings (empty, or only comments)",
                           "a map with keys: " + schema.keyList())};
    }
    Walker walker(name, settings);
    if (doc.IsDefined()) walker.section(doc, schema, object, "");
    return Loaded{};
  } catch (const Failure& f) {
    return Err{f.error};
  } catch (const YAML::DeepRecursion& ex) {
    // yaml-cpp's parser stops at its depth limit (DepthGuard) and calls that "bad file".
    ConfigError e =
        fileError(ErrorKind::kSyntax, name,
                  "nested deeper than " + std::to_string(ex.depth() - 1) + " levels of lists or maps",
                  "a config nests a few levels; YAML 1.2 block or flow syntax");
    e.line = ex.mark.is_null() ? 0 : ex.mark.line + 1;
    return Err{std::move(e)};
  } catch (const YAML::Exception& ex) {
    ConfigError e =
        fileError(ErrorKind::kSyntax, name, "YAML syntax error: " + ex.msg, "YAML 1.2 block or flow syntax");
    e.line = ex.mark.is_null() ? 0 : ex.mark.line + 1;
    return Err{std::move(e)};
  }
}

}  // namespace

Result<Loaded, ConfigError> loadTextInto(std::string_view text, const std::string& name,
                                         const Section& schema, void* object) {
  return loadDocument(text, name, schema, object, false);
}

namespace {

std::string scalarText(const Value& v);

Result<Loaded, ConfigError> loadFile(const std::string& path, const Section& schema, void* object,
                                     std::vector<Setting>* settings) {
  auto text = readBoundedFile(path, kMaxConfigFileBytes);
  if (!text) {
    const FileError& f = text.error();
    return Err{
        f.cannot_open
            ? fileError(ErrorKind::kMissingFile, path,
                        std::string("cannot open config file (") + std::strerror(f.error_number) + ")",
                        "a readable YAML file")
            : fileError(ErrorKind::kBadFile, path, "config file " + f.problem,
                        "a regular YAML file of at most " + std::to_string(kMaxConfigFileBytes) + " bytes")};
  }
  return loadDocument(text.value(), path, schema, object, true, settings);
}

/// The reason after "# override:" on `line`; empty when the line has no such mark.
std::string overrideReason(const std::string& line) {
  static constexpr std::string_view kMark = "# override:";
  const std::size_t at = line.find(kMark);
  if (at == std::string::npos) return {};
  const std::size_t start = line.find_first_not_of(' ', at + kMark.size());
  return start == std::string::npos ? std::string() : line.substr(start);
}

}  // namespace

Result<Loaded, ConfigError> loadFileInto(const std::string& path, const Section& schema, void* object) {
  return loadFile(path, schema, object, nullptr);
}

Result<Loaded, ConfigError> loadFileRecording(const std::string& path, const Section& schema, void* object,
                                              std::vector<Setting>& settings) {
  settings.clear();
  return loadFile(path, schema, object, &settings);
}

std::vector<std::string> overrideProblemsOf(const std::string& path, const Section& schema,
                                            const void* loaded, const void* defaults,
                                            const std::vector<Setting>& settings, bool overrides_only,
                                            const std::vector<std::string>& exempt) {
  std::vector<std::string> lines;
  if (auto text = readBoundedFile(path, kMaxConfigFileBytes)) {
    std::istringstream in(text.value());
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  const auto reasonAt = [&lines](int line) {
    return line >= 1 && static_cast<std::size_t>(line) <= lines.size()
               ? overrideReason(lines[static_cast<std::size_t>(line) - 1])
               : std::string();
  };
  std::vector<std::string> problems;
  std::map<int, bool> line_changes;  // line -> some key on it differs from its default
  for (const Setting& s : settings) {
    if (std::find(exempt.begin(), exempt.end(), s.key) != exempt.end()) continue;
    const KeyValue now = readKey(schema, loaded, s.key);
    const KeyValue code = readKey(schema, defaults, s.key);
    const bool differs = now.entry == nullptr || code.entry == nullptr || !(now.value == code.value);
    line_changes[s.line] = line_changes[s.line] || differs;
    const bool marked = !reasonAt(s.line).empty();
    const std::string where = path + ":" + std::to_string(s.line) + ": " + s.key + ": ";
    if (differs && !marked) {
      problems.push_back(where + scalarText(now.value) + " differs from the code default " +
                         scalarText(code.value) + " without '# override: <reason>' on its line");
    } else if (!differs && overrides_only && !marked) {
      problems.push_back(where + "restates the code default " + scalarText(code.value) +
                         " in a file of overrides only (remove it)");
    }
  }
  for (const auto& [line, changes] : line_changes) {
    if (!changes && !reasonAt(line).empty()) {
      problems.push_back(path + ":" + std::to_string(line) +
                         ": marked '# override:' but every key on the line has "
                         "its code default (remove the mark, or the line)");
    }
  }
  return problems;
}

namespace {

std::string scalarText(const Value& v) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, d);
      std::string s(buf, r.ptr);
      if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
      return s;
    }
    // A YAML double-quoted scalar: quote, backslash and control characters escaped, so
    // that what --print-config prints loads back (other bytes are taken as they are).
    std::string operator()(const std::string& s) const {
      std::string out = "\"";
      for (const char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
          out += '\\';
          out += c;
        } else if (u < 0x20 || u == 0x7F) {
          char esc[5];
          std::snprintf(esc, sizeof esc, "\\x%02X", u);
          out += esc;
        } else {
          out += c;
        }
      }
      return out + "\"";
    }
    std::string operator()(const std::vector<double>& v) const {
      std::string out = "[";
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + (*this)(v[i]);
      return out + "]";
    }
    std::string operator()(const std::vector<std::string>& v) const {
      std::string out = "[";
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + (*this)(v[i]);
      return out + "]";
    }
  };
  return std::visit(Visitor{}, v);
}

void dumpSection(const Section& schema, const void* object, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (const auto& e : schema.entries()) {
    if (e.kind == Kind::kSection) {
      out += pad + e.key + ":" + (e.help.empty() ? "" : "  # " + e.help) + "\n";
      dumpSection(*e.child, e.cmember(object), indent + 2, out);
    } else if (e.kind == Kind::kSectionList) {
      const std::size_t n = e.list_size(object);
      out += pad + e.key + ":" + (n == 0 ? " []" : "") + "\n";
      for (std::size_t i = 0; i < n; ++i) {
        std::string item;
        dumpSection(*e.child, e.list_item(object, i), 0, item);
        // Re-indent the element under a "- " marker.
        std::istringstream lines(item);
        std::string line;
        bool first = true;
        while (std::getline(lines, line)) {
          out += pad + (first ? "  - " : "    ") + line + "\n";
          first = false;
        }
      }
    } else {
      out += pad + e.key + ": " + scalarText(e.read(object)) + "  # " + e.allowed() + "\n";
    }
  }
}

void describeSection(const Section& schema, const void* defaults, const std::string& path, std::string& out) {
  for (const auto& e : schema.entries()) {
    const std::string key = path.empty() ? e.key : path + "." + e.key;
    if (e.kind == Kind::kSection) {
      describeSection(*e.child, defaults ? e.cmember(defaults) : nullptr, key, out);
    } else if (e.kind == Kind::kSectionList) {
      out += "| `" + key + "` | list | | " + e.allowed() + " | | " + e.help + " |\n";
      describeSection(*e.child, nullptr, key + "[]", out);
    } else {
      out += "| `" + key + "` | " + e.allowed() + " | " + (defaults ? scalarText(e.read(defaults)) : "") +
             " | " + e.help + " |\n";
    }
  }
}

}  // namespace

std::string dumpYaml(const Section& schema, const void* object) {
  std::string out;
  dumpSection(schema, object, 0, out);
  return out;
}

std::string describeMarkdown(const Section& schema, const void* defaults) {
  std::string out = "| key | allowed | default | meaning |\n|---|---|---|---|\n";
  describeSection(schema, defaults, "", out);
  return out;
}

}  // namespace snbv::config
