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
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/case_keys.hpp"
#include "core/case_reader.hpp"
#include "core/model_registry.hpp"
#include "core/named_choice.hpp"
#include "core/vec.hpp"

namespace riley::io {

using NumberRule = core::NumberRule;

// What kind of value a key holds (for keys that accept either of two forms).
enum class ValueKind { missing, number, boolean, text, array, table, array_of_tables, other };

class CaseFile final : public core::CaseReader {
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
  ~CaseFile() override;

  const std::string& source_name() const { return source_name_; }
  // Directory of the case file: relative paths inside the case are taken from here.
  const std::filesystem::path& directory() const { return directory_; }

  bool has(std::string_view key) const override;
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
  // A named choice of an enum (core/named_choice.hpp) or of a registered model
  // (core/model_registry.hpp), `fallback` when the key is absent.
  template <class Enum, std::size_t N>
  Enum choice(std::string_view key, Enum fallback, const core::NamedChoices<Enum, N>& choices) {
    return *choices.find(choice(key, choices.name(fallback), choices.names));
  }
  template <class List>
  core::ModelId<List> choice(std::string_view key, core::ModelId<List> fallback,
                             std::string_view what) {
    return core::ModelId<List>::named(choice(key, fallback.name(), List::names), what);
  }
  Vec3 vector3(std::string_view key, const NumberRule& rule = NumberRule::any(),
               std::string_view unit = "");
  Vec3 vector3(std::string_view key, const Vec3& fallback,
               const NumberRule& rule = NumberRule::any(), std::string_view unit = "");
  std::vector<Vec3> vector3_list(std::string_view key, const NumberRule& rule = NumberRule::any(),
                                 std::string_view unit = "");
  std::vector<double> number_list(std::string_view key, const NumberRule& rule,
                                  std::string_view unit = "");
  std::vector<long long> integer_list(std::string_view key, long long min, long long max);
  // ---- declared keys (core/case_keys.hpp): the declaration gives default, rule and unit ----
  double get(const core::NumberKey& k) override;
  double get(const core::NumberKey& k, double computed_default) override;
  std::optional<double> get_optional(const core::NumberKey& k) override;
  long long get(const core::IntegerKey& k) override;
  long long get(const core::IntegerKey& k, long long computed_default) override;
  bool get(const core::FlagKey& k) override;
  std::string get(const core::TextKey& k) override;
  std::string get(const core::TextKey& k, std::string_view computed_default) override;
  std::filesystem::path get(const core::FileKey& k) override;
  std::string get(const core::ChoiceKey& k) override;
  Vec3 get(const core::VectorKey& k) override;
  Vec3 get(const core::VectorKey& k, const Vec3& computed_default) override;
  std::vector<Vec3> get(const core::VectorListKey& k) override;
  std::vector<double> get(const core::NumberListKey& k) override;
  std::vector<long long> get(const core::IntegerListKey& k) override;
  using core::CaseReader::get;
  using core::CaseReader::get_model;

  // Number of elements of an array of tables ([[particles.release]]); 0 if absent.
  std::size_t table_count(std::string_view key) const;
  // Names of the entries of a table (e.g. user-named boundaries); empty if absent.
  std::vector<std::string> table_keys(std::string_view key) const;
  // Marks a key (and everything below it) as known without reading it, e.g. a table whose
  // entries another component reads later. Use sparingly.
  void accept_subtree(std::string_view key);

  // "file:line:column" of a key (or the --set option that gave it); the file name if absent.
  std::string where(std::string_view key) const override;
  // "file:line:column" of the key itself rather than its value.
  std::string where_key(std::string_view key) const;
  // Throws an InputError at the place of `key`.
  [[noreturn]] void fail(std::string_view key, const std::string& message) const override;

  // Throws an InputError naming every key that nothing has read, with a suggestion when a known
  // key is close. Call after the whole case has been interpreted, before any output is written.
  // `explain(key)` may say why a key that some module declares has no effect here (e.g. "has no
  // effect in a [simulation] type = \"coupled\" run ..."); "" leaves it an unknown key.
  void reject_unknown_keys(
      const std::function<std::string(std::string_view key)>& explain = {}) const;
  // Every key the case was asked for (present or not), in order of the key.
  const std::set<std::string, std::less<>>& queried_keys() const { return queried_; }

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
