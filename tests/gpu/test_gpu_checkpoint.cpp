// Checkpoints on the CUDA backend: a run resumed from a checkpoint repeats the uninterrupted
// run digit for digit (its cell order, the cells of its last sort and whether the next step
// sorts all come back), whether or not a sort is due at the checkpoint. Skips without a GPU.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "sphflume/resume.hpp"
#include "sphflume/cuda_backend.hpp"

namespace {

using namespace sph;

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

TEST(GpuCheckpoint, ResumedRunRepeatsTheUninterruptedOne) {
  std::string why;
  if (!cudaUsable(why)) GTEST_SKIP() << "no usable GPU: " << why;
  // The test flume: the piston moving, the absorber on, sorts every few steps.
  const Scene sc = readScene(SPHFLUME_SCENES "/flume_short.json", {parseOverride("run.end_time=4")});
  const BackendChoice cuda{"cuda", 0};
  std::vector<Checkpoint> taken;
  Simulation sim(sc, cuda);
  sim.advanceTo(sc.run.endTime, {}, [&] {
    if (sim.time() > 0.5 * double(taken.size() + 1)) taken.push_back(checkpointOf(sim));  // at 0.5, 1, ... 3.5 s
  });
  const ParticleSet<2>& end = sim.particles();
  ASSERT_EQ(taken.size(), 7u);
  int pendingSort = 0;
  for (const Checkpoint& c : taken) {
    pendingSort += c.state.particles.sortCells.empty();
    auto resumed = resumeSimulation(c, checkpointScene(c), cuda);
    resumed->advanceTo(sc.run.endTime);
    const ParticleSet<2>& ps = resumed->particles();
    std::printf("from t = %.6f s (step %ld, %s): %zu sample rows\n", c.state.time, c.state.steps,
                c.state.particles.sortCells.empty() ? "a sort due" : "no sort due", resumed->samples().rows.size());
    EXPECT_EQ(resumed->steps(), sim.steps()) << "from t = " << c.state.time;
    EXPECT_EQ(resumed->samples().rows, sim.samples().rows) << "from t = " << c.state.time;
    EXPECT_TRUE(sameBits(ps.pos, end.pos) && sameBits(ps.vel, end.vel) && sameBits(ps.rho, end.rho)) << "from t = " << c.state.time;
  }
  std::printf("%d of %zu checkpoints had a sort due\n", pendingSort, taken.size());
  EXPECT_LT(pendingSort, int(taken.size())) << "no checkpoint kept a sort order: the restore path went untested";
}

}  // namespace
