#pragma once
// Registries of models, one per kind (drag laws, lift laws, torque laws, contact laws, analytic
// flows, history kernels), LAMMPS-style "styles": a model is a struct in a file of its own that
// holds its formula and
//   static constexpr <Kind>Info info{"name", "one-line doc", <what the kind declares: the
//                                    validity range `riley check` uses, its case parameters>};
// and the kind's registry is one list of them, a registration line each:
//   using DragLaws = ModelList<StokesDrag, SchillerNaumannDrag, GanserDrag, ...>;
// A case names a model; a run holds its ModelId (an index into the list). Hot loops dispatch once
// per block: ModelId::visit calls a generic lambda with the model's struct (a switch over the
// list), so the loop is instantiated once per model and calls the formula inline — never a
// virtual call per particle.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "core/named_choice.hpp"

namespace riley::core {

template <class... Models>
struct ModelList {
  static constexpr std::size_t size = sizeof...(Models);
  static_assert(size > 0, "a registry needs a model");
  // The list's models as the arguments of a template, e.g. apply<std::variant>.
  template <template <class...> class T>
  using apply = T<Models...>;
  // Names in list order (names[i] is the i-th model's).
  static constexpr std::array<std::string_view, size> names{Models::info.name...};

  template <class M>
  static constexpr std::size_t index_of() {
    constexpr std::array<bool, size> same{std::is_same_v<M, Models>...};
    for (std::size_t i = 0; i < size; ++i) {
      if (same[i]) return i;
    }
    return size;  // not in the list: index_of<M>() < size fails in ModelId::of
  }

  // f(M{}) for the model at `index` (the first one for an index out of range).
  template <class F>
  static decltype(auto) visit(std::size_t index, F&& f) {
    return visit_from<0>(index, f);
  }

  // f(M{}) for every model, in list order.
  template <class F>
  static void for_each(F&& f) {
    (f(Models{}), ...);
  }

 private:
  template <std::size_t I, class F>
  static decltype(auto) visit_from(std::size_t index, F& f) {
    using M = std::tuple_element_t<I, std::tuple<Models...>>;
    if constexpr (I + 1 == size) {
      return f(M{});
    } else {
      if (index == I) return f(M{});
      return visit_from<I + 1>(index, f);
    }
  }
};

// The model of a registry chosen by a case (or a test): an index into the list, with its name.
template <class List>
class ModelId {
 public:
  constexpr ModelId() = default;  // the first model of the list

  template <class M>
  static constexpr ModelId of() {
    static_assert(List::template index_of<M>() < List::size, "not a model of this registry");
    return ModelId(List::template index_of<M>());
  }
  // The model called `name`; core::InputError (at `where`) listing the names otherwise.
  static ModelId named(std::string_view name, std::string_view what, std::string_view where = "") {
    const NamedChoices<std::size_t, List::size> choices{what, List::names};
    return ModelId(choices.from_name(name, where));
  }

  // The model at `index` of the list (tests and tables iterate over a registry).
  static constexpr ModelId at_index(std::size_t index) {
    return ModelId(index < List::size ? index : 0);
  }

  constexpr std::size_t index() const { return index_; }
  constexpr std::string_view name() const { return List::names[index_]; }
  template <class M>
  constexpr bool is() const {
    return index_ == List::template index_of<M>();
  }
  template <class F>
  decltype(auto) visit(F&& f) const {
    return List::visit(index_, std::forward<F>(f));
  }
  friend constexpr bool operator==(ModelId, ModelId) = default;

 private:
  constexpr explicit ModelId(std::size_t index) : index_(index) {}
  std::size_t index_ = 0;
};

}  // namespace riley::core
