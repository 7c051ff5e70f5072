#pragma once
/// One declaration per config key. A module's `config.hpp` writes each config section as
/// a table with one row per key: name, type, default, allowed values (range, unit, items,
/// words) and meaning. The struct's members and defaults come from the table here; the
/// schema (loading, validation, `--print-config`, `--describe-config`) comes from the same
/// table in the module's `config_schema.cpp` (SNBV_CONFIG_ENTRIES in schema.hpp). Nothing
/// about a key is written anywhere else.
///
///   // config.hpp (each row ends with a backslash, left out here)
///   #define SNBV_MAPPING_KEYS(KEY, CHOICE, SECTION)
///     KEY(double, voxel_size_m, 0.10, .range(0.01, 1.0).unit("m"), "Edge length of one voxel")
///     CHOICE(Mode, mode, Mode::kFast, ({{"fast", Mode::kFast}, {"exact", Mode::kExact}}),
///            "How to integrate")
///     SECTION(CameraConfig, camera, {}, cameraSchema())
///   struct MappingConfig { SNBV_CONFIG_MEMBERS(SNBV_MAPPING_KEYS) };
///
///   // config_schema.cpp
///   config::TypedSection<MappingConfig> s("mapping", "Occupancy and labelled TSDF maps");
///   SNBV_CONFIG_ENTRIES(s, SNBV_MAPPING_KEYS);
///
/// The rows:
///   KEY(type, name, default, allowed, meaning)      bool, integer, float, string, array, list;
///       `allowed` is a chain of config::Entry refinements (.range(lo, hi), .unit("m"),
///       .items(lo, hi), .oneOf({...})), empty for none.
///   CHOICE(type, name, default, words, meaning)     an enum spelled as one of `words`,
///       a parenthesised list of {"word", Enum::kValue} pairs.
///   SECTION(type, name, default, schema)            a nested struct with its own table;
///       `schema` is the expression giving its TypedSection (the section's meaning is there).
/// Defaults and types that hold a comma go in parentheses (`(Doubles<3>{0.1, 0.0, 0.0})`).
/// A row's `allowed` and `schema` are evaluated in config_schema.cpp, so they may name what
/// only that file knows (e.g. the list of COCO class names).
///
/// No includes beyond <array>: config.hpp files stay plain data.

#include <array>
#include <cstddef>

namespace snbv::config {
/// A fixed-length list of numbers in a table row (no comma in the type).
template <std::size_t N>
using Doubles = std::array<double, N>;
}  // namespace snbv::config

#define SNBV_CONFIG_MEMBER_ROW_(type, name, init, ...) type name = init;

/// The members of a config struct, with their defaults, from its key table.
#define SNBV_CONFIG_MEMBERS(TABLE) \
  TABLE(SNBV_CONFIG_MEMBER_ROW_, SNBV_CONFIG_MEMBER_ROW_, SNBV_CONFIG_MEMBER_ROW_)
