// Deliberately unstable settings must stop the run with a message naming the cause, the
// particle and the time, keeping the samples taken before the stop.
#include <gtest/gtest.h>

#include "sphflume/resume.hpp"
#include "sphflume/simulation.hpp"

namespace {

using namespace sph;

std::string stopMessageOf(const Scene& sc, Simulation** keep = nullptr) {
  auto* sim = new Simulation(sc, BackendChoice{"cpu", 0});
  std::string message = "(no stop)";
  try {
    sim->advanceTo(sc.run.endTime);
  } catch (const RunError& e) {
    message = e.what();
  }
  if (keep) {
    *keep = sim;
  } else {
    delete sim;
  }
  return message;
}

Scene damBreak(const std::vector<std::string>& sets) {
  std::vector<Override> o;
  for (const auto& s : sets) o.push_back(parseOverride(s));
  return readScene(SPHFLUME_SCENES "/dam_break.json", o);
}

std::string stopMessage(const std::vector<std::string>& sets, Simulation** keep = nullptr) {
  return stopMessageOf(damBreak(sets), keep);
}

TEST(Instability, SpeedOfSoundFarTooLowStopsTheRun) {
  Simulation* sim = nullptr;
  // c0 = sqrt(g 2a): the flow itself reaches Mach 1, far beyond weak compressibility.
  const std::string m = stopMessage({"physics.c0_coefficient=1", "physics.alpha=0"}, &sim);
  EXPECT_NE(m.find("run stopped at t = "), std::string::npos) << m;
  EXPECT_NE(m.find("particle "), std::string::npos) << m;
  EXPECT_NE(m.find("raise physics.c0_coefficient (now 1, so c0 = "), std::string::npos)
      << "the remedy names the field this scene sets: " << m;
  EXPECT_GT(sim->steps(), 0);
  EXPECT_GT(sim->samples().rows.size(), 2u) << "samples before the stop must stay available";
  EXPECT_GT(sim->wallSeconds(), 0.0);
  delete sim;
}

TEST(Instability, ExplicitSpeedOfSoundIsTheFieldToRaise) {
  // c0 given in m/s (the scene file gives a coefficient, so set here): the remedy names physics.c0.
  Scene sc = damBreak({"physics.alpha=0"});
  sc.physics.c0 = 3.0;
  const std::string m = stopMessageOf(sc);
  EXPECT_NE(m.find("run stopped at t = "), std::string::npos) << m;
  EXPECT_NE(m.find("raise physics.c0 (now 3 m/s)"), std::string::npos) << m;
}

TEST(Instability, TimeStepFarTooLargeStopsTheRun) {
  // CFL 1 is five times the usual 0.2 and beyond the predictor-corrector's stability limit.
  const std::string m = stopMessage({"physics.cfl=1.0", "physics.alpha=0"});
  EXPECT_NE(m.find("run stopped at t = "), std::string::npos) << m;
  EXPECT_NE(m.find("lower physics.cfl"), std::string::npos) << m;
}

TEST(Instability, CollapsedTimeStepIsItsOwnStopWithoutAParticle) {
  // One fluid particle at 1e13 m/s (finite, inside the domain until it moves): the Courant
  // step shrinks below 1e-12 h/c0 before any particle leaves, and the stop names the step,
  // not a particle (issue 14: it used to read particle -1's type and part name).
  const Scene sc = readScene(SPHFLUME_SCENES "/dam_break.json", {parseOverride("dp=0.02")});
  Simulation sim(sc, BackendChoice{"cpu", 1});
  sim.advanceTo(0.001);
  RunState state = checkpointOf(sim).state;
  auto& set = state.particles.set;
  size_t k = 0;
  while (set.type[k] != kParticleFluid) ++k;
  set.vel[k] = Vec<2>{{1e13f, 0.f}};
  sim.restore(state);
  std::string message = "(no stop)";
  try {
    sim.advanceTo(0.002);
  } catch (const RunError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("the time step collapsed"), std::string::npos) << message;
  EXPECT_EQ(message.find("particle "), std::string::npos) << message;
  EXPECT_NE(message.find("physics.cfl"), std::string::npos) << message;
}

}  // namespace
