#pragma once
// The one place that turns a run's physics switches into compile-time choices: the force loops
// of both backends are templates on the kernel, the density diffusion and the viscosity model, so a scene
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
template <DensityDiffusion M>
using DiffusionTag = std::integral_constant<DensityDiffusion, M>;

// Calls f(TypeTag<Kernel>{}) for the kernel of that kind.
template <int D, class F>
void dispatchKernel(KernelKind kernel, F&& f) {
  if (kernel == KernelKind::WendlandC2) {
    f(TypeTag<WendlandC2<D>>{});
  } else {
    f(TypeTag<CubicSpline<D>>{});
  }
}

// Calls f(TypeTag<Kernel>{}, DiffusionTag<diffusion>{}, ViscosityTag<viscosity>{}).
template <int D, class F>
void dispatchFeatures(KernelKind kernel, DensityDiffusion diffusion, ViscosityModel viscosity, F&& f) {
  auto withViscosity = [&](auto k, auto d) {
    if (viscosity == ViscosityModel::Laminar) {
      f(k, d, ViscosityTag<ViscosityModel::Laminar>{});
    } else if (viscosity == ViscosityModel::Riemann) {
      f(k, d, ViscosityTag<ViscosityModel::Riemann>{});
    } else {
      f(k, d, ViscosityTag<ViscosityModel::Artificial>{});
    }
  };
  auto withDelta = [&](auto k) {
    if (diffusion == DensityDiffusion::Renormalized) {
      withViscosity(k, DiffusionTag<DensityDiffusion::Renormalized>{});
    } else if (diffusion == DensityDiffusion::Hydrostatic) {
      withViscosity(k, DiffusionTag<DensityDiffusion::Hydrostatic>{});
    } else {
      withViscosity(k, DiffusionTag<DensityDiffusion::Off>{});
    }
  };
  dispatchKernel<D>(kernel, withDelta);
}

}  // namespace sph
