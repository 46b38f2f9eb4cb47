#pragma once
// The one list of contact models. Each slot (normal, tangential, rolling, bond) names its models
// in order; a model's index in its list is its id in scenes' resolved tables. The scene reader,
// summary.json, the critical step and the docs' key table read the keys from here, and the
// compile-time kernels are generated from these lists (engine/forces.cpp).
//
// Adding a model: write its type in its own file (see linear_normal.hpp for the members a slot
// asks for), add it to its slot's list below, and test it. Nothing else names it.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <tuple>
#include <vector>

#include "engine/contact/constant_rolling.hpp"
#include "engine/contact/epsd_rolling.hpp"
#include "engine/contact/hertz_normal.hpp"
#include "engine/contact/linear_bond.hpp"
#include "engine/contact/linear_normal.hpp"
#include "engine/contact/linear_tangential.hpp"
#include "engine/contact/mindlin_tangential.hpp"
#include "engine/contact/no_rolling.hpp"
#include "engine/contact/no_tangential.hpp"

namespace dssi::contact {

template <class... M>
struct ModelList {
  static constexpr std::size_t size = sizeof...(M);
};

using NormalModels = ModelList<LinearNormal, HertzNormal>;
using TangentialModels = ModelList<NoTangential, LinearTangential, MindlinTangential>;
using RollingModels = ModelList<NoRolling, ConstantRolling, EpsdRolling>;
using BondModels = ModelList<NoBond, LinearBond>;

enum Slot : std::uint8_t { kNormal, kTangential, kRolling, kBond, kSlotCount };
using ModelChoice = std::array<std::uint8_t, kSlotCount>;

// The scene key that selects a slot's model, and the model a material has when it names none.
// Tangential and rolling default to the paper's laws, which run as `none` while mu_t or mu_r is 0.
inline constexpr std::string_view kSlotKeys[kSlotCount] = {"normal", "tangential", "rolling", "bonded"};
inline constexpr ModelChoice kDefaultModels = {0, 1, 1, 0};

// ---- compile-time access ----
template <class List, class M>
struct IndexOf;
template <class M, class... Ms>
struct IndexOf<ModelList<Ms...>, M> {
  static constexpr std::uint8_t value = [] {
    std::uint8_t i = 0, found = 0;
    ((std::is_same_v<M, Ms> ? (found = i, ++i) : ++i), ...);
    return found;
  }();
};
template <class List, std::size_t I>
struct ModelAt;
template <std::size_t I, class... Ms>
struct ModelAt<ModelList<Ms...>, I> {
  using type = std::tuple_element_t<I, std::tuple<Ms...>>;
};

// Calls fn.template operator()<M>() for the model with run-time index `index` in List: an
// if-chain whose last model needs no test.
template <std::size_t I, class... Ms, class Fn>
inline auto visit_from(std::uint8_t index, Fn& fn) {
  using M = std::tuple_element_t<I, std::tuple<Ms...>>;
  if constexpr (I + 1 == sizeof...(Ms)) {
    return fn.template operator()<M>();
  } else {
    if (index == I) return fn.template operator()<M>();
    return visit_from<I + 1, Ms...>(index, fn);
  }
}
template <class... Ms, class Fn>
inline auto visit(ModelList<Ms...>, std::uint8_t index, Fn&& fn) {
  return visit_from<0, Ms...>(index, fn);
}
template <class List, class Fn>
inline auto visit(std::uint8_t index, Fn&& fn) {
  return visit(List{}, index, std::forward<Fn>(fn));
}

// Every model's parameter struct, side by side: one pair's resolved parameters.
template <class... Lists>
struct ParamsOf;
template <class... N, class... T, class... R, class... B>
struct ParamsOf<ModelList<N...>, ModelList<T...>, ModelList<R...>, ModelList<B...>> {
  using type = std::tuple<typename N::Params..., typename T::Params..., typename R::Params...,
                          typename B::Params...>;
};
using AllParams = ParamsOf<NormalModels, TangentialModels, RollingModels, BondModels>::type;

// ---- run-time description, for readers, writers and docs ----
struct ModelInfo {
  std::string_view name, summary;
  std::span<const Key> keys;
  std::string_view requires_normal;  // empty: works with any normal model
};
struct SlotInfo {
  std::string_view key;
  std::vector<ModelInfo> models;
};
const std::array<SlotInfo, kSlotCount>& slots();

// Every key of every model, each name once (models of a slot may share one, like mu_r).
const std::vector<Key>& all_keys();
// Index of `name` in all_keys(), or all_keys().size() when no model has it.
std::size_t key_index(std::string_view name);
// The model of `slot` called `name`, if any.
std::optional<std::uint8_t> model_index(Slot slot, std::string_view name);

}  // namespace dssi::contact
