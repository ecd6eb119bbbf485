#pragma once
// SPH smoothing kernels with support 2h, normalised in D dimensions.
// Each kernel gives W(r) and F(r) = (1/r) dW/dr, so that grad_i W_ij = F * r_ij.
#include "hostdevice.hpp"

namespace sph {

enum class KernelKind { CubicSpline, WendlandC2 };

// The name a scene file uses for the kernel ("kernel": "cubic" | "wendland").
inline const char* kernelName(KernelKind k) { return k == KernelKind::WendlandC2 ? "wendland" : "cubic"; }

constexpr double kPi = 3.14159265358979323846;

// Cubic spline (Monaghan & Lattanzio 1985): sigma = 10/(7 pi h^2) in 2-D, 1/(pi h^3) in 3-D.
template <int D>
struct CubicSpline {
  static constexpr KernelKind kind = KernelKind::CubicSpline;
  static double sigma(double h) { return D == 2 ? 10.0 / (7.0 * kPi * h * h) : 1.0 / (kPi * h * h * h); }

  float invH, sigmaW, sigmaF;  // sigmaF = sigma / h^2
  static CubicSpline make(double h) {
    return {float(1.0 / h), float(sigma(h)), float(sigma(h) / (h * h))};
  }
  SPH_HD float W(float r) const {
    const float q = r * invH;
    if (q < 1.f) return sigmaW * (1.f - 1.5f * q * q + 0.75f * q * q * q);
    if (q < 2.f) {
      const float t = 2.f - q;
      return sigmaW * 0.25f * t * t * t;
    }
    return 0.f;
  }
  SPH_HD float F(float r) const {
    const float q = r * invH;
    if (q < 1.f) return sigmaF * (-3.f + 2.25f * q);
    if (q < 2.f) {
      const float t = 2.f - q;
      return -0.75f * sigmaF * t * t / q;
    }
    return 0.f;
  }
};

// Wendland C2 (Wendland 1995): W = sigma (1 - q/2)^4 (2q + 1),
// sigma = 7/(4 pi h^2) in 2-D, 21/(16 pi h^3) in 3-D.
template <int D>
struct WendlandC2 {
  static constexpr KernelKind kind = KernelKind::WendlandC2;
  static double sigma(double h) { return D == 2 ? 7.0 / (4.0 * kPi * h * h) : 21.0 / (16.0 * kPi * h * h * h); }

  float invH, sigmaW, sigmaF;  // sigmaF = 5 sigma / h^2
  static WendlandC2 make(double h) {
    return {float(1.0 / h), float(sigma(h)), float(5.0 * sigma(h) / (h * h))};
  }
  SPH_HD float W(float r) const {
    const float q = r * invH;
    if (q >= 2.f) return 0.f;
    const float t = 1.f - 0.5f * q;
    const float t2 = t * t;
    return sigmaW * t2 * t2 * (2.f * q + 1.f);
  }
  SPH_HD float F(float r) const {
    const float q = r * invH;
    if (q >= 2.f) return 0.f;
    const float t = 1.f - 0.5f * q;
    return -sigmaF * t * t * t;
  }
};

}  // namespace sph
