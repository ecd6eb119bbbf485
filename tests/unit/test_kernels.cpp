// Kernel normalisation and gradient consistency, both kernels, 2-D and 3-D.
#include <gtest/gtest.h>

#include <cmath>

#include "sphflume/kernels.hpp"

namespace {

using namespace sph;

// Radial integral of W over the plane (2-D) or space (3-D), midpoint rule in double.
template <int D, class K>
double integral(const K& k, double h) {
  const int n = 200000;
  const double dr = 2.0 * h / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    const double shell = D == 2 ? 2.0 * kPi * r : 4.0 * kPi * r * r;
    sum += k.W(float(r)) * shell * dr;
  }
  return sum;
}

template <class K>
void expectGradientMatchesDerivative(double h) {
  const K k = K::make(h);
  for (double q = 0.05; q < 1.99; q += 0.0737) {
    const double r = q * h, e = 1e-3 * h;
    const double dWdr = (double(k.W(float(r + e))) - double(k.W(float(r - e)))) / (2 * e);
    const double scale = std::fabs(k.F(float(r)) * r) + 1e-3 * k.sigmaW / h;
    EXPECT_NEAR(k.F(float(r)) * r, dWdr, 2e-3 * scale) << "q = " << q;
  }
  EXPECT_EQ(k.W(float(2.0 * h)), 0.f);
  EXPECT_EQ(k.F(float(2.0 * h)), 0.f);
}

TEST(Kernels, CubicSplineIsNormalisedIn2DAnd3D) {
  for (double h : {0.01, 0.3}) {
    EXPECT_NEAR(integral<2>(CubicSpline<2>::make(h), h), 1.0, 1e-5);
    EXPECT_NEAR(integral<3>(CubicSpline<3>::make(h), h), 1.0, 1e-5);
  }
}

TEST(Kernels, WendlandC2IsNormalisedIn2DAnd3D) {
  for (double h : {0.01, 0.3}) {
    EXPECT_NEAR(integral<2>(WendlandC2<2>::make(h), h), 1.0, 1e-5);
    EXPECT_NEAR(integral<3>(WendlandC2<3>::make(h), h), 1.0, 1e-5);
  }
}

TEST(Kernels, GradientIsTheDerivativeOfTheKernel) {
  expectGradientMatchesDerivative<CubicSpline<2>>(0.02);
  expectGradientMatchesDerivative<WendlandC2<2>>(0.02);
  expectGradientMatchesDerivative<WendlandC2<3>>(0.5);
}

// The continuous identity  integral of -F(r) x^2 dA = 1  (what makes the SPH pressure
// gradient exact for a linear field), checked on a fine lattice where the sum converges.
template <class K>
double gradientMoment(double hOverDp) {
  const K k = K::make(hOverDp);
  double s = 0.0;
  for (int i = -8; i <= 8; ++i)
    for (int j = -8; j <= 8; ++j)
      if (i || j) s += -double(k.F(float(std::hypot(double(i), double(j))))) * double(i) * i;
  return s;
}

TEST(Kernels, GradientMomentIsOneForWideKernels) {
  // With h = 3 dp the lattice sum approximates the integral to well under 0.1 %.
  EXPECT_NEAR(gradientMoment<WendlandC2<2>>(3.0), 1.0, 1e-3);
  EXPECT_NEAR(gradientMoment<CubicSpline<2>>(3.0), 1.0, 1e-3);
  // At the default h = 1.5 dp the Wendland sum is within 0.3 % (the README's error budget).
  EXPECT_NEAR(gradientMoment<WendlandC2<2>>(1.5), 1.0, 3e-3);
}

}  // namespace
