// One packing per parameter set (STYLE.md habit 4). A parameter struct lists its fields once,
// as a table of {name, unit, member pointer}; the array packing (Ceres blocks, NLopt vectors),
// the scalar cast (double -> Jet) and the YAML schema all go through that one table.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace ninatune::models {

template <typename Struct, typename T>
struct ParameterField {
  std::string_view name;
  std::string_view unit;
  T Struct::*member;
};

// CRTP base: `Derived<T>` provides `static constexpr auto Fields()` returning
// std::array<ParameterField<Derived<T>, T>, N> in packing order.
template <template <typename> class Derived, typename T>
struct ParameterSet {
  static constexpr std::size_t Size() { return Derived<T>::Fields().size(); }

  static Derived<T> FromArray(const T* values) {
    Derived<T> result;
    std::size_t i = 0;
    for (const auto& field : Derived<T>::Fields()) result.*(field.member) = values[i++];
    return result;
  }

  void ToArray(T* values) const {
    std::size_t i = 0;
    for (const auto& field : Derived<T>::Fields()) values[i++] = self().*(field.member);
  }

  template <typename U>
  Derived<U> cast() const {
    Derived<U> result;
    const auto from = Derived<T>::Fields();
    const auto to = Derived<U>::Fields();
    for (std::size_t i = 0; i < from.size(); ++i) result.*(to[i].member) = U(self().*(from[i].member));
    return result;
  }

  static constexpr auto Names() {
    constexpr auto fields = Derived<T>::Fields();
    std::array<std::string_view, fields.size()> names{};
    for (std::size_t i = 0; i < names.size(); ++i) names[i] = fields[i].name;
    return names;
  }

 private:
  const Derived<T>& self() const { return static_cast<const Derived<T>&>(*this); }
};

}  // namespace ninatune::models
