#pragma once
// Fixed-size vector for the engine's dimension D (2: x-z plane, z up; 3 later).
#include "hostdevice.hpp"

namespace sph {

template <int D>
struct Vec {
  float c[D];
  SPH_HD float& operator[](int i) { return c[i]; }
  SPH_HD float operator[](int i) const { return c[i]; }
};

template <int D>
SPH_HD Vec<D> operator+(Vec<D> a, const Vec<D>& b) {
  for (int i = 0; i < D; ++i) a.c[i] += b.c[i];
  return a;
}
template <int D>
SPH_HD Vec<D> operator-(Vec<D> a, const Vec<D>& b) {
  for (int i = 0; i < D; ++i) a.c[i] -= b.c[i];
  return a;
}
template <int D>
SPH_HD Vec<D> operator*(float s, Vec<D> a) {
  for (int i = 0; i < D; ++i) a.c[i] *= s;
  return a;
}
template <int D>
SPH_HD Vec<D>& operator+=(Vec<D>& a, const Vec<D>& b) {
  for (int i = 0; i < D; ++i) a.c[i] += b.c[i];
  return a;
}
template <int D>
SPH_HD float dot(const Vec<D>& a, const Vec<D>& b) {
  float s = 0.f;
  for (int i = 0; i < D; ++i) s += a.c[i] * b.c[i];
  return s;
}
template <int D>
SPH_HD Vec<D> zeroVec() {
  Vec<D> v;
  for (int i = 0; i < D; ++i) v.c[i] = 0.f;
  return v;
}

// Index of the vertical (gravity) axis: the last one, z.
template <int D>
constexpr int kVertical = D - 1;

}  // namespace sph
