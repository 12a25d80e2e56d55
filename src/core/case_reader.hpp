#pragma once
// Reading declared keys (core/case_keys.hpp) without knowing the file format: io::CaseFile
// implements it. Models registered by kind read their own case parameters through it (a flow's
// [fluid.flow] keys, a contact law's stiffness), so a model is one file and one registration
// line, and the modules below io need no TOML.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/case_keys.hpp"
#include "core/model_registry.hpp"
#include "core/named_choice.hpp"

namespace riley::core {

class CaseReader {
 public:
  virtual ~CaseReader() = default;

  virtual double get(const NumberKey& k) = 0;
  virtual double get(const NumberKey& k, double computed_default) = 0;
  virtual std::optional<double> get_optional(const NumberKey& k) = 0;
  virtual long long get(const IntegerKey& k) = 0;
  virtual long long get(const IntegerKey& k, long long computed_default) = 0;
  virtual bool get(const FlagKey& k) = 0;
  virtual std::string get(const TextKey& k) = 0;
  virtual std::string get(const TextKey& k, std::string_view computed_default) = 0;
  virtual std::filesystem::path get(const FileKey& k) = 0;
  virtual std::string get(const ChoiceKey& k) = 0;
  virtual Vec3 get(const VectorKey& k) = 0;
  virtual Vec3 get(const VectorKey& k, const Vec3& computed_default) = 0;
  virtual std::vector<Vec3> get(const VectorListKey& k) = 0;
  virtual std::vector<double> get(const NumberListKey& k) = 0;
  virtual std::vector<long long> get(const IntegerListKey& k) = 0;

  virtual bool has(std::string_view key) const = 0;
  // "file:line:column" of a key (or the option that gave it).
  virtual std::string where(std::string_view key) const = 0;
  // Throws an InputError at the place of `key`.
  [[noreturn]] virtual void fail(std::string_view key, const std::string& message) const = 0;

  // A choice key of an enum's NamedChoices or of a registry (its names are the key's).
  template <class Enum, std::size_t N>
  Enum get(const ChoiceKey& k, const NamedChoices<Enum, N>& choices) {
    return *choices.find(get(k));
  }
  template <class List>
  ModelId<List> get_model(const ChoiceKey& k, std::string_view what) {
    return ModelId<List>::named(get(k), what, where(k.key));
  }
};

}  // namespace riley::core
