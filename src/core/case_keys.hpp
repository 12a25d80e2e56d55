#pragma once
// Declared case keys: each module declares the keys it reads once, with everything a user needs
// to know — the dotted key, its type, unit, default, the rule its values obey and a one-line doc.
// io::CaseFile reads a key through its declaration (c.get(key)), `riley keys` prints the
// declarations, docs/case-reference is generated from them and each run type refuses the keys it
// does not use. No TOML here: these are plain data, usable by every module.
//
//   inline const core::NumberKey history_window{
//       "forces.history.window", core::computed_default("10 quadrature steps"),
//       core::NumberRule::positive(), "s", "window length t_w (≥ one quadrature step)"};
//   const double t_w = c.get(history_window, 10 * quadrature_step);   // the computed default
//
// Keys inside an array of tables are declared with "[]" ("particles.release[].radius") and read
// at an element with key.at(index); keys of user-named tables with "<name>"
// ("fluid.boundaries.<name>.type") and key.at("inlet").
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec.hpp"

namespace riley::core {

// What a number read from a case file may be. NaN and infinities are always rejected.
struct NumberRule {
  enum class Kind { any, positive, non_negative, range };
  Kind kind = Kind::any;
  double min = 0, max = 0;  // for Kind::range: min <= x <= max

  static constexpr NumberRule any() { return {}; }
  static constexpr NumberRule positive() { return {Kind::positive}; }
  static constexpr NumberRule non_negative() { return {Kind::non_negative}; }
  static constexpr NumberRule between(double lo, double hi) { return {Kind::range, lo, hi}; }
  bool accepts(double x) const;
  std::string describe() const;  // e.g. "a positive number"
};

// The kind of value of a key, as the reference names it.
enum class KeyType {
  number,  // TOML integer or float
  integer,
  boolean,
  string,
  choice,       // a string, one of a list of names
  vector,       // [x, y, z]
  file,         // a string naming a file, relative to the case file
  vector_list,  // [[x, y, z], ...]
  number_list,
  integer_list,
  table,             // a table whose entries the doc describes
  number_or_string,  // a number, or an expression / a name
  vector_or_table,   // [x, y, z], or a table of component expressions
};
std::string_view key_type_name(KeyType type);  // "number", "list of vectors", ...

// The description of a declared key: what `riley keys` prints and the reference tables show.
struct KeySpec {
  std::string key;  // dotted, "[]" / "<name>" for elements of arrays / named tables
  KeyType type = KeyType::number;
  std::string unit;               // SI, "" for dimensionless or not a quantity
  std::string default_text;       // "0.3", "\"ppr\"", "required", "10 quadrature steps"
  bool default_is_value = false;  // a value of the key (0.3, "ppr"), not a description
  std::string rule;               // what values are allowed ("" when the type says it all)
  std::string doc;                // one line
};

// Defaults that are not a value of the key's type.
struct Required {};
inline constexpr Required required{};
struct ComputedDefault {
  std::string text;  // what the default is, e.g. "10 quadrature steps"
};
inline ComputedDefault computed_default(std::string text) {
  return {std::move(text)};
}

// The key with its first "[]" placeholder replaced by "[index]", or its first "<…>" by `name`.
std::string key_at(std::string_view pattern, std::size_t index);
std::string key_at(std::string_view pattern, std::string_view name);

// What every typed key has.
struct KeyBase {
  std::string key;
  std::string unit;
  std::string doc;
  std::string default_text;  // set by the typed key's constructor
  bool default_is_value = false;
};

template <class Key>
Key located(const Key& k, std::string concrete) {
  Key copy = k;
  copy.key = std::move(concrete);
  return copy;
}

struct NumberKey : KeyBase {
  std::optional<double> fallback;  // nullopt: required or computed by the reader
  NumberRule rule;
  NumberKey(std::string key, double fallback, NumberRule rule, std::string unit, std::string doc);
  NumberKey(std::string key, Required, NumberRule rule, std::string unit, std::string doc);
  NumberKey(std::string key, ComputedDefault fallback, NumberRule rule, std::string unit,
            std::string doc);
  NumberKey at(std::size_t index) const { return located(*this, key_at(key, index)); }
  NumberKey at(std::string_view name) const { return located(*this, key_at(key, name)); }
  KeySpec spec() const;
};

struct IntegerKey : KeyBase {
  std::optional<long long> fallback;
  long long min, max;
  IntegerKey(std::string key, long long fallback, long long min, long long max, std::string unit,
             std::string doc);
  IntegerKey(std::string key, ComputedDefault fallback, long long min, long long max,
             std::string unit, std::string doc);
  IntegerKey at(std::size_t index) const { return located(*this, key_at(key, index)); }
  KeySpec spec() const;
};

struct FlagKey : KeyBase {
  bool fallback;
  FlagKey(std::string key, bool fallback, std::string doc);
  FlagKey at(std::size_t index) const { return located(*this, key_at(key, index)); }
  KeySpec spec() const;
};

struct TextKey : KeyBase {
  std::optional<std::string> fallback;  // nullopt: required or computed
  TextKey(std::string key, std::string fallback, std::string doc);
  TextKey(std::string key, Required, std::string doc);
  TextKey(std::string key, ComputedDefault fallback, std::string doc);
  TextKey at(std::size_t index) const { return located(*this, key_at(key, index)); }
  TextKey at(std::string_view name) const { return located(*this, key_at(key, name)); }
  KeySpec spec() const;
};

// A file name (relative to the case file), after an optional prefix ("file:").
struct FileKey : KeyBase {
  std::string prefix;
  bool is_required = true;
  FileKey(std::string key, std::string doc, std::string prefix = "");
  FileKey at(std::size_t index) const { return located(*this, key_at(key, index)); }
  KeySpec spec() const;
};

// One of a list of names (a NamedChoices or a registry's names).
struct ChoiceKey : KeyBase {
  std::vector<std::string> names;
  std::optional<std::string> fallback;  // nullopt: required
  ChoiceKey(std::string key, std::vector<std::string> names, std::string fallback, std::string doc);
  ChoiceKey(std::string key, std::vector<std::string> names, Required, std::string doc);
  ChoiceKey at(std::size_t index) const { return located(*this, key_at(key, index)); }
  ChoiceKey at(std::string_view name) const { return located(*this, key_at(key, name)); }
  KeySpec spec() const;
};

struct VectorKey : KeyBase {
  std::optional<Vec3> fallback;  // nullopt: required or computed
  NumberRule rule;
  VectorKey(std::string key, const Vec3& fallback, NumberRule rule, std::string unit,
            std::string doc);
  VectorKey(std::string key, Required, NumberRule rule, std::string unit, std::string doc);
  VectorKey(std::string key, ComputedDefault fallback, NumberRule rule, std::string unit,
            std::string doc);
  VectorKey at(std::size_t index) const { return located(*this, key_at(key, index)); }
  VectorKey at(std::string_view name) const { return located(*this, key_at(key, name)); }
  KeySpec spec() const;
};

// Lists: [[x, y, z], ...], [numbers], [integers] (required when read unless the reader checks).
struct VectorListKey : KeyBase {
  NumberRule rule;
  VectorListKey(std::string key, NumberRule rule, std::string unit, std::string doc,
                std::string default_text = "required");
  VectorListKey at(std::size_t index) const { return located(*this, key_at(key, index)); }
  KeySpec spec() const;
};
struct NumberListKey : KeyBase {
  NumberRule rule;
  NumberListKey(std::string key, NumberRule rule, std::string unit, std::string doc,
                std::string default_text = "required");
  NumberListKey at(std::size_t index) const { return located(*this, key_at(key, index)); }
  KeySpec spec() const;
};
struct IntegerListKey : KeyBase {
  long long min, max;
  IntegerListKey(std::string key, long long min, long long max, std::string doc,
                 std::string default_text = "required");
  IntegerListKey at(std::size_t index) const { return located(*this, key_at(key, index)); }
  KeySpec spec() const;
};

// A key whose value takes another form than the ones above (a table of expressions, a number or
// a string): declared for the reference, read by its module with the accessors of its forms.
struct OtherKey : KeyBase {
  KeyType type;
  std::string rule;
  OtherKey(std::string key, KeyType type, std::string unit, std::string default_text,
           std::string rule, std::string doc);
  OtherKey at(std::size_t index) const { return located(*this, key_at(key, index)); }
  OtherKey at(std::string_view name) const { return located(*this, key_at(key, name)); }
  KeySpec spec() const;
};

// The keys of one part of a case, as one table of the reference and of `riley keys`.
struct KeyGroup {
  std::string name;   // an identifier ("forces", "dem_records"): docs markers, --format json
  std::string title;  // the heading, e.g. "[forces]: the Maxey–Riley forces"
  std::vector<KeySpec> keys;
};

// Whether a concrete key ("particles.release[2].radius", "fluid.boundaries.lid.type") is the
// declared pattern ("particles.release[].radius", "fluid.boundaries.<name>.type").
bool key_matches(std::string_view pattern, std::string_view key);

// The names of a NamedChoices or of a registry, for a ChoiceKey.
template <class Names>
std::vector<std::string> names_of(const Names& names) {
  return std::vector<std::string>(names.begin(), names.end());
}

}  // namespace riley::core
