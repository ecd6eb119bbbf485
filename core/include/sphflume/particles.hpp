#pragma once
// Particle arrays on the host (structure of arrays), in the engine's dimension D.
#include <cstdint>
#include <string>
#include <vector>

#include "vec.hpp"

namespace sph {

template <int D>
struct ParticleSet {
  std::vector<Vec<D>> pos, vel;
  // What each fluid position's float could not hold of its moves (physics.hpp, addCompensated);
  // empty means zero, as for a generated scene.
  std::vector<Vec<D>> posLow;
  std::vector<float> rho;
  std::vector<uint8_t> type;   // kParticleFluid / kParticleFixed / kParticleMoving
  std::vector<uint16_t> part;  // index into partNames: which scene object a particle came from
  std::vector<std::string> partNames;
  // mDBC only (empty otherwise): from each boundary particle to its ghost node, the mirror
  // image across its solid's wetted surface; zero for fluid particles and for the moving solids'
  // particles, which stay dynamic boundary particles (mdbc.hpp, hasGhost).
  std::vector<Vec<D>> ghost;

  size_t size() const { return pos.size(); }
  size_t countOfType(int t) const {
    size_t n = 0;
    for (uint8_t x : type) n += (x == t);
    return n;
  }
  void push(const Vec<D>& r, float density, int t, uint16_t p) {
    pos.push_back(r);
    vel.push_back(zeroVec<D>());
    rho.push_back(density);
    type.push_back(uint8_t(t));
    part.push_back(p);
  }
};

}  // namespace sph
