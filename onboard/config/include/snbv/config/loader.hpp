#pragma once
/// Loads YAML config files into plain structs described by a schema (schema.hpp).
///
/// Strict: an unknown key, a wrong type, a value out of range, a duplicate key, a syntax
/// error or a missing file is an error, reported as one line that names the file, the
/// line, the key and what is allowed, e.g.
///   config/onboard.yaml:12: mapping.voxel_size_m: 5 is out of range; allowed: a number in [0.01, 1] m
/// Keys that are absent keep the struct's defaults. Start-up only: allocates freely.
/// This header includes no YAML; only loader.cpp does.

#include <string>
#include <string_view>
#include <vector>

#include "snbv/common/status.hpp"
#include "snbv/config/schema.hpp"

namespace snbv::config {

enum class ErrorKind : std::uint8_t {
  kMissingFile,
  kBadFile,  ///< not a regular file (FIFO, device, directory) or above kMaxConfigFileBytes
  kEmpty,    ///< a file with no settings at all (empty, or only comments)
  kSyntax,
  kUnknownKey,
  kDuplicateKey,
  kWrongType,
  kOutOfRange,
};

struct ConfigError {
  ErrorKind kind = ErrorKind::kSyntax;
  std::string file;
  int line = 0;         ///< 1-based; 0 when the error has no line (missing file)
  std::string key;      ///< dotted path, e.g. "planning.rrt.max_nodes"; empty if none
  std::string problem;  ///< what is wrong
  std::string allowed;  ///< what would be accepted
  /// The one-line message: "<file>:<line>: <key>: <problem>; allowed: <allowed>".
  [[nodiscard]] std::string message() const;
};

struct Loaded {};  ///< success marker; the values went into the caller's struct

/// Reads `path` into `*object`, which must be of the struct type `schema` describes.
/// Refused before parsing: anything but a regular file, and files above
/// kMaxConfigFileBytes (common/bounded_file.hpp); after parsing: a file with no settings.
[[nodiscard]] Result<Loaded, ConfigError> loadFileInto(const std::string& path, const Section& schema,
                                                       void* object);
/// Same, from text in memory; `name` stands for the file name in messages. Empty text is
/// no error here (command-line overrides may be empty).
[[nodiscard]] Result<Loaded, ConfigError> loadTextInto(std::string_view text, const std::string& name,
                                                       const Section& schema, void* object);

/// Typed front ends: defaults from T{}, then the file's values on top.
template <typename T>
[[nodiscard]] Result<T, ConfigError> loadFile(const std::string& path, const TypedSection<T>& schema) {
  T object{};
  auto r = loadFileInto(path, schema, &object);
  if (!r) return Err{std::move(r).error()};
  return object;
}
template <typename T>
[[nodiscard]] Result<T, ConfigError> loadText(std::string_view text, const std::string& name,
                                              const TypedSection<T>& schema) {
  T object{};
  auto r = loadTextInto(text, name, schema, &object);
  if (!r) return Err{std::move(r).error()};
  return object;
}

/// One value a config file sets: its dotted key ("rrt.seed") and the 1-based line of the key.
struct Setting {
  std::string key;
  int line = 0;
};

/// loadFileInto that also lists the leaf values the file sets, in file order.
[[nodiscard]] Result<Loaded, ConfigError> loadFileRecording(const std::string& path, const Section& schema,
                                                            void* object, std::vector<Setting>& settings);

/// The problems of `settings` (read from `path` into `loaded`) against `defaults`; see
/// overrideProblems below, which calls it.
[[nodiscard]] std::vector<std::string> overrideProblemsOf(const std::string& path, const Section& schema,
                                                          const void* loaded, const void* defaults,
                                                          const std::vector<Setting>& settings,
                                                          bool overrides_only,
                                                          const std::vector<std::string>& exempt);

/// A shipped config file's values against the code defaults. A key whose value differs
/// from its default must say so on its line with a comment `# override: <reason>`; a line
/// so marked must change at least one default there (a stale mark is as wrong as a silent
/// override). `overrides_only`: the file holds nothing but overrides, as the planner files
/// do. Keys in `exempt` are not checked (a planner file's `kind` names the file's planner). Returns one
/// message per problem, each naming file, line and key; empty when the file and the code agree. A file that
/// does not load is one problem. For tests and tools; allocates freely.
template <typename T>
[[nodiscard]] std::vector<std::string> overrideProblems(const std::string& path,
                                                        const TypedSection<T>& schema, const T& defaults,
                                                        bool overrides_only,
                                                        const std::vector<std::string>& exempt = {}) {
  T loaded = defaults;
  std::vector<Setting> settings;
  if (auto r = loadFileRecording(path, schema, &loaded, settings); !r) return {r.error().message()};
  return overrideProblemsOf(path, schema, &loaded, &defaults, settings, overrides_only, exempt);
}

/// The effective configuration as YAML (every key, defaults included, with units and
/// ranges as comments); what `--print-config` shows.
[[nodiscard]] std::string dumpYaml(const Section& schema, const void* object);

/// A reference of every key: type, unit, range, default, meaning (Markdown table rows).
[[nodiscard]] std::string describeMarkdown(const Section& schema, const void* defaults);

}  // namespace snbv::config
