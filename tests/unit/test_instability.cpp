// Deliberately unstable settings must stop the run with a message naming the cause, the
// particle and the time, keeping the samples taken before the stop.
#include <gtest/gtest.h>

#include "sphflume/simulation.hpp"

namespace {

using namespace sph;

std::string stopMessage(const std::vector<std::string>& sets, Simulation** keep = nullptr) {
  std::vector<Override> o;
  for (const auto& s : sets) o.push_back(parseOverride(s));
  const Scene sc = readScene(SPHFLUME_SCENES "/dam_break.json", o);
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

TEST(Instability, SpeedOfSoundFarTooLowStopsTheRun) {
  Simulation* sim = nullptr;
  // c0 = sqrt(g 2a): the flow itself reaches Mach 1, far beyond weak compressibility.
  const std::string m = stopMessage({"physics.c0_coefficient=1", "physics.alpha=0"}, &sim);
  EXPECT_NE(m.find("run stopped at t = "), std::string::npos) << m;
  EXPECT_NE(m.find("particle "), std::string::npos) << m;
  EXPECT_NE(m.find("physics.c0"), std::string::npos) << m;
  EXPECT_GT(sim->steps(), 0);
  EXPECT_GT(sim->samples().rows.size(), 2u) << "samples before the stop must stay available";
  EXPECT_GT(sim->wallSeconds(), 0.0);
  delete sim;
}

TEST(Instability, TimeStepFarTooLargeStopsTheRun) {
  // CFL 1 is five times the usual 0.2 and beyond the predictor-corrector's stability limit.
  const std::string m = stopMessage({"physics.cfl=1.0", "physics.alpha=0"});
  EXPECT_NE(m.find("run stopped at t = "), std::string::npos) << m;
  EXPECT_NE(m.find("lower physics.cfl"), std::string::npos) << m;
}

}  // namespace
