#pragma once
// A validated TOML case file.
//
// Every value is read through a typed accessor that states its default, its unit and what values
// are allowed. The accessors record what was read, so that after the case has been interpreted
//  - keys that nothing read (misspelt or unknown) are errors that name the key and its line,
//  - `resolved_text()` is the case with every default filled in (DIR/case.resolved.toml).
// Keys are dotted paths; elements of arrays of tables are addressed as "particles.release[0].x".
// `--set key=value` overrides are applied on load; errors in them name the option, not a line.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec.hpp"

namespace riley::io {

// What a number read from a case file may be. NaN and infinities are always rejected.
struct NumberRule {
  enum class Kind { any, positive, non_negative, range };
  Kind kind = Kind::any;
  double min = 0, max = 0;  // for Kind::range: min <= x <= max

  static NumberRule any() { return {}; }
  static NumberRule positive() { return {Kind::positive}; }
  static NumberRule non_negative() { return {Kind::non_negative}; }
  static NumberRule between(double lo, double hi) { return {Kind::range, lo, hi}; }
  bool accepts(double x) const;
  std::string describe() const;  // e.g. "a positive number"
};

// What kind of value a key holds (for keys that accept either of two forms).
enum class ValueKind { missing, number, boolean, text, array, table, array_of_tables, other };

class CaseFile {
 public:
  // Reads and parses `file`, then applies the overrides ("key=value", value in TOML syntax; a
  // value that is not valid TOML is taken as a string, so --set method=none works unquoted).
  static CaseFile load(const std::filesystem::path& file,
                       std::span<const std::string> overrides = {});
  // Same, from text in memory; `source_name` is used in messages in place of a file name.
  static CaseFile parse(std::string_view text, std::string source_name,
                        std::span<const std::string> overrides = {});

  CaseFile(CaseFile&&) noexcept;
  CaseFile& operator=(CaseFile&&) noexcept;
  ~CaseFile();

  const std::string& source_name() const { return source_name_; }
  // Directory of the case file: relative paths inside the case are taken from here.
  const std::filesystem::path& directory() const { return directory_; }

  bool has(std::string_view key) const;
  ValueKind kind(std::string_view key) const;

  // Numbers: TOML integers and floats are both accepted.
  double number(std::string_view key, const NumberRule& rule, std::string_view unit = "");
  double number(std::string_view key, double fallback, const NumberRule& rule,
                std::string_view unit = "");
  std::optional<double> optional_number(std::string_view key, const NumberRule& rule,
                                        std::string_view unit = "");
  long long integer(std::string_view key, long long fallback, long long min, long long max);
  bool flag(std::string_view key, bool fallback);
  std::string text(std::string_view key, std::string_view fallback);
  std::string text(std::string_view key);
  // A file named by the string at `key` (after `prefix`, e.g. "file:", which the value must
  // start with): a relative name is taken from the directory of the case file. The resolved case
  // records the absolute path (after the prefix), so case.resolved.toml runs from any directory.
  std::filesystem::path file_path(std::string_view key, std::string_view prefix = "");
  // A named choice: the value must be one of `allowed` (the message lists them).
  std::string choice(std::string_view key, std::string_view fallback,
                     std::span<const std::string_view> allowed);
  std::string choice(std::string_view key, std::span<const std::string_view> allowed);
  Vec3 vector3(std::string_view key, const NumberRule& rule = NumberRule::any(),
               std::string_view unit = "");
  Vec3 vector3(std::string_view key, const Vec3& fallback,
               const NumberRule& rule = NumberRule::any(), std::string_view unit = "");
  std::vector<Vec3> vector3_list(std::string_view key, const NumberRule& rule = NumberRule::any(),
                                 std::string_view unit = "");
  std::vector<double> number_list(std::string_view key, const NumberRule& rule,
                                  std::string_view unit = "");
  std::vector<long long> integer_list(std::string_view key, long long min, long long max);
  // Number of elements of an array of tables ([[particles.release]]); 0 if absent.
  std::size_t table_count(std::string_view key) const;
  // Names of the entries of a table (e.g. user-named boundaries); empty if absent.
  std::vector<std::string> table_keys(std::string_view key) const;
  // Marks a key (and everything below it) as known without reading it, e.g. a table whose
  // entries another component reads later. Use sparingly.
  void accept_subtree(std::string_view key);

  // "file:line:column" of a key (or the --set option that gave it); the file name if absent.
  std::string where(std::string_view key) const;
  // "file:line:column" of the key itself rather than its value.
  std::string where_key(std::string_view key) const;
  // Throws an InputError at the place of `key`.
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

  // Throws an InputError naming every key that nothing has read, with a suggestion when a known
  // key is close. Call after the whole case has been interpreted, before any output is written.
  void reject_unknown_keys() const;

  // The case as read, with every default filled in, as TOML text.
  std::string resolved_text() const;

 private:
  struct Impl;  // the TOML trees (toml++ stays out of this header)
  CaseFile();
  void mark_used(std::string_view key);
  [[noreturn]] void fail_missing(std::string_view key, const std::string& expected) const;
  [[noreturn]] void fail_value(std::string_view key, const std::string& got,
                               std::string_view expected) const;

  std::string source_name_;
  std::filesystem::path directory_;
  std::unique_ptr<Impl> impl_;
  std::map<std::string, std::string, std::less<>> overrides_;  // key -> "--set key=value"
  std::set<std::string, std::less<>> used_;                    // keys read that were present
  std::set<std::string, std::less<>> queried_;                 // every key asked for
  std::vector<std::string> accepted_prefixes_;
};

// Edit distance between two strings (for "did you mean" suggestions).
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace riley::io
