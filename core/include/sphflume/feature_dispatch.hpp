#pragma once
// The one place that turns a run's physics switches into compile-time choices: the force loops
// of both backends are templates on the kernel, delta-SPH and the viscosity model, so a scene
// runs exactly the loop a build without the features it does not use would have.
#include <type_traits>

#include "kernels.hpp"
#include "physics.hpp"

namespace sph {

template <class T>
struct TypeTag {
  using type = T;
};

template <ViscosityModel V>
using ViscosityTag = std::integral_constant<ViscosityModel, V>;

// Calls f(TypeTag<Kernel>{}, std::bool_constant<delta>{}, ViscosityTag<model>{}).
template <int D, class F>
void dispatchFeatures(KernelKind kernel, bool delta, ViscosityModel viscosity, F&& f) {
  auto withViscosity = [&](auto k, auto d) {
    if (viscosity == ViscosityModel::Laminar) {
      f(k, d, ViscosityTag<ViscosityModel::Laminar>{});
    } else {
      f(k, d, ViscosityTag<ViscosityModel::Artificial>{});
    }
  };
  auto withDelta = [&](auto k) {
    if (delta) {
      withViscosity(k, std::true_type{});
    } else {
      withViscosity(k, std::false_type{});
    }
  };
  if (kernel == KernelKind::WendlandC2) {
    withDelta(TypeTag<WendlandC2<D>>{});
  } else {
    withDelta(TypeTag<CubicSpline<D>>{});
  }
}

}  // namespace sph
