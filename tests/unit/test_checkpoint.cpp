// Checkpoints: a file round trip keeps every field bit for bit, a resumed simulation repeats
// the uninterrupted one digit for digit, and a checkpoint that is
// not of the scene is refused naming why. (Damaged files: tests/cli/test_resume.sh.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "sphflume/resume.hpp"

namespace {

using namespace sph;

// A coarse dam break (312 fluid particles): a few hundred steps take well under a second.
Scene coarseDamBreak(const std::vector<std::string>& sets = {}) {
  std::vector<Override> o{parseOverride("dp=0.02"), parseOverride("run.end_time=0.1")};
  for (const auto& s : sets) o.push_back(parseOverride(s));
  return readScene(SPHFLUME_SCENES "/dam_break.json", o);
}

const BackendChoice kOneThread{"cpu", 1};

// The state of an uninterrupted run at the first step past t = 0.043 s (not a time the run
// lands on), and the run's samples and particles at its end.
struct Reference {
  Checkpoint midway;
  SampleTable samples;
  ParticleSet<2> particles;
};

Reference uninterrupted(const Scene& sc) {
  Reference r;
  Simulation sim(sc, kOneThread);
  bool taken = false;
  sim.advanceTo(sc.run.endTime, {}, [&] {
    if (!taken && sim.time() > 0.043) r.midway = checkpointOf(sim), taken = true;
  });
  r.samples = sim.samples();
  r.particles = sim.particles();
  return r;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

TEST(Checkpoint, FileRoundTripKeepsEveryFieldBitForBit) {
  const Scene sc = coarseDamBreak();
  Checkpoint c = uninterrupted(sc).midway;
  c.checkpointEvery = 0.25;
  c.frames = true;
  c.frameFiles = {{0.0, "frames/particles_00000.vtk"}, {0.025, "frames/particles_00001.vtk"}};
  const std::string path = (std::filesystem::temp_directory_path() / "sphflume_test_checkpoint").string();
  writeCheckpoint(c, path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const Checkpoint r = readCheckpoint(path);
  std::remove(path.c_str());
  EXPECT_EQ(r.codeVersion, codeVersion());
  EXPECT_EQ(r.sceneText, sc.resolvedText);
  EXPECT_EQ(r.sceneSource, sc.sourcePath);
  EXPECT_EQ(r.backend, "cpu");
  EXPECT_EQ(r.checkpointEvery, 0.25);
  EXPECT_TRUE(r.frames);
  EXPECT_EQ(r.frameFiles, c.frameFiles);
  const RunState &a = c.state, &b = r.state;
  EXPECT_GT(a.time, 0.043);
  EXPECT_GT(a.lastDt, 0.0);
  EXPECT_EQ(b.time, a.time);
  EXPECT_EQ(b.lastDt, a.lastDt);
  EXPECT_EQ(b.steps, a.steps);
  EXPECT_EQ(b.nextSample, a.nextSample);
  EXPECT_EQ(b.wallSeconds, a.wallSeconds);
  EXPECT_EQ(b.sampleSeconds, a.sampleSeconds);
  EXPECT_EQ(b.samples.columns, a.samples.columns);
  EXPECT_EQ(b.samples.rows, a.samples.rows);
  EXPECT_EQ(b.particles.set.partNames, a.particles.set.partNames);
  EXPECT_TRUE(sameBits(b.particles.set.pos, a.particles.set.pos));
  EXPECT_EQ(a.particles.set.posLow.size(), a.particles.set.pos.size());
  EXPECT_TRUE(sameBits(b.particles.set.posLow, a.particles.set.posLow));
  EXPECT_TRUE(sameBits(b.particles.set.vel, a.particles.set.vel));
  EXPECT_TRUE(sameBits(b.particles.set.rho, a.particles.set.rho));
  EXPECT_TRUE(sameBits(b.particles.set.type, a.particles.set.type));
  EXPECT_TRUE(sameBits(b.particles.set.part, a.particles.set.part));
  EXPECT_TRUE(sameBits(b.particles.ids, a.particles.ids));
  EXPECT_TRUE(sameBits(b.particles.sortCells, a.particles.sortCells));
}

// The CPU backend's cell sort is stable, so its order carries from step to step; the
// checkpoint keeps it, and the resumed run sums in the same order.
TEST(Checkpoint, ResumedSimulationRepeatsTheUninterruptedOne) {
  const Scene sc = coarseDamBreak();
  const Reference ref = uninterrupted(sc);
  auto sim = resumeSimulation(ref.midway, checkpointScene(ref.midway), kOneThread);
  EXPECT_EQ(sim->time(), ref.midway.state.time);
  EXPECT_EQ(sim->steps(), ref.midway.state.steps);
  sim->advanceTo(sc.run.endTime);
  EXPECT_EQ(sim->samples().rows, ref.samples.rows);
  const ParticleSet<2>& ps = sim->particles();
  EXPECT_TRUE(sameBits(ps.pos, ref.particles.pos));
  EXPECT_TRUE(sameBits(ps.vel, ref.particles.vel));
  EXPECT_TRUE(sameBits(ps.rho, ref.particles.rho));
}

// A checkpoint written between steps of one advanceTo (as `sphflume run --checkpoint-every`
// writes them) holds the wall time spent until then: it held the time before the call (0), so a
// run resumed from it reported the speed of its last segment alone (breakwater_B on the GPU,
// 2.7e11 particle-steps/s after a resume, 2026-12-21).
TEST(Checkpoint, MidRunCheckpointCarriesTheWallTimeSpentSoFar) {
  const Scene sc = coarseDamBreak();
  Simulation sim(sc, kOneThread);
  double wallMidway = -1.0, wallAtMidwayStep = -1.0;
  sim.advanceTo(sc.run.endTime, {}, [&] {
    if (wallMidway < 0.0 && sim.time() > 0.043) wallMidway = checkpointOf(sim).state.wallSeconds, wallAtMidwayStep = sim.wallSeconds();
  });
  EXPECT_GT(wallMidway, 0.0);
  EXPECT_EQ(wallMidway, wallAtMidwayStep);
  EXPECT_LT(wallMidway, sim.wallSeconds());  // the steps after it add to the total
}

TEST(Checkpoint, SceneThatNoLongerMatchesIsNamed) {
  const Checkpoint c = uninterrupted(coarseDamBreak()).midway;
  try {
    resumeSimulation(c, coarseDamBreak({"physics.alpha=0.02"}), kOneThread);
    FAIL() << "a scene with another alpha was accepted";
  } catch (const CheckpointError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no longer matches"), std::string::npos) << m;
    EXPECT_NE(m.find("/physics/alpha is 0.01 in the checkpoint, 0.02 in the scene"), std::string::npos) << m;
  }
  // A later end time or another output interval is the same run, only longer or seen more often.
  EXPECT_NO_THROW(resumeSimulation(c, coarseDamBreak({"run.end_time=0.2", "run.output_interval=0.05"}), kOneThread));
}

TEST(Checkpoint, ParticlesThatAreNotTheScenesAreRefused) {
  Checkpoint c = uninterrupted(coarseDamBreak()).midway;
  c.sceneText = coarseDamBreak({"dp=0.025"}).resolvedText;  // forged: another scene's text
  try {
    resumeSimulation(c, checkpointScene(c), kOneThread);
    FAIL() << "particles of another dp were accepted";
  } catch (const CheckpointError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("does not match the scene 'dam_break': it holds"), std::string::npos) << m;
  }
  Checkpoint swapped = uninterrupted(coarseDamBreak()).midway;  // a fluid and a wall particle trade types
  std::vector<uint8_t>& type = swapped.state.particles.set.type;
  std::swap(type.front(), *std::find_if(type.begin(), type.end(), [&](uint8_t t) { return t != type.front(); }));
  EXPECT_THROW(resumeSimulation(swapped, checkpointScene(swapped), kOneThread), CheckpointError);
}

TEST(Checkpoint, AnotherBuildsCheckpointResumesWithAWarning) {
  Checkpoint c = uninterrupted(coarseDamBreak()).midway;
  EXPECT_TRUE(checkpointScene(c).warnings.empty());
  c.codeVersion = "0.0 (elsewhere)";
  const Scene sc = checkpointScene(c);
  ASSERT_EQ(sc.warnings.size(), 1u);
  EXPECT_NE(sc.warnings[0].find("written by sph-flume 0.0 (elsewhere)"), std::string::npos) << sc.warnings[0];
}

}  // namespace
