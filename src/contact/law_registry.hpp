#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "contact/contact_law.hpp"
#include "contact/contact_parameters.hpp"
#include "contact/normal_damping.hpp"

// The one table of the contact law's options: for each, the values it takes and the names a
// scene or config gives them. The options that are template arguments of ContactLaw (the
// damping sub-model, the force of the Coulomb limits, the dashpot clamp) generate every compiled
// combination from it (CompiledLaw, make_law); the run-time ones (slip_lever, jkr_rupture, and
// adhesion, which picks the batch's cohesion loop, contact_batch.hpp) are read and written by
// the same names. A new value of an option is one line here (and, for a damping, its
// type in normal_damping.hpp).

namespace regolith::contact {

template <class Value>
struct NamedValue {
  Value value;
  const char* name;
};

/// The damping sub-models: a type each, with the ContactParameters::damping value that selects
/// it and the coefficient it is compiled with.
template <class Type, NormalDamping Kind>
struct DampingEntry {
  using type = Type;
  static constexpr NormalDamping kind = Kind;
};
using DampingEntries =
    std::tuple<DampingEntry<LinearDashpot, NormalDamping::linear_dashpot>,
               DampingEntry<ConstantRestitution, NormalDamping::constant_restitution>>;

inline constexpr std::array<NamedValue<NormalDamping>, 2> damping_names{{
    {NormalDamping::linear_dashpot, "linear_dashpot"},
    {NormalDamping::constant_restitution, "constant_restitution"},
}};
inline constexpr std::array<NamedValue<LimitForce>, 2> limit_names{{
    {LimitForce::total, "total"},
    {LimitForce::hertz, "hertz"},
}};
inline constexpr std::array<NamedValue<SlipLever>, 2> slip_lever_names{{
    {SlipLever::contact_point, "contact_point"},
    {SlipLever::radius, "radius"},
}};
inline constexpr std::array<NamedValue<Adhesion>, 2> adhesion_names{{
    {Adhesion::dmt, "dmt"},
    {Adhesion::jkr, "jkr"},
}};
inline constexpr std::array<NamedValue<JkrRupture>, 2> jkr_rupture_names{{
    {JkrRupture::turning_point, "turning_point"},
    {JkrRupture::pull_off, "pull_off"},
}};
inline constexpr std::array<bool, 2> attraction_clamps{true, false};

/// The name of `value` in `table` (every value of the enums has one).
template <class Value, std::size_t N>
constexpr const char* name_of(const std::array<NamedValue<Value>, N>& table, Value value) {
  for (const auto& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}
/// The value named `name` in `table` (the caller has checked the name against names_of).
template <class Value, std::size_t N>
Value value_of(const std::array<NamedValue<Value>, N>& table, std::string_view name) {
  for (const auto& entry : table) {
    if (name == entry.name) return entry.value;
  }
  return table[0].value;
}
template <class Value, std::size_t N>
std::vector<std::string> names_of(const std::array<NamedValue<Value>, N>& table) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.emplace_back(entry.name);
  return names;
}

namespace detail {

template <class Damping, std::size_t... L, std::size_t... A>
auto laws_of_damping(std::index_sequence<L...>, std::index_sequence<A...>) {
  return std::tuple_cat([]<std::size_t l>(std::integral_constant<std::size_t, l>) {
    return std::tuple<
        ContactLaw<typename Damping::type, limit_names[l].value, attraction_clamps[A]>...>{};
  }(std::integral_constant<std::size_t, L>{})...);
}

template <std::size_t... D>
auto all_laws(std::index_sequence<D...>) {
  return std::tuple_cat(laws_of_damping<std::tuple_element_t<D, DampingEntries>>(
      std::make_index_sequence<limit_names.size()>{},
      std::make_index_sequence<attraction_clamps.size()>{})...);
}

template <class Tuple>
struct VariantOf;
template <class... Laws>
struct VariantOf<std::tuple<Laws...>> {
  using type = std::variant<Laws...>;
};

template <class Law>
struct LawTraits;
template <class Damping, LimitForce Limit, bool NoAttraction>
struct LawTraits<ContactLaw<Damping, Limit, NoAttraction>> {
  using damping = Damping;
  static constexpr LimitForce limit = Limit;
  static constexpr bool no_attraction = NoAttraction;
};

template <class Damping>
constexpr NormalDamping damping_kind() {
  NormalDamping kind{};
  std::apply(
      [&kind](auto... entry) {
        ((std::is_same_v<typename decltype(entry)::type, Damping> ? (kind = decltype(entry)::kind)
                                                                  : kind),
         ...);
      },
      DampingEntries{});
  return kind;
}

}  // namespace detail

/// Every compiled combination of the law's template options, as one variant.
using CompiledLaw = typename detail::VariantOf<decltype(detail::all_laws(
    std::make_index_sequence<std::tuple_size_v<DampingEntries>>{}))>::type;
static_assert(std::variant_size_v<CompiledLaw> ==
              std::tuple_size_v<DampingEntries> * limit_names.size() * attraction_clamps.size());

/// The damping coefficient a law of damping sub-model `Damping` is compiled with: gamma_n for
/// the linear dashpot, the calibrated alpha for constant restitution.
template <class Damping>
double damping_parameter(const ContactParameters& p) {
  if constexpr (std::is_same_v<Damping, ConstantRestitution>) {
    return restitution_damping_alpha(p.restitution, p.no_attraction);
  } else {
    return p.normal_damping;
  }
}

/// The compiled law `p` selects, pointing at `p` (which must outlive it).
inline CompiledLaw make_law(const ContactParameters& p) {
  CompiledLaw law;
  bool found = false;
  auto try_one = [&]<class Law>(std::type_identity<Law>) {
    using T = detail::LawTraits<Law>;
    if (found || p.damping != detail::damping_kind<typename T::damping>() ||
        p.limit_force != T::limit || p.no_attraction != T::no_attraction)
      return;
    law = Law{&p, damping_parameter<typename T::damping>(p)};
    found = true;
  };
  [&]<std::size_t... k>(std::index_sequence<k...>) {
    (try_one(std::type_identity<std::variant_alternative_t<k, CompiledLaw>>{}), ...);
  }
  (std::make_index_sequence<std::variant_size_v<CompiledLaw>>{});
  if (!found) throw std::logic_error("make_law: an option value with no compiled law");
  return law;
}

}  // namespace regolith::contact
