#pragma once
/// Config schema: a description of every key of a config file (type, unit, allowed
/// range, meaning) bound to the members of a plain `Config` struct whose defaults live in
/// code. Describing a struct needs no YAML: only the loader (loader.hpp / loader.cpp)
/// reads files, so algorithms include their `Config` struct and nothing else.
///
///   struct MappingConfig { double voxel_size_m = 0.10; int block_voxels = 8; };
///   const TypedSection<MappingConfig>& mappingSchema() {
///     static const auto schema = [] {
///       TypedSection<MappingConfig> s("mapping", "Occupancy and labelled TSDF maps");
///       s.add("voxel_size_m", &MappingConfig::voxel_size_m).unit("m").range(0.01, 1.0)
///           .doc("Edge length of one voxel");
///       return s;
///     }();
///     return schema;
///   }
///
/// Built once at start-up; not for hot paths (it uses std::function and std::string).

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace snbv::config {

enum class Kind : std::uint8_t {
  kBool,
  kInt,
  kFloat,
  kString,       ///< free text (length-bounded), or one of `choices` when those are given
  kFloatArray,   ///< a YAML sequence of numbers, between min_items and max_items long
  kStringList,   ///< a YAML sequence of strings (each one of `choices` when given)
  kSection,      ///< a nested map described by `child`
  kSectionList,  ///< a YAML sequence of maps, each described by `child`
};

/// A parsed, validated leaf value on its way into (or out of) a struct member.
using Value =
    std::variant<bool, std::int64_t, double, std::string, std::vector<double>, std::vector<std::string>>;

class Section;

struct Entry {
  std::string key;
  Kind kind = Kind::kFloat;
  std::string units;  ///< SI unit of the value ("m", "m/s", "rad/s", "s", "Hz"); empty if none
  double min = -std::numeric_limits<double>::infinity();  ///< numbers: inclusive range
  double max = std::numeric_limits<double>::infinity();
  std::size_t min_items = 0;  ///< arrays and lists: allowed length
  std::size_t max_items = std::numeric_limits<std::size_t>::max();
  std::vector<std::string> choices;  ///< strings: the allowed words (empty: any)
  std::string help;                  ///< what the key means, in the paper's symbols where it has one
  const Section* child = nullptr;    ///< kSection / kSectionList

  // Access to the bound member of the object the owning section describes.
  std::function<void(void* object, const Value& value)> assign;
  std::function<Value(const void* object)> read;
  std::function<void*(void* object)> member;  ///< kSection: the nested struct
  std::function<const void*(const void* object)> cmember;
  std::function<void*(void* object, std::size_t n)> resize_list;  ///< kSectionList: n elements, returns data
  std::function<std::size_t(const void* object)> list_size;
  std::function<const void*(const void* object, std::size_t i)> list_item;
  std::size_t item_stride = 0;

  // Chainable refinements.
  Entry& unit(std::string u) {
    units = std::move(u);
    return *this;
  }
  Entry& range(double lo, double hi) {
    min = lo;
    max = hi;
    return *this;
  }
  Entry& items(std::size_t lo, std::size_t hi) {
    min_items = lo;
    max_items = hi;
    return *this;
  }
  Entry& oneOf(std::vector<std::string> words) {
    choices = std::move(words);
    return *this;
  }
  Entry& doc(std::string text) {
    help = std::move(text);
    return *this;
  }

  /// Plain-words description of what this entry accepts, used in every error message,
  /// e.g. "a number in [0.01, 1] m".
  [[nodiscard]] std::string allowed() const;
};

/// An untyped description of one YAML map. Entries keep their declaration order.
class Section {
 public:
  Section(std::string name, std::string doc) : name_(std::move(name)), doc_(std::move(doc)) {}

  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] const std::string& doc() const noexcept { return doc_; }
  [[nodiscard]] const std::vector<Entry>& entries() const noexcept { return entries_; }
  [[nodiscard]] const Entry* find(std::string_view key) const noexcept;
  /// "a, b, c" — the keys this section accepts.
  [[nodiscard]] std::string keyList() const;

  /// A rule across keys, run after the section's keys are read: returns an empty string
  /// when the object is valid, else the problem; `key` names the key the message points at.
  struct Check {
    std::string key;
    std::string rule;  ///< what is allowed, in words
    std::function<std::string(const void* object)> test;
  };
  [[nodiscard]] const std::vector<Check>& checks() const noexcept { return checks_; }

 protected:
  Entry& push(Entry e);
  void pushCheck(Check c) { checks_.push_back(std::move(c)); }

 private:
  std::string name_;
  std::string doc_;
  std::vector<Entry> entries_;
  std::vector<Check> checks_;
};

/// The value of leaf key `dotted` ("rrt.seed") of `object` described by `schema`; nullptr
/// entry when there is no such leaf (or it lies inside a list of sections).
struct KeyValue {
  const Entry* entry = nullptr;
  Value value;
};
[[nodiscard]] KeyValue readKey(const Section& schema, const void* object, std::string_view dotted);

namespace detail {
template <typename M>
struct IsStdArray : std::false_type {};
template <typename U, std::size_t N>
struct IsStdArray<std::array<U, N>> : std::true_type {};
}  // namespace detail

/// A Section bound to struct T: add() picks the kind from the member's type.
template <typename T>
class TypedSection : public Section {
 public:
  using Struct = T;  ///< the struct this section describes
  using Section::Section;

  /// A rule across keys (see Section::Check). `test` returns "" when `object` is valid.
  void addCheck(std::string key, std::string rule, std::function<std::string(const T&)> test) {
    pushCheck({std::move(key), std::move(rule),
               [t = std::move(test)](const void* o) { return t(*static_cast<const T*>(o)); }});
  }

  /// bool, integer, floating-point, std::string, std::array<float|double, N>,
  /// std::vector<double> and std::vector<std::string> members.
  template <typename M>
  Entry& add(std::string key, M T::*field) {
    Entry e;
    e.key = std::move(key);
    if constexpr (std::is_same_v<M, bool>) {
      e.kind = Kind::kBool;
      e.assign = [field](void* o, const Value& v) { static_cast<T*>(o)->*field = std::get<bool>(v); };
      e.read = [field](const void* o) { return Value(static_cast<const T*>(o)->*field); };
    } else if constexpr (std::is_integral_v<M>) {
      e.kind = Kind::kInt;
      e.min = static_cast<double>(std::numeric_limits<M>::lowest());
      e.max = static_cast<double>(std::numeric_limits<M>::max());
      e.assign = [field](void* o, const Value& v) {
        static_cast<T*>(o)->*field = static_cast<M>(std::get<std::int64_t>(v));
      };
      e.read = [field](const void* o) {
        return Value(static_cast<std::int64_t>(static_cast<const T*>(o)->*field));
      };
    } else if constexpr (std::is_floating_point_v<M>) {
      e.kind = Kind::kFloat;
      e.assign = [field](void* o, const Value& v) {
        static_cast<T*>(o)->*field = static_cast<M>(std::get<double>(v));
      };
      e.read = [field](const void* o) {
        return Value(static_cast<double>(static_cast<const T*>(o)->*field));
      };
    } else if constexpr (std::is_same_v<M, std::string>) {
      e.kind = Kind::kString;
      e.min_items = 0;
      e.max_items = 256;
      e.assign = [field](void* o, const Value& v) { static_cast<T*>(o)->*field = std::get<std::string>(v); };
      e.read = [field](const void* o) { return Value(static_cast<const T*>(o)->*field); };
    } else if constexpr (detail::IsStdArray<M>::value) {
      static_assert(std::is_floating_point_v<typename M::value_type>, "arrays of numbers only");
      constexpr std::size_t n = std::tuple_size_v<M>;
      e.kind = Kind::kFloatArray;
      e.min_items = n;
      e.max_items = n;
      e.assign = [field](void* o, const Value& v) {
        const auto& src = std::get<std::vector<double>>(v);
        auto& dst = static_cast<T*>(o)->*field;
        for (std::size_t i = 0; i < n; ++i) dst[i] = static_cast<typename M::value_type>(src[i]);
      };
      e.read = [field](const void* o) {
        const auto& src = static_cast<const T*>(o)->*field;
        return Value(std::vector<double>(src.begin(), src.end()));
      };
    } else if constexpr (std::is_same_v<M, std::vector<double>>) {
      e.kind = Kind::kFloatArray;
      e.assign = [field](void* o, const Value& v) {
        static_cast<T*>(o)->*field = std::get<std::vector<double>>(v);
      };
      e.read = [field](const void* o) { return Value(static_cast<const T*>(o)->*field); };
    } else if constexpr (std::is_same_v<M, std::vector<std::string>>) {
      e.kind = Kind::kStringList;
      e.assign = [field](void* o, const Value& v) {
        static_cast<T*>(o)->*field = std::get<std::vector<std::string>>(v);
      };
      e.read = [field](const void* o) { return Value(static_cast<const T*>(o)->*field); };
    } else {
      static_assert(sizeof(M) == 0, "unsupported member type for a config key");
    }
    return push(std::move(e));
  }

  /// An enum member spelled in YAML as one of the given words.
  template <typename E>
  Entry& addChoice(std::string key, E T::*field, std::vector<std::pair<std::string, E>> words) {
    static_assert(std::is_enum_v<E>);
    Entry e;
    e.key = std::move(key);
    e.kind = Kind::kString;
    for (const auto& w : words) e.choices.push_back(w.first);
    e.assign = [field, words](void* o, const Value& v) {
      for (const auto& w : words) {
        if (w.first == std::get<std::string>(v)) static_cast<T*>(o)->*field = w.second;
      }
    };
    e.read = [field, words](const void* o) {
      for (const auto& w : words) {
        if (w.second == static_cast<const T*>(o)->*field) return Value(w.first);
      }
      return Value(std::string("?"));
    };
    return push(std::move(e));
  }

  /// A nested map bound to a struct member described by `schema` (a member of T or of a
  /// base of T).
  template <typename U, typename B>
  requires std::is_base_of_v<B, T> Entry& addSection(std::string key, U B::*field,
                                                     const TypedSection<U>& schema) {
    Entry e;
    e.key = std::move(key);
    e.kind = Kind::kSection;
    e.child = &schema;
    e.help = schema.doc();
    e.member = [field](void* o) -> void* { return &(static_cast<T*>(o)->*field); };
    e.cmember = [field](const void* o) -> const void* { return &(static_cast<const T*>(o)->*field); };
    return push(std::move(e));
  }

  /// A sequence of maps bound to a std::vector<U> member, each element described by `schema`.
  template <typename U>
  Entry& addSectionList(std::string key, std::vector<U> T::*field, const TypedSection<U>& schema) {
    Entry e;
    e.key = std::move(key);
    e.kind = Kind::kSectionList;
    e.child = &schema;
    e.help = schema.doc();
    e.resize_list = [field](void* o, std::size_t n) -> void* {
      auto& list = static_cast<T*>(o)->*field;
      list.assign(n, U{});
      return list.data();
    };
    e.list_size = [field](const void* o) { return (static_cast<const T*>(o)->*field).size(); };
    e.list_item = [field](const void* o, std::size_t i) -> const void* {
      return &(static_cast<const T*>(o)->*field)[i];
    };
    e.item_stride = sizeof(U);
    return push(std::move(e));
  }
};

}  // namespace snbv::config

// The schema entries of a key table (keys.hpp), in its order, added to TypedSection `s`.
#define SNBV_CONFIG_ENTRY_KEY_(type, name, init, allowed, meaning) \
  snbv_section_.add(#name, &SnbvStruct_::name) allowed.doc(meaning);
#define SNBV_CONFIG_ENTRY_CHOICE_(type, name, init, words, meaning)                                   \
  snbv_section_.addChoice(#name, &SnbvStruct_::name, std::vector<std::pair<std::string, type>> words) \
      .doc(meaning);
#define SNBV_CONFIG_ENTRY_SECTION_(type, name, init, schema) \
  snbv_section_.addSection(#name, &SnbvStruct_::name, schema);
#define SNBV_CONFIG_ENTRIES(s, TABLE)                                                      \
  do {                                                                                     \
    auto& snbv_section_ = (s);                                                             \
    using SnbvStruct_ = typename std::remove_reference_t<decltype(snbv_section_)>::Struct; \
    TABLE(SNBV_CONFIG_ENTRY_KEY_, SNBV_CONFIG_ENTRY_CHOICE_, SNBV_CONFIG_ENTRY_SECTION_)   \
  } while (false)

// A schema function `fn()` for struct `T` from its key table, for a section with no rules
// across its keys: built once, on first use.
#define SNBV_CONFIG_SCHEMA(fn, T, TABLE, name, doc) \
  const ::snbv::config::TypedSection<T>& fn() {     \
    static const auto schema = [] {                 \
      ::snbv::config::TypedSection<T> s(name, doc); \
      SNBV_CONFIG_ENTRIES(s, TABLE);                \
      return s;                                     \
    }();                                            \
    return schema;                                  \
  }
