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

/// The effective configuration as YAML (every key, defaults included, with units and
/// ranges as comments); what `--print-config` shows.
[[nodiscard]] std::string dumpYaml(const Section& schema, const void* object);

/// A reference of every key: type, unit, range, default, meaning (Markdown table rows).
[[nodiscard]] std::string describeMarkdown(const Section& schema, const void* defaults);

}  // namespace snbv::config
