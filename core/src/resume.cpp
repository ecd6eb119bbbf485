#include "sphflume/resume.hpp"

#include <sstream>

#include <nlohmann/json.hpp>

namespace sph {

Checkpoint checkpointOf(Simulation& sim) {
  Checkpoint c;
  c.codeVersion = codeVersion();
  c.sceneText = sim.scene().resolvedText;
  c.sceneSource = sim.scene().sourcePath;
  c.backend = sim.backend().name();
  c.state = sim.state();
  return c;
}

Scene checkpointScene(const Checkpoint& c, const std::vector<Override>& overrides) {
  Scene sc = readSceneText(c.sceneText, overrides, c.sceneSource);
  if (c.codeVersion != codeVersion())
    sc.warnings.push_back("the checkpoint was written by sph-flume " + c.codeVersion + ", this is " + codeVersion() +
                          ": the resumed run need not repeat the uninterrupted one digit for digit");
  return sc;
}

namespace {

// The first field (a JSON pointer) in which two resolved scenes differ, beyond the end time
// and the output interval, which a resumed run may change; empty when there is none.
std::string sceneDifference(const std::string& checkpointText, const std::string& sceneText) {
  nlohmann::json a = nlohmann::json::parse(checkpointText), b = nlohmann::json::parse(sceneText);
  for (nlohmann::json* j : {&a, &b})
    if (j->contains("run") && (*j)["run"].is_object()) (*j)["run"].erase("end_time"), (*j)["run"].erase("output_interval");
  const nlohmann::json patch = nlohmann::json::diff(a, b);
  if (patch.empty()) return {};
  const std::string field = patch[0].value("path", std::string("/"));
  const nlohmann::json::json_pointer at(field);
  std::ostringstream s;
  s << field << " is " << (a.contains(at) ? a[at].dump() : "absent") << " in the checkpoint, " << (b.contains(at) ? b[at].dump() : "absent")
    << " in the scene";
  return s.str();
}

}  // namespace

void requireSameScene(const Checkpoint& c, const Scene& scene) {
  const std::string difference = sceneDifference(c.sceneText, scene.resolvedText);
  if (!difference.empty())
    throw CheckpointError("the scene " + scene.sourcePath + " no longer matches the checkpoint's (" + c.sceneSource + "): " + difference);
}

std::unique_ptr<Simulation> resumeSimulation(const Checkpoint& c, const Scene& scene, const BackendChoice& choice) {
  requireSameScene(c, scene);
  if (c.state.time > scene.run.endTime + 1e-12)
    throw CheckpointError("the checkpoint is at t = " + std::to_string(c.state.time) + " s, past the end time " +
                          std::to_string(scene.run.endTime) + " s; give a later end time");
  auto sim = std::make_unique<Simulation>(scene, choice);
  sim->restore(c.state);
  return sim;
}

}  // namespace sph
