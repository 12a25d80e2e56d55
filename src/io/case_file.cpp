#include "io/case_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace riley::io {

using core::InputError;

struct CaseFile::Impl {
  toml::table root;
  toml::table resolved;
};

// ---------------------------------------------------------------------------------------------
// Key paths: "a.b[2].c" -> {a}, {b, 2}, {c}
namespace {

struct Segment {
  std::string name;
  std::optional<std::size_t> index;
};

std::vector<Segment> split_key(std::string_view key) {
  std::vector<Segment> segments;
  std::size_t start = 0;
  while (start <= key.size()) {
    std::size_t dot = key.find('.', start);
    if (dot == std::string_view::npos) dot = key.size();
    std::string_view part = key.substr(start, dot - start);
    Segment s;
    const std::size_t bracket = part.find('[');
    if (bracket != std::string_view::npos && part.back() == ']') {
      s.name = std::string(part.substr(0, bracket));
      const std::string digits(part.substr(bracket + 1, part.size() - bracket - 2));
      s.index = static_cast<std::size_t>(std::stoul(digits));
    } else {
      s.name = std::string(part);
    }
    segments.push_back(std::move(s));
    start = dot + 1;
  }
  return segments;
}

std::string parent_of(std::string_view key) {
  const std::size_t dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string() : std::string(key.substr(0, dot));
}

std::string leaf_of(std::string_view key) {
  const std::size_t dot = key.rfind('.');
  return std::string(dot == std::string_view::npos ? key : key.substr(dot + 1));
}

const toml::node* find_node(const toml::table& root, std::string_view key) {
  const toml::node* node = &root;
  for (const Segment& s : split_key(key)) {
    const toml::table* table = node->as_table();
    if (!table) return nullptr;
    node = table->get(s.name);
    if (!node) return nullptr;
    if (s.index) {
      const toml::array* array = node->as_array();
      if (!array || *s.index >= array->size()) return nullptr;
      node = array->get(*s.index);
    }
  }
  return node;
}

// Returns the table that will hold the last segment, creating tables (and array-of-table
// elements) along the way. Returns nullptr if an existing non-table value is in the way.
toml::table* make_parent(toml::table& root, const std::vector<Segment>& segments) {
  toml::table* table = &root;
  for (std::size_t i = 0; i + 1 < segments.size(); ++i) {
    const Segment& s = segments[i];
    toml::node* node = table->get(s.name);
    if (s.index) {
      if (!node) node = &table->insert_or_assign(s.name, toml::array{}).first->second;
      toml::array* array = node->as_array();
      if (!array) return nullptr;
      while (array->size() <= *s.index) array->push_back(toml::table{});
      table = array->get(*s.index)->as_table();
    } else {
      if (!node) node = &table->insert_or_assign(s.name, toml::table{}).first->second;
      table = node->as_table();
    }
    if (!table) return nullptr;
  }
  return table;
}

template <typename Value>
void set_path(toml::table& root, std::string_view key, Value&& value) {
  const std::vector<Segment> segments = split_key(key);
  toml::table* parent = make_parent(root, segments);
  if (!parent) return;
  const Segment& last = segments.back();
  if (last.index) {
    toml::node* node = parent->get(last.name);
    if (!node) node = &parent->insert_or_assign(last.name, toml::array{}).first->second;
    if (toml::array* array = node->as_array()) {
      while (array->size() <= *last.index) array->push_back(toml::table{});
      array->replace(array->begin() + static_cast<std::ptrdiff_t>(*last.index),
                     std::forward<Value>(value));
    }
  } else {
    parent->insert_or_assign(last.name, std::forward<Value>(value));
  }
}

std::string show(const toml::node& node) {
  if (const auto* i = node.as_integer()) return fmt::format("{}", i->get());
  if (const auto* x = node.as_floating_point()) return fmt::format("{}", x->get());
  if (const auto* s = node.as_string()) return fmt::format("\"{}\"", s->get());
  std::ostringstream out;
  node.visit([&](const auto& n) { out << n; });
  return out.str();
}

std::string place(const std::string& source, const toml::node& node) {
  const auto& begin = node.source().begin;
  if (begin.line == 0) return source;
  return fmt::format("{}:{}:{}", source, begin.line, begin.column);
}

std::string with_unit(std::string_view what, std::string_view unit) {
  if (unit.empty()) return std::string(what);
  return fmt::format("{} (in {})", what, unit);
}

// The closest candidate within a small edit distance, or "".
std::string closest(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string& candidate : candidates) {
    const std::size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  const std::size_t allowed = std::max<std::size_t>(2, word.size() / 3);
  return best_distance <= allowed ? best : std::string();
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// ---------------------------------------------------------------------------------------------
// ---------------------------------------------------------------------------------------------
CaseFile::CaseFile() : impl_(std::make_unique<Impl>()) {}
CaseFile::CaseFile(CaseFile&&) noexcept = default;
CaseFile& CaseFile::operator=(CaseFile&&) noexcept = default;
CaseFile::~CaseFile() = default;

CaseFile CaseFile::load(const std::filesystem::path& file, std::span<const std::string> overrides) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(file.string(),
                     fmt::format("cannot read the case file: {}", std::strerror(errno)));
  }
  std::ostringstream text;
  text << in.rdbuf();
  CaseFile c = parse(text.str(), file.string(), overrides);
  c.directory_ = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  return c;
}

CaseFile CaseFile::parse(std::string_view text, std::string source_name,
                         std::span<const std::string> overrides) {
  CaseFile c;
  c.source_name_ = std::move(source_name);
  c.directory_ = ".";
  try {
    c.impl_->root = toml::parse(text, c.source_name_);
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    throw InputError(fmt::format("{}:{}:{}", c.source_name_, begin.line, begin.column),
                     fmt::format("not valid TOML: {}", e.description()));
  }

  for (const std::string& assignment : overrides) {
    const std::string option = "--set " + assignment;
    const std::size_t equal = assignment.find('=');
    if (equal == std::string::npos || equal == 0) {
      throw InputError(option, "expected --set key=value, e.g. --set time.step=0.005");
    }
    const std::string key = assignment.substr(0, equal);
    const std::string value_text = assignment.substr(equal + 1);
    toml::table parsed;
    try {
      parsed = toml::parse("value = " + value_text);
    } catch (const toml::parse_error&) {
      // Not TOML: a bare word is a string (--set forces.drag=stokes).
      parsed.insert_or_assign("value", value_text);
    }
    const std::vector<Segment> segments = split_key(key);
    toml::table* parent = make_parent(c.impl_->root, segments);
    if (!parent) {
      throw InputError(option, fmt::format("cannot set '{}': a part of it is not a table", key));
    }
    const toml::node* value = parsed.get("value");
    if (segments.back().index) {
      const toml::array* array = parent->get(segments.back().name)
                                     ? parent->get(segments.back().name)->as_array()
                                     : nullptr;
      if (!array || *segments.back().index >= array->size()) {
        throw InputError(option, fmt::format("cannot set '{}': no such array element", key));
      }
    }
    value->visit([&](const auto& v) { set_path(c.impl_->root, key, v); });
    c.overrides_[key] = option;
  }
  return c;
}

// ---------------------------------------------------------------------------------------------
bool CaseFile::has(std::string_view key) const {
  return find_node(impl_->root, key) != nullptr;
}

ValueKind CaseFile::kind(std::string_view key) const {
  const toml::node* node = find_node(impl_->root, key);
  if (!node) return ValueKind::missing;
  if (node->is_number()) return ValueKind::number;
  if (node->is_boolean()) return ValueKind::boolean;
  if (node->is_string()) return ValueKind::text;
  if (node->is_array_of_tables()) return ValueKind::array_of_tables;
  if (node->is_array()) return ValueKind::array;
  if (node->is_table()) return ValueKind::table;
  return ValueKind::other;
}

// The place of the key itself (not of its value), for "unknown key" messages.
std::string CaseFile::where_key(std::string_view key) const {
  const std::string parent = parent_of(key);
  const toml::node* table_node = parent.empty() ? &impl_->root : find_node(impl_->root, parent);
  if (overrides_.count(std::string(key)) == 0 && table_node && table_node->is_table()) {
    const toml::table& table = *table_node->as_table();
    const auto it = table.find(leaf_of(key));
    if (it != table.end() && it->first.source().begin.line != 0) {
      return fmt::format("{}:{}:{}", source_name_, it->first.source().begin.line,
                         it->first.source().begin.column);
    }
  }
  return where(key);
}

std::string CaseFile::where(std::string_view key) const {
  for (const auto& [overridden, option] : overrides_) {
    if (key == overridden ||
        (key.size() > overridden.size() && key.substr(0, overridden.size()) == overridden &&
         (key[overridden.size()] == '.' || key[overridden.size()] == '['))) {
      return option;
    }
  }
  const toml::node* node = find_node(impl_->root, key);
  if (!node) return source_name_;
  return place(source_name_, *node);
}

void CaseFile::fail(std::string_view key, const std::string& message) const {
  throw InputError(where(key), fmt::format("'{}': {}", key, message));
}

void CaseFile::fail_value(std::string_view key, const std::string& got,
                          std::string_view expected) const {
  throw InputError(where(key), fmt::format("'{}' = {}: expected {}", key, got, expected));
}

void CaseFile::mark_used(std::string_view key) {
  used_.emplace(key);
}

void CaseFile::fail_missing(std::string_view key, const std::string& expected) const {
  // A required key is often missing because it is misspelt: point at a close sibling.
  const std::string parent = parent_of(key);
  const toml::node* table_node = parent.empty() ? &impl_->root : find_node(impl_->root, parent);
  if (table_node && table_node->is_table()) {
    std::vector<std::string> siblings;
    for (const auto& [name, node] : *table_node->as_table()) siblings.emplace_back(name.str());
    const std::string near = closest(leaf_of(key), siblings);
    if (!near.empty()) {
      const std::string found = parent.empty() ? near : parent + "." + near;
      throw InputError(where_key(found),
                       fmt::format("unknown key '{}': misspelt '{}'? (missing required key '{}': "
                                   "expected {})",
                                   found, key, key, expected));
    }
  }
  throw InputError(source_name_,
                   fmt::format("missing required key '{}': expected {}", key, expected));
}

// ---------------------------------------------------------------------------------------------
namespace {
double number_of(const toml::node& node) {
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  return node.as_floating_point()->get();
}
}  // namespace

double CaseFile::number(std::string_view key, const NumberRule& rule, std::string_view unit) {
  queried_.emplace(key);
  if (!find_node(impl_->root, key)) {
    fail_missing(key, fmt::format("{}", with_unit(rule.describe(), unit)));
  }
  return *optional_number(key, rule, unit);
}

double CaseFile::number(std::string_view key, double fallback, const NumberRule& rule,
                        std::string_view unit) {
  if (std::optional<double> value = optional_number(key, rule, unit)) return *value;
  set_path(impl_->resolved, key, fallback);
  return fallback;
}

std::optional<double> CaseFile::optional_number(std::string_view key, const NumberRule& rule,
                                                std::string_view unit) {
  queried_.emplace(key);
  const toml::node* node = find_node(impl_->root, key);
  if (!node) return std::nullopt;
  mark_used(key);
  if (!node->is_number()) fail_value(key, show(*node), with_unit(rule.describe(), unit));
  const double x = number_of(*node);
  if (!std::isfinite(x)) fail_value(key, show(*node), with_unit(rule.describe(), unit));
  if (!rule.accepts(x)) fail_value(key, show(*node), with_unit(rule.describe(), unit));
  if (node->is_integer()) {
    set_path(impl_->resolved, key, node->as_integer()->get());
  } else {
    set_path(impl_->resolved, key, x);
  }
  return x;
}

long long CaseFile::integer(std::string_view key, long long fallback, long long min,
                            long long max) {
  queried_.emplace(key);
  const toml::node* node = find_node(impl_->root, key);
  if (!node) {
    set_path(impl_->resolved, key, static_cast<int64_t>(fallback));
    return fallback;
  }
  mark_used(key);
  const std::string expected = fmt::format("an integer between {} and {}", min, max);
  if (!node->is_integer()) fail_value(key, show(*node), expected);
  const long long value = node->as_integer()->get();
  if (value < min || value > max) fail_value(key, show(*node), expected);
  set_path(impl_->resolved, key, static_cast<int64_t>(value));
  return value;
}

bool CaseFile::flag(std::string_view key, bool fallback) {
  queried_.emplace(key);
  const toml::node* node = find_node(impl_->root, key);
  if (!node) {
    set_path(impl_->resolved, key, fallback);
    return fallback;
  }
  mark_used(key);
  if (!node->is_boolean()) fail_value(key, show(*node), "true or false");
  const bool value = node->as_boolean()->get();
  set_path(impl_->resolved, key, value);
  return value;
}

std::string CaseFile::text(std::string_view key) {
  queried_.emplace(key);
  if (!find_node(impl_->root, key)) {
    fail_missing(key, fmt::format("a string"));
  }
  return text(key, "");
}

std::string CaseFile::text(std::string_view key, std::string_view fallback) {
  queried_.emplace(key);
  const toml::node* node = find_node(impl_->root, key);
  if (!node) {
    set_path(impl_->resolved, key, std::string(fallback));
    return std::string(fallback);
  }
  mark_used(key);
  if (!node->is_string()) fail_value(key, show(*node), "a string");
  std::string value = node->as_string()->get();
  set_path(impl_->resolved, key, value);
  return value;
}

std::filesystem::path CaseFile::file_path(std::string_view key, std::string_view prefix) {
  const std::string value = text(key);
  if (!value.starts_with(prefix)) {
    fail_value(key, fmt::format("\"{}\"", value), fmt::format("a string \"{}FILE\"", prefix));
  }
  std::filesystem::path path = value.substr(prefix.size());
  if (path.is_relative()) path = directory_ / path;
  path = std::filesystem::absolute(path).lexically_normal();
  set_path(impl_->resolved, key, std::string(prefix) + path.string());
  return path;
}

std::string CaseFile::choice(std::string_view key, std::span<const std::string_view> allowed) {
  queried_.emplace(key);
  if (!find_node(impl_->root, key)) {
    fail_missing(key, fmt::format("one of \"{}\"", fmt::join(allowed, "\", \"")));
  }
  return choice(key, "", allowed);
}

std::string CaseFile::choice(std::string_view key, std::string_view fallback,
                             std::span<const std::string_view> allowed) {
  const std::string value = text(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return value;
  std::string expected = fmt::format("one of \"{}\"", fmt::join(allowed, "\", \""));
  const std::string suggestion =
      closest(value, std::vector<std::string>(allowed.begin(), allowed.end()));
  if (!suggestion.empty()) expected += fmt::format(" (did you mean \"{}\"?)", suggestion);
  fail_value(key, fmt::format("\"{}\"", value), expected);
}

Vec3 CaseFile::vector3(std::string_view key, const NumberRule& rule, std::string_view unit) {
  queried_.emplace(key);
  if (!find_node(impl_->root, key)) {
    fail_missing(key, fmt::format("an array of 3 numbers"));
  }
  return vector3(key, Vec3::Zero(), rule, unit);
}

Vec3 CaseFile::vector3(std::string_view key, const Vec3& fallback, const NumberRule& rule,
                       std::string_view unit) {
  queried_.emplace(key);
  const toml::node* node = find_node(impl_->root, key);
  const std::string expected =
      with_unit(fmt::format("an array of 3 numbers, each {}", rule.describe()), unit);
  Vec3 value = fallback;
  if (node) {
    mark_used(key);
    const toml::array* array = node->as_array();
    if (!array || array->size() != 3) fail_value(key, show(*node), expected);
    for (int i = 0; i < 3; ++i) {
      const toml::node* item = array->get(static_cast<std::size_t>(i));
      if (!item->is_number()) fail_value(key, show(*node), expected);
      value[i] = number_of(*item);
      if (!std::isfinite(value[i]) || !rule.accepts(value[i])) {
        fail_value(key, show(*node), expected);
      }
    }
  }
  toml::array out{value[0], value[1], value[2]};
  set_path(impl_->resolved, key, std::move(out));
  return value;
}

std::vector<Vec3> CaseFile::vector3_list(std::string_view key, const NumberRule& rule,
                                         std::string_view unit) {
  queried_.emplace(key);
  const toml::node* node = find_node(impl_->root, key);
  if (!node) {
    fail_missing(key, fmt::format("an array of [x, y, z]"));
  }
  mark_used(key);
  const std::string expected =
      with_unit(fmt::format("an array of [x, y, z] arrays, each number {}", rule.describe()), unit);
  const toml::array* array = node->as_array();
  if (!array) fail_value(key, show(*node), expected);
  std::vector<Vec3> values;
  toml::array out;
  for (const toml::node& item : *array) {
    const toml::array* triple = item.as_array();
    if (!triple || triple->size() != 3) fail_value(key, show(item), expected);
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      const toml::node* x = triple->get(static_cast<std::size_t>(i));
      if (!x->is_number()) fail_value(key, show(item), expected);
      v[i] = number_of(*x);
      if (!std::isfinite(v[i]) || !rule.accepts(v[i])) fail_value(key, show(item), expected);
    }
    values.push_back(v);
    out.push_back(toml::array{v[0], v[1], v[2]});
  }
  set_path(impl_->resolved, key, std::move(out));
  return values;
}

std::vector<double> CaseFile::number_list(std::string_view key, const NumberRule& rule,
                                          std::string_view unit) {
  queried_.emplace(key);
  const toml::node* node = find_node(impl_->root, key);
  if (!node) {
    fail_missing(key, fmt::format("an array of numbers"));
  }
  mark_used(key);
  const std::string expected =
      with_unit(fmt::format("an array of numbers, each {}", rule.describe()), unit);
  const toml::array* array = node->as_array();
  if (!array) fail_value(key, show(*node), expected);
  std::vector<double> values;
  toml::array out;
  for (const toml::node& item : *array) {
    if (!item.is_number()) fail_value(key, show(*node), expected);
    const double x = number_of(item);
    if (!std::isfinite(x) || !rule.accepts(x)) fail_value(key, show(*node), expected);
    values.push_back(x);
    out.push_back(x);
  }
  set_path(impl_->resolved, key, std::move(out));
  return values;
}

std::vector<long long> CaseFile::integer_list(std::string_view key, long long min, long long max) {
  queried_.emplace(key);
  const toml::node* node = find_node(impl_->root, key);
  if (!node) {
    fail_missing(key, fmt::format("an array of integers"));
  }
  mark_used(key);
  const std::string expected = fmt::format("an array of integers between {} and {}", min, max);
  const toml::array* array = node->as_array();
  if (!array) fail_value(key, show(*node), expected);
  std::vector<long long> values;
  toml::array out;
  for (const toml::node& item : *array) {
    if (!item.is_integer()) fail_value(key, show(*node), expected);
    const long long x = item.as_integer()->get();
    if (x < min || x > max) fail_value(key, show(*node), expected);
    values.push_back(x);
    out.push_back(static_cast<int64_t>(x));
  }
  set_path(impl_->resolved, key, std::move(out));
  return values;
}

// ---------------------------------------------------------------------------------------------
// Declared keys: the declaration's default, rule and unit through the accessors above.
namespace {
[[noreturn]] void computed_default_not_given(const std::string& key) {
  throw std::logic_error("the key " + key +
                         " has a computed default: read it with get(key, default)");
}
}  // namespace

double CaseFile::get(const core::NumberKey& k) {
  if (k.fallback) return number(k.key, *k.fallback, k.rule, k.unit);
  if (k.default_text != "required") computed_default_not_given(k.key);
  return number(k.key, k.rule, k.unit);
}

double CaseFile::get(const core::NumberKey& k, double computed_default) {
  return number(k.key, computed_default, k.rule, k.unit);
}

std::optional<double> CaseFile::get_optional(const core::NumberKey& k) {
  return optional_number(k.key, k.rule, k.unit);
}

long long CaseFile::get(const core::IntegerKey& k) {
  if (!k.fallback) computed_default_not_given(k.key);
  return integer(k.key, *k.fallback, k.min, k.max);
}

long long CaseFile::get(const core::IntegerKey& k, long long computed_default) {
  return integer(k.key, computed_default, k.min, k.max);
}

bool CaseFile::get(const core::FlagKey& k) {
  return flag(k.key, k.fallback);
}

std::string CaseFile::get(const core::TextKey& k) {
  if (k.fallback) return text(k.key, *k.fallback);
  if (k.default_text != "required") computed_default_not_given(k.key);
  return text(k.key);
}

std::string CaseFile::get(const core::TextKey& k, std::string_view computed_default) {
  return text(k.key, computed_default);
}

std::filesystem::path CaseFile::get(const core::FileKey& k) {
  return file_path(k.key, k.prefix);
}

std::string CaseFile::get(const core::ChoiceKey& k) {
  const std::vector<std::string_view> names(k.names.begin(), k.names.end());
  if (k.fallback) return choice(k.key, *k.fallback, names);
  return choice(k.key, names);
}

Vec3 CaseFile::get(const core::VectorKey& k) {
  if (k.fallback) return vector3(k.key, *k.fallback, k.rule, k.unit);
  if (k.default_text != "required") computed_default_not_given(k.key);
  return vector3(k.key, k.rule, k.unit);
}

Vec3 CaseFile::get(const core::VectorKey& k, const Vec3& computed_default) {
  return vector3(k.key, computed_default, k.rule, k.unit);
}

std::vector<Vec3> CaseFile::get(const core::VectorListKey& k) {
  return vector3_list(k.key, k.rule, k.unit);
}

std::vector<double> CaseFile::get(const core::NumberListKey& k) {
  return number_list(k.key, k.rule, k.unit);
}

std::vector<long long> CaseFile::get(const core::IntegerListKey& k) {
  return integer_list(k.key, k.min, k.max);
}

std::size_t CaseFile::table_count(std::string_view key) const {
  const toml::node* node = find_node(impl_->root, key);
  if (!node) return 0;
  if (!node->is_array_of_tables()) {
    throw InputError(where(key), fmt::format("'{}' must be an array of tables ([[{}]])", key, key));
  }
  return node->as_array()->size();
}

std::vector<std::string> CaseFile::table_keys(std::string_view key) const {
  std::vector<std::string> names;
  const toml::node* node = find_node(impl_->root, key);
  if (!node) return names;
  const toml::table* table = node->as_table();
  if (!table) throw InputError(where(key), fmt::format("'{}' must be a table", key));
  for (const auto& [name, value] : *table) names.emplace_back(name.str());
  return names;
}

// ---------------------------------------------------------------------------------------------
void CaseFile::reject_unknown_keys(
    const std::function<std::string(std::string_view key)>& explain) const {
  std::vector<std::pair<std::string, const toml::node*>> unknown;
  auto accepted = [&](const std::string& path) {
    for (const std::string& prefix : accepted_prefixes_) {
      if (path == prefix || (path.size() > prefix.size() && path.starts_with(prefix) &&
                             (path[prefix.size()] == '.' || path[prefix.size()] == '['))) {
        return true;
      }
    }
    return false;
  };
  auto walk = [&](auto&& self, const toml::table& table, const std::string& prefix) -> void {
    for (const auto& [name, node] : table) {
      const std::string path =
          prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
      if (accepted(path) || used_.contains(path)) continue;
      if (const toml::table* sub = node.as_table()) {
        if (sub->empty()) {
          unknown.emplace_back(path, &node);
        } else {
          self(self, *sub, path);
        }
      } else if (node.is_array_of_tables()) {
        const toml::array& array = *node.as_array();
        for (std::size_t i = 0; i < array.size(); ++i) {
          self(self, *array.get(i)->as_table(), fmt::format("{}[{}]", path, i));
        }
      } else {
        unknown.emplace_back(path, &node);
      }
    }
  };
  walk(walk, impl_->root, "");
  if (unknown.empty()) return;

  std::vector<std::string> lines;
  for (const auto& [path, node] : unknown) {
    if (explain) {
      if (const std::string why = explain(path); !why.empty()) {
        lines.push_back(fmt::format("{}: '{}' {}", where_key(path), path, why));
        continue;
      }
    }
    // Suggest a known key: first among the siblings, then among all keys.
    std::vector<std::string> siblings, all(queried_.begin(), queried_.end());
    for (const std::string& known : queried_) {
      if (parent_of(known) == parent_of(path)) siblings.push_back(leaf_of(known));
    }
    std::string hint;
    if (std::string s = closest(leaf_of(path), siblings); !s.empty()) {
      const std::string parent = parent_of(path);
      hint = fmt::format(" (did you mean '{}'?)", parent.empty() ? s : parent + "." + s);
    } else if (std::string f = closest(path, all); !f.empty()) {
      hint = fmt::format(" (did you mean '{}'?)", f);
    }
    const std::string option = where_key(path);
    lines.push_back(fmt::format("{}: unknown key '{}'{}", option, path, hint));
  }
  const std::string first_place = where_key(unknown.front().first);
  std::string message = lines.front().substr(first_place.size() + 2);
  for (std::size_t i = 1; i < lines.size(); ++i) message += "\n" + lines[i];
  if (lines.size() > 1) message += fmt::format("\n({} keys not used)", lines.size());
  message += "\nEvery key is listed in docs/case-reference.md.";
  throw InputError(first_place, message);
}

namespace {
// TOML output with numbers in their shortest exact form (toml++ prints 17 digits: 1e-6 would
// come out as 9.9999999999999995e-07).
std::string inline_value(const toml::node& node) {
  if (const auto* i = node.as_integer()) return fmt::format("{}", i->get());
  if (const auto* x = node.as_floating_point()) {
    const double v = x->get();
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    std::string text = fmt::format("{}", v);
    if (text.find_first_of(".eE") == std::string::npos) text += ".0";
    return text;
  }
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = node.as_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (i) text += ", ";
      text += inline_value(*a->get(i));
    }
    return text + "]";
  }
  return show(node);
}

void write_table(std::ostringstream& out, const toml::table& table, const std::string& name,
                 bool array_element) {
  std::vector<std::pair<std::string, const toml::node*>> children;
  bool header_written = false;
  auto header = [&] {
    if (header_written || name.empty()) return;
    out << (array_element ? "\n[[" + name + "]]\n" : "\n[" + name + "]\n");
    header_written = true;
  };
  if (array_element) header();
  for (const auto& [key, node] : table) {
    if (node.is_table() || node.is_array_of_tables()) {
      children.emplace_back(std::string(key.str()), &node);
    } else {
      header();
      out << key.str() << " = " << inline_value(node) << "\n";
    }
  }
  for (const auto& [key, node] : children) {
    const std::string path = name.empty() ? key : name + "." + key;
    if (const toml::table* sub = node->as_table()) {
      write_table(out, *sub, path, false);
    } else {
      for (const toml::node& element : *node->as_array()) {
        write_table(out, *element.as_table(), path, true);
      }
    }
  }
}
}  // namespace

std::string CaseFile::resolved_text() const {
  std::ostringstream out;
  write_table(out, impl_->resolved, "", false);
  return out.str();
}

}  // namespace riley::io
