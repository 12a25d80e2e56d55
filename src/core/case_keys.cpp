#include "core/case_keys.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace riley::core {

bool NumberRule::accepts(double x) const {
  switch (kind) {
    case Kind::any:
      return true;
    case Kind::positive:
      return x > 0;
    case Kind::non_negative:
      return x >= 0;
    case Kind::range:
      return x >= min && x <= max;
  }
  return false;
}

std::string NumberRule::describe() const {
  switch (kind) {
    case Kind::any:
      return "a finite number";
    case Kind::positive:
      return "a positive number";
    case Kind::non_negative:
      return "a number >= 0";
    case Kind::range:
      return fmt::format("a number between {} and {}", min, max);
  }
  return "a number";
}

std::string_view key_type_name(KeyType type) {
  switch (type) {
    case KeyType::number:
      return "number";
    case KeyType::integer:
      return "integer";
    case KeyType::boolean:
      return "bool";
    case KeyType::string:
      return "string";
    case KeyType::choice:
      return "string";
    case KeyType::vector:
      return "vector";
    case KeyType::file:
      return "file";
    case KeyType::vector_list:
      return "list of vectors";
    case KeyType::number_list:
      return "list of numbers";
    case KeyType::integer_list:
      return "list of integers";
    case KeyType::table:
      return "table";
    case KeyType::number_or_string:
      return "number or string";
    case KeyType::vector_or_table:
      return "vector or table";
  }
  return "?";
}

std::string key_at(std::string_view pattern, std::size_t index) {
  const std::size_t at = pattern.find("[]");
  if (at == std::string_view::npos) {
    throw std::logic_error("key_at: no [] in the key " + std::string(pattern));
  }
  return fmt::format("{}[{}]{}", pattern.substr(0, at), index, pattern.substr(at + 2));
}

std::string key_at(std::string_view pattern, std::string_view name) {
  const std::size_t open = pattern.find('<');
  const std::size_t close = pattern.find('>', open);
  if (open == std::string_view::npos || close == std::string_view::npos) {
    throw std::logic_error("key_at: no <name> in the key " + std::string(pattern));
  }
  return fmt::format("{}{}{}", pattern.substr(0, open), name, pattern.substr(close + 1));
}

bool key_matches(std::string_view pattern, std::string_view key) {
  std::size_t p = 0, k = 0;
  while (p < pattern.size() && k < key.size()) {
    if (pattern[p] == '<') {
      // a user-chosen name: one segment (up to the next '.' or '[')
      p = pattern.find('>', p) + 1;
      while (k < key.size() && key[k] != '.' && key[k] != '[') ++k;
      continue;
    }
    if (pattern[p] == '[' && p + 1 < pattern.size() && pattern[p + 1] == ']') {
      // an index: [digits]
      if (key[k] != '[') return false;
      ++k;
      if (k >= key.size() || key[k] < '0' || key[k] > '9') return false;
      while (k < key.size() && key[k] >= '0' && key[k] <= '9') ++k;
      if (k >= key.size() || key[k] != ']') return false;
      ++k;
      p += 2;
      continue;
    }
    if (pattern[p] != key[k]) return false;
    ++p;
    ++k;
  }
  return p == pattern.size() && k == key.size();
}

namespace {

// Numbers in the reference as a TOML file writes them (shortest form).
std::string number_text(double x) {
  return fmt::format("{}", x);
}

std::string vector_text(const Vec3& v) {
  return fmt::format("[{}, {}, {}]", number_text(v.x()), number_text(v.y()), number_text(v.z()));
}

// The rule of a number key as the reference states it ("" for any finite number).
std::string rule_text(const NumberRule& rule) {
  switch (rule.kind) {
    case NumberRule::Kind::any:
      return "";
    case NumberRule::Kind::positive:
      return "> 0";
    case NumberRule::Kind::non_negative:
      return "≥ 0";
    case NumberRule::Kind::range:
      return fmt::format("{} to {}", number_text(rule.min), number_text(rule.max));
  }
  return "";
}

KeyBase base(std::string key, std::string unit, std::string doc, std::string default_text,
             bool is_value = false) {
  return {std::move(key), std::move(unit), std::move(doc), std::move(default_text), is_value};
}

}  // namespace

NumberKey::NumberKey(std::string k, double f, NumberRule r, std::string u, std::string d)
    : KeyBase(base(std::move(k), std::move(u), std::move(d), number_text(f), true)),
      fallback(f),
      rule(r) {}
NumberKey::NumberKey(std::string k, Required, NumberRule r, std::string u, std::string d)
    : KeyBase(base(std::move(k), std::move(u), std::move(d), "required")), rule(r) {}
NumberKey::NumberKey(std::string k, ComputedDefault f, NumberRule r, std::string u, std::string d)
    : KeyBase(base(std::move(k), std::move(u), std::move(d), std::move(f.text))), rule(r) {}
KeySpec NumberKey::spec() const {
  return {key, KeyType::number, unit, default_text, default_is_value, rule_text(rule), doc};
}

IntegerKey::IntegerKey(std::string k, long long f, long long lo, long long hi, std::string u,
                       std::string d)
    : KeyBase(base(std::move(k), std::move(u), std::move(d), fmt::format("{}", f), true)),
      fallback(f),
      min(lo),
      max(hi) {}
IntegerKey::IntegerKey(std::string k, ComputedDefault f, long long lo, long long hi, std::string u,
                       std::string d)
    : KeyBase(base(std::move(k), std::move(u), std::move(d), std::move(f.text))),
      min(lo),
      max(hi) {}
KeySpec IntegerKey::spec() const {
  return {key,          KeyType::integer, unit,
          default_text, default_is_value, fmt::format("{} to {}", min, max),
          doc};
}

FlagKey::FlagKey(std::string k, bool f, std::string d)
    : KeyBase(base(std::move(k), "", std::move(d), f ? "true" : "false", true)), fallback(f) {}
KeySpec FlagKey::spec() const {
  return {key, KeyType::boolean, unit, default_text, default_is_value, "", doc};
}

TextKey::TextKey(std::string k, std::string f, std::string d)
    : KeyBase(base(std::move(k), "", std::move(d), fmt::format("\"{}\"", f), true)),
      fallback(std::move(f)) {}
TextKey::TextKey(std::string k, Required, std::string d)
    : KeyBase(base(std::move(k), "", std::move(d), "required")) {}
TextKey::TextKey(std::string k, ComputedDefault f, std::string d)
    : KeyBase(base(std::move(k), "", std::move(d), std::move(f.text))) {}
KeySpec TextKey::spec() const {
  return {key, KeyType::string, unit, default_text, default_is_value, "", doc};
}

FileKey::FileKey(std::string k, std::string d, std::string p)
    : KeyBase(base(std::move(k), "", std::move(d), "required")), prefix(std::move(p)) {}
KeySpec FileKey::spec() const {
  return {key,          KeyType::file,    unit,
          default_text, default_is_value, prefix.empty() ? "" : fmt::format("\"{}PATH\"", prefix),
          doc};
}

ChoiceKey::ChoiceKey(std::string k, std::vector<std::string> n, std::string f, std::string d)
    : KeyBase(base(std::move(k), "", std::move(d), fmt::format("\"{}\"", f), true)),
      names(std::move(n)),
      fallback(std::move(f)) {}
ChoiceKey::ChoiceKey(std::string k, std::vector<std::string> n, Required, std::string d)
    : KeyBase(base(std::move(k), "", std::move(d), "required")), names(std::move(n)) {}
KeySpec ChoiceKey::spec() const {
  std::string rule;
  for (const std::string& n : names) rule += fmt::format("{}\"{}\"", rule.empty() ? "" : ", ", n);
  return {key, KeyType::choice, unit, default_text, default_is_value, rule, doc};
}

VectorKey::VectorKey(std::string k, const Vec3& f, NumberRule r, std::string u, std::string d)
    : KeyBase(base(std::move(k), std::move(u), std::move(d), vector_text(f), true)),
      fallback(f),
      rule(r) {}
VectorKey::VectorKey(std::string k, Required, NumberRule r, std::string u, std::string d)
    : KeyBase(base(std::move(k), std::move(u), std::move(d), "required")), rule(r) {}
VectorKey::VectorKey(std::string k, ComputedDefault f, NumberRule r, std::string u, std::string d)
    : KeyBase(base(std::move(k), std::move(u), std::move(d), std::move(f.text))), rule(r) {}
KeySpec VectorKey::spec() const {
  const std::string each = rule_text(rule);
  return {key,          KeyType::vector,  unit,
          default_text, default_is_value, each.empty() ? "" : "each " + each,
          doc};
}

VectorListKey::VectorListKey(std::string k, NumberRule r, std::string u, std::string d,
                             std::string dt)
    : KeyBase(base(std::move(k), std::move(u), std::move(d), std::move(dt))), rule(r) {}
KeySpec VectorListKey::spec() const {
  const std::string each = rule_text(rule);
  return {key,          KeyType::vector_list, unit,
          default_text, default_is_value,     each.empty() ? "" : "each " + each,
          doc};
}

NumberListKey::NumberListKey(std::string k, NumberRule r, std::string u, std::string d,
                             std::string dt)
    : KeyBase(base(std::move(k), std::move(u), std::move(d), std::move(dt))), rule(r) {}
KeySpec NumberListKey::spec() const {
  const std::string each = rule_text(rule);
  return {key,          KeyType::number_list, unit,
          default_text, default_is_value,     each.empty() ? "" : "each " + each,
          doc};
}

IntegerListKey::IntegerListKey(std::string k, long long lo, long long hi, std::string d,
                               std::string dt)
    : KeyBase(base(std::move(k), "", std::move(d), std::move(dt))), min(lo), max(hi) {}
KeySpec IntegerListKey::spec() const {
  return {key,          KeyType::integer_list, unit,
          default_text, default_is_value,      fmt::format("each {} to {}", min, max),
          doc};
}

OtherKey::OtherKey(std::string k, KeyType t, std::string u, std::string dt, std::string r,
                   std::string d)
    : KeyBase(base(std::move(k), std::move(u), std::move(d), std::move(dt))),
      type(t),
      rule(std::move(r)) {}
KeySpec OtherKey::spec() const {
  return {key, type, unit, default_text, default_is_value, rule, doc};
}

}  // namespace riley::core
