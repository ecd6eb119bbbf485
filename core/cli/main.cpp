// sphflume: run or check a scene without ParaView.
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <iostream>
#include <optional>
#include <sstream>
#include <algorithm>
#include <nlohmann/json.hpp>

#include "checkpointer.hpp"
#include "fault_injection.hpp"
#include "outcome.hpp"
#include "sphflume/absorbing_piston.hpp"
#include "sphflume/resume.hpp"
#include "sphflume/fluid_audit.hpp"
#include "sphflume/frame_writer.hpp"
#include "sphflume/plate_forces.hpp"
#include "sphflume/generate.hpp"
#include "sphflume/simulation.hpp"
#include "sphflume/stream_function.hpp"
#include "sphflume/wave_analysis.hpp"

namespace {

using namespace sph::cli;

// SIGINT/SIGTERM (Ctrl-C, a batch system's time limit) end the run after the step in
// progress, with everything computed so far and a checkpoint written out.
std::atomic<bool> gStopRequested{false};
extern "C" void requestStop(int) { gStopRequested = true; }

const char* kUsageText =
    "usage:\n"
    "  sphflume run SCENE.json [--set key=value]... [--backend cpu|cuda|auto] [--threads N] [--out DIR] [--frames]\n"
    "               [--checkpoint-every SECONDS] [--profile]\n"
    "  sphflume resume DIR [--end-time T] [--backend cpu|cuda|auto] [--threads N] [--checkpoint-every SECONDS] [--profile]\n"
    "           continues the run in DIR from DIR/checkpoint (written every SECONDS of simulated time,\n"
    "           on SIGINT/SIGTERM and at the end of a run that checkpoints)\n"
    "  sphflume check SCENE.json [--set key=value]...\n"
    "  sphflume analyze GAUGES.csv [--from T0] [--to T1] [--reflection G1,G2,G3] [--harmonics G1,G2,G3,...]\n"
    "                  [--scene SCENE.json [--set key=value]...] [--plate-forces]\n"
    "           wave statistics of each column (with the height decay rate H ~ exp(-rate t) when it has\n"
    "           three whole waves) and, with gauges of the scene, Mansard-Funke reflection,\n"
    "           the second harmonic split into its bound and free waves and the horizontal forces\n"
    "           on each breakwater row from its face probes (N/m), as JSON\n"
    "exit codes: 0 done, 2 bad command line or scene, 3 backend unavailable,\n"
    "            4 run stopped as unstable, 5 output not writable, 6 interrupted by SIGINT/SIGTERM,\n"
    "            7 out of host or device memory, 8 the backend failed during the run, 9 internal error\n"
    "            (from 4 on, summary.json and the samples so far are written where the folder allows)\n";

struct Args {
  std::string command, scene, out;
  std::vector<sph::Override> overrides;
  sph::BackendChoice backend;
  bool frames = false;          // run: write particle frames every output interval
  bool profile = false;         // run, resume: time each phase of the steps (summary.json "profile")
  bool backendGiven = false;    // resume: otherwise the checkpoint's backend
  double checkpointEvery = -1;  // run, resume: simulated seconds between checkpoints (< 0: not given)
  double endTime = 0.0;         // resume: a new end time (0: the scene's)
  double from = 0.0, to = 0.0;  // analyze: time window (to <= from: all samples)
  bool fromGiven = false, toGiven = false;  // both given: the window must not be empty
  std::string reflection, sceneForAnalysis;  // analyze: three gauge names, the scene they are in
  std::string harmonics;                     // analyze: three or more gauge names for the bound/free split
  bool plateForces = false;                  // analyze: forces on the scene's breakwater rows
};

// A flag's number, or a message that names the flag and what it got (not std::stod's "stod").
double numberOf(const std::string& flag, const std::string& value) {
  size_t used = 0;
  double d = 0.0;
  try {
    d = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size() || !std::isfinite(d)) throw std::invalid_argument(flag + " needs a number, got '" + value + "'");
  return d;
}

Args parseArgs(int argc, char** argv) {
  Args a;
  if (argc < 3) throw std::invalid_argument("missing command or scene");
  a.command = argv[1];
  a.scene = argv[2];
  if (a.command != "run" && a.command != "resume" && a.command != "check" && a.command != "analyze") throw std::invalid_argument("unknown command '" + a.command + "'");
  const bool runs = a.command == "run" || a.command == "resume";
  for (int i = 3; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--frames" && a.command == "run") {
      a.frames = true;
      continue;
    }
    if (flag == "--profile" && runs) {
      a.profile = true;
      continue;
    }
    if (flag == "--plate-forces" && a.command == "analyze") {
      a.plateForces = true;
      continue;
    }
    if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
    const std::string value = argv[++i];
    if (flag == "--set" && a.command != "resume") {
      a.overrides.push_back(sph::parseOverride(value));
    } else if (flag == "--backend" && runs) {
      a.backend.request = value;
      a.backendGiven = true;
    } else if (flag == "--threads" && runs) {
      const double threads = numberOf(flag, value);
      if (threads != std::floor(threads) || threads < 0 || threads > 4096)
        throw std::invalid_argument("--threads needs a whole number of threads 0..4096 (0: all cores), got " + value);
      a.backend.threads = int(threads);
    } else if (flag == "--out" && a.command == "run") {
      a.out = value;
    } else if (flag == "--checkpoint-every" && runs) {
      a.checkpointEvery = numberOf(flag, value);
      if (!(a.checkpointEvery >= 0)) throw std::invalid_argument("--checkpoint-every needs simulated seconds >= 0, got " + value);
    } else if (flag == "--end-time" && a.command == "resume") {
      a.endTime = numberOf(flag, value);
      if (!(a.endTime > 0)) throw std::invalid_argument("--end-time needs a time > 0 s, got " + value);
    } else if ((flag == "--from" || flag == "--to") && a.command == "analyze") {
      (flag == "--from" ? a.from : a.to) = numberOf(flag, value);
      (flag == "--from" ? a.fromGiven : a.toGiven) = true;
    } else if (flag == "--reflection" && a.command == "analyze") {
      a.reflection = value;
    } else if (flag == "--harmonics" && a.command == "analyze") {
      a.harmonics = value;
    } else if (flag == "--scene" && a.command == "analyze") {
      a.sceneForAnalysis = value;
    } else {
      throw std::invalid_argument("unknown option '" + flag + "' for " + a.command);
    }
  }
  if (a.fromGiven && a.toGiven && !(a.to > a.from))
    throw std::invalid_argument("--to (" + std::to_string(a.to) + " s) must be after --from (" + std::to_string(a.from) + " s)");
  return a;
}

int check(const sph::Scene& sc) {
  const sph::GeneratedScene g = sph::generateParticles(sc);
  const auto& ps = g.particles;
  const auto& k = g.constants;
  // The run's own time-step rule, for water at rest: gravity the only acceleration.
  sph::StepMaxima atRest;
  atRest.maxAcc = float(sc.physics.gravity);
  const double dt = sph::courantTimeStep(atRest, k.h, k.c0, sc.physics.cfl);
  std::cout << "scene " << sc.name << " (" << sc.sourcePath << ")\n"
            << "  particles " << ps.size() << ": fluid " << ps.countOfType(sph::kParticleFluid) << ", fixed boundary "
            << ps.countOfType(sph::kParticleFixed) << ", moving boundary " << ps.countOfType(sph::kParticleMoving) << "\n"
            << "  dp " << sc.dp << " m, h " << k.h << " m (h/dp " << sc.physics.hOverDp << "), kernel " << sph::kernelName(sc.physics.kernel)
            << "\n  " << sph::schemeDescription(sc.physics) << "\n  c0 " << k.c0 << " m/s (still-water depth " << k.depth << " m), B " << k.B << " Pa\n"
            << "  time step about " << dt << " s at rest, so about " << std::ceil(sc.run.endTime / dt) << " steps to "
            << sc.run.endTime << " s\n"
            << "  memory about " << std::setprecision(3) << sph::kHostBytesPerParticle * double(ps.size()) / 1048576.0
            << " MiB on the CPU, " << sph::kDeviceBytesPerParticle * double(ps.size()) / 1048576.0 << " MiB on a GPU\n"
            << "  gauges " << sc.gauges.size() << ", probes " << sc.probes.size() << "\n";
  for (const sph::Solid& s : sc.solids) {
    if (!s.motion || !s.motion->wave) continue;
    const sph::PistonWave& w = *s.motion->wave;
    const double L = sph::wavelength(w.wave), kd = sph::wavenumber(w.wave) * w.wave.depth;
    std::cout << "  wavemaker '" << s.name << "': H " << w.wave.height << " m, T " << w.wave.period << " s, d " << w.wave.depth
              << " m -> L " << L << " m, kd " << kd << ", H/L " << w.wave.height / L << " (Miche limit "
              << sph::micheLimitHeight(w.wave) / L << "), stroke S " << w.stroke() << " m (Biesel's H/S "
              << sph::bieselHeightOverStroke(kd) << ": " << w.wave.height / sph::bieselHeightOverStroke(kd) << " m), "
              << sph::wavemakerTheoryName(w.theory) << ", H/dp " << w.wave.height / sc.dp << "\n";
    if (s.motion->absorbing)
      std::cout << "    absorbing: reads the level " << sph::absorberGaugeOffset(k.h) << " m in front of its face every "
                << sc.run.gaugeInterval << " s and answers the wave arriving at omega (from one period on), correction relaxing over "
                << sph::absorberLeakTime(w.wave.period) << " s; columns " << s.name << "_level, " << s.name << "_correction\n";
    if (w.duration < std::numeric_limits<double>::infinity())
      std::cout << "    the train runs " << w.duration << " s, then ramps down over " << w.rampTime << " s\n";
    if (w.heightGain != 1.0) {
      const auto precision = std::cout.precision(6);  // a calibrated gain carries four decimals
      std::cout << "    height_gain " << w.heightGain << ": the motion is the theory's for H " << w.generated().height
                << " m (a calibration)\n";
      std::cout.precision(precision);
    }
    if (w.theory == sph::WavemakerTheory::StreamFunction || w.theory == sph::WavemakerTheory::AdHocUnified) {
      const sph::StreamFunctionWave sf = sph::solveStreamFunction(w.generated());
      std::cout << "    stream-function wave: L " << 2.0 * M_PI / sf.k << " m, c " << sf.celerity << " m/s, 2 a1 "
                << 2.0 * sf.firstHarmonic() << " m, return current " << sf.eulerianCurrent << " m/s; paddle X(t) (m) =";
      const double negligible = 1e-9 * w.stroke();  // the cosines of an even wave's harmonics vanish to round-off
      const char* plus = " ";
      for (size_t n = 0; n < w.harmonics.size(); ++n)
        for (const auto& [amplitude, name] : {std::pair{w.harmonics[n].sin, "sin"}, std::pair{w.harmonics[n].cos, "cos"}})
          if (std::fabs(amplitude) > negligible) {
            std::cout << (amplitude < 0 ? " - " : plus) << std::fabs(amplitude) << " " << name << " " << n + 1 << "wt";
            plus = " + ";
          }
      std::cout << "\n";
    }
  }
  for (const sph::Breakwater& b : sc.breakwaters)
    std::cout << "  breakwater '" << b.name << "': " << b.rows.size() << " rows, plates " << b.plateHeight << " m high, gaps "
              << b.gap << " m, " << b.thickness << " m thick, z " << b.zBottom << ".." << b.zTop << "\n";
  for (const sph::DampingZone& z : sc.damping)
    std::cout << "  damping zone '" << z.name << "': x " << z.xStart << ".." << z.xEnd << ", strength " << z.strength << " 1/s\n";
  return kOk;
}

void writeSummary(const std::filesystem::path& dir, const nlohmann::json& s) {
  std::ofstream summary(dir / "summary.json");
  summary << s.dump(2) << "\n";
  if (!summary) throw sph::OutputError("cannot write " + (dir / "summary.json").string());
}

nlohmann::json outcomeJson(const sph::Scene& sc, const Outcome& o) {
  nlohmann::json s;
  s["scene"] = sc.name;
  s["status"] = o.status;
  s["exit_code"] = o.code;
  if (!o.message.empty()) s["error"] = o.message;
  return s;
}

// Milliseconds per step of each phase, as summary.json's "profile" and the last line on stderr.
nlohmann::json profileJson(const sph::RunProfile& p) {
  const sph::PhaseTimes& t = p.phases;
  const double per = t.steps > 0 ? 1.0 / double(t.steps) : 0.0;
  nlohmann::json j;
  j["steps"] = t.steps;
  j["sorts_per_step"] = double(t.sorts) * per;
  j["sort_ms"] = t.sortMs * per;
  j["eval1_ms"] = t.eval1Ms * per;
  j["predict_ms"] = t.predictMs * per;
  j["eval2_ms"] = t.eval2Ms * per;
  j["host_gap_ms"] = (t.stepWallMs - t.sortMs - t.eval1Ms - t.predictMs - t.eval2Ms) * per;
  j["damping_ms"] = p.dampingSeconds * 1e3 * per;
  j["sampling_ms"] = p.samplingSeconds * 1e3 * per;
  return j;
}

// " (4 in 'A_row1_plate2', 2 in 'piston'; the first at x = 31.2, z = 5.9 m)", or nothing.
std::string insideWhere(const sph::FluidAudit& a) {
  if (a.insideBySolid.empty()) return "";
  std::ostringstream s;
  s << " (";
  const char* sep = "";
  for (const auto& [name, count] : a.insideBySolid) {
    s << sep << count << " in '" << name << "'";
    sep = ", ";
  }
  s << std::fixed << std::setprecision(2) << "; the first at x = " << a.insideAt.front()[0] << ", z = " << a.insideAt.front()[1] << " m)";
  return s.str();
}

// The fluid audit of the run's last state, on stderr and in the summary; a particle lost, beyond
// the domain or inside a solid (a leak through a wall or a plate), or a volume past its bound,
// is a warning the summary keeps.
nlohmann::json auditJson(const sph::Simulation& sim, const sph::FluidAudit& a, nlohmann::json& warnings) {
  const double change = a.volume / sim.initialFluidVolume() - 1.0;
  const double bound = sph::fluidVolumeBound(sim.scene().physics.gravity, sim.constants().depth, sim.constants().c0);
  const bool intact = a.missing == 0 && a.outsideDomain == 0 && a.insideSolid == 0 && std::fabs(change) <= bound;
  std::ostringstream text;
  text << "fluid audit at t = " << sim.time() << " s: " << a.missing << " missing, " << a.outsideDomain << " outside the domain, "
       << a.insideSolid << " inside a solid" << insideWhere(a) << ", volume " << std::showpos << std::setprecision(3) << 100.0 * change
       << std::noshowpos << " % (bound " << 100.0 * bound << " %)";
  if (intact) {
    std::cerr << "sphflume: " << text.str() << "\n";
  } else {
    const std::string w = text.str() + ": the fluid is not intact (a leak through a wall or plate, a lost particle or a density drift); "
                                       "do not trust the results, try a smaller dp or CFL";
    std::cerr << "sphflume: warning: " << w << "\n";
    warnings.push_back(w);
  }
  nlohmann::json at = nlohmann::json::array();
  for (const sph::Point2& p : a.insideAt) at.push_back({p[0], p[1]});
  return {{"intact", intact},
          {"missing", a.missing},
          {"outside_domain", a.outsideDomain},
          {"inside_solid", a.insideSolid},
          {"inside_by_solid", a.insideBySolid},
          {"inside_at", at},
          {"volume_change", change},
          {"volume_bound", bound}};
}

void writeOutputs(const std::filesystem::path& dir, sph::Simulation& sim, const Outcome& o) {
  const double particleSteps = double(sim.particleCount()) * double(sim.steps());
  nlohmann::json s = outcomeJson(sim.scene(), o);
  s["backend"] = sim.backend().name();
  s["backend_reason"] = sim.backendReason();
  s["device"] = sim.backend().device();
  s["dimension"] = 2;
  s["precision"] = "float32";
  s["kernel"] = sph::kernelName(sim.scene().physics.kernel);
  s["scheme"] = sph::schemeDescription(sim.scene().physics);
  s["dp"] = sim.scene().dp;
  s["h"] = sim.constants().h;
  s["c0"] = sim.constants().c0;
  s["particles"] = sim.particleCount();
  s["fluid_particles"] = sim.fluidCount();
  s["steps"] = sim.steps();
  s["sim_time"] = sim.time();
  s["wall_s"] = sim.wallSeconds();
  s["particle_steps_per_s"] = sim.wallSeconds() > 0 ? particleSteps / sim.wallSeconds() : 0.0;
  s["interactions_per_step"] = sim.interactionsPerStep();
  s["sample_seconds"] = sim.sampleSeconds();
  s["volume_initial"] = sim.initialFluidVolume();
  s["warnings"] = sim.scene().warnings;
  try {
    const sph::FluidAudit audit = sph::auditFluid(sim.scene(), sim.freshParticles(), sim.solidDisplacements(), sim.constants().mass);
    s["volume_final"] = audit.volume;
    s["fluid_audit"] = auditJson(sim, audit, s["warnings"]);
  } catch (const std::exception&) {  // the backend that failed cannot hand its particles back
    s["volume_final"] = nullptr;
  }
  sph::RunProfile prof;
  if (sim.profile(prof)) s["profile"] = profileJson(prof);
  try {
    sph::writeSampleTable(sim.samples(), (dir / "gauges.csv").string());
  } catch (const sph::OutputError&) {
    writeSummary(dir, s);  // the summary still says what happened
    throw;
  }
  writeSummary(dir, s);
}

// Runs the scene, or with from, continues the run in DIR (a.scene) from its checkpoint.
int run(const Args& a, const sph::Scene& sc, const sph::Checkpoint* from = nullptr) {
  const std::filesystem::path dir = from ? std::filesystem::path(a.scene)
                                    : a.out.empty() ? std::filesystem::path("out") / sc.name : std::filesystem::path(a.out);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    std::cerr << "sphflume: cannot create output folder " << dir << ": " << ec.message() << "\n";
    return kOutput;
  }
  std::unique_ptr<sph::Simulation> sim;
  try {
    sim = from ? sph::resumeSimulation(*from, sc, a.backend) : std::make_unique<sph::Simulation>(sc, a.backend);
  } catch (const sph::SceneError&) {
    throw;
  } catch (const sph::CheckpointError& e) {  // the checkpoint does not fit this scene or build
    std::cerr << "sphflume: " << e.what() << "\n";
    return kUsage;
  } catch (...) {
    const Outcome o = setupFailure(std::current_exception(), sc);
    std::cerr << "sphflume: " << o.message << "\n";
    try {
      writeSummary(dir, outcomeJson(sc, o));
    } catch (const sph::OutputError& e) {
      std::cerr << "sphflume: " << e.what() << "\n";
    }
    return o.code;
  }
  std::cerr << "sphflume: " << sim->particleCount() << " particles (" << sim->fluidCount() << " fluid), "
            << sim->backendReason() << ", device " << sim->backend().device() << "\n";
  if (a.profile) sim->setProfiling(true);
  if (from)
    std::cerr << "sphflume: resuming at t = " << sim->time() << " s, step " << sim->steps() << " (last time step " << sim->lastTimeStep()
              << " s), to " << sc.run.endTime << " s\n";
  const bool writeFrames = from ? from->frames : a.frames;
  Checkpointer checkpoints(dir.string(), a.checkpointEvery >= 0 ? a.checkpointEvery : from ? from->checkpointEvery : 0.0, sim->time());
  std::unique_ptr<sph::FrameWriter> frames;
  const bool tty = isatty(STDERR_FILENO);
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  auto report = [&](const sph::Progress& p) {
    injectFaultForTests(p.simTime);
    const double eta = p.simTime > 0 ? p.wallSeconds * (p.endTime - p.simTime) / p.simTime : 0.0;
    std::fprintf(stderr, "%st = %.4f / %.4f s, %ld steps, %.1f s elapsed, ETA %.0f s%s", tty ? "\r" : "", p.simTime, p.endTime,
                 p.steps, p.wallSeconds, eta, tty ? "   " : "\n");
  };
  Outcome outcome{kOk, "done", ""};
  try {
    auto afterStep = [&] {
      // Checked every step, so that the signal ends short calls of advanceTo (frames) too.
      if (gStopRequested) throw Interrupted("interrupted by a signal at t = " + std::to_string(sim->time()) + " s");
      checkpoints.afterStep(*sim, frames.get());
    };
    if (writeFrames) {
      // Frame k at k output intervals, the last at the end time (k intervals within rounding of
      // it count as it: 3 * 0.3 < 0.9), from the first frame not yet written.
      frames = std::make_unique<sph::FrameWriter>(dir.string(), from ? from->frameFiles : sph::FrameWriter::FrameList{});
      for (long k = long(frames->frames().size());; ++k) {
        const double tk = k * sc.run.outputInterval;
        const double t = tk >= sc.run.endTime - 1e-9 * sc.run.outputInterval ? sc.run.endTime : tk;
        if (k > 0 && t <= frames->frames().back().first) break;
        sim->advanceTo(t, report, afterStep);
        frames->write(t, sim->particles(), sim->pressures());
      }
    } else {
      sim->advanceTo(sc.run.endTime, report, afterStep);
    }
    if (checkpoints.every() > 0) checkpoints.write(*sim, frames.get());  // so that the run can be extended
  } catch (...) {
    outcome = runFailure(std::current_exception(), sc);
    if (outcome.code == kInterrupted) {
      try {
        checkpoints.write(*sim, frames.get());  // the state after the last whole step
        outcome.message += "; checkpoint " + checkpoints.path() + " at t = " + std::to_string(sim->time()) +
                           " s, go on with: sphflume resume " + dir.string();
      } catch (const std::exception& w) {
        outcome.message += std::string("; no checkpoint: ") + w.what();
      }
    }
  }
  if (tty) std::fputc('\n', stderr);
  if (outcome.code != kOk) std::cerr << "sphflume: " << outcome.message << "\n";
  try {
    writeOutputs(dir, *sim, outcome);
  } catch (const std::exception& e) {  // OutputError, or bad_alloc where memory ran out
    std::cerr << "sphflume: " << e.what() << "\n";
    return outcome.code != kOk ? outcome.code : kOutput;
  }
  if (outcome.code != kOk) std::cerr << "sphflume: results up to the stop are in " << dir.string() << "\n";
  const double pps = sim->wallSeconds() > 0 ? double(sim->particleCount()) * sim->steps() / sim->wallSeconds() : 0.0;
  std::cerr << "sphflume: " << sim->steps() << " steps to t = " << sim->time() << " s in " << sim->wallSeconds() << " s ("
            << std::setprecision(3) << pps << " particle-steps/s; gauges and probes " << sim->sampleSeconds()
            << " s of it); results in " << dir.string() << "\n";
  sph::RunProfile prof;
  if (sim->profile(prof)) {
    const nlohmann::json j = profileJson(prof);
    auto ms = [&](const char* key) { return j[key].get<double>(); };
    std::cerr << std::setprecision(3) << "sphflume: profile, ms per step over " << prof.phases.steps << " steps: sort " << ms("sort_ms") << " ("
              << ms("sorts_per_step") << " sorts per step), evaluation 1 " << ms("eval1_ms") << ", predictor " << ms("predict_ms")
              << ", evaluation 2 + corrector " << ms("eval2_ms") << ", host gap " << ms("host_gap_ms") << ", damping " << ms("damping_ms")
              << ", sampling " << ms("sampling_ms") << "\n";
  }
  return outcome.code;
}

// The scene's wavemaker, or null when it has none.
const sph::PistonWave* wavemaker(const sph::Scene& sc) {
  for (const sph::Solid& s : sc.solids)
    if (s.motion && s.motion->wave) return &*s.motion->wave;
  return nullptr;
}

// Named gauges of the analysed scene: their positions, their level series and the scene's
// wavemaker wave (for its period and wavenumber).
struct GaugeSet {
  std::vector<double> x;
  std::vector<std::vector<double>> levels;
  sph::WaveParameters wave;
};

GaugeSet gaugeSet(const Args& a, const sph::Scene& sc, const std::string& option, const std::string& list,
                  const sph::SampleTable& t) {
  const sph::PistonWave* wave = wavemaker(sc);
  if (!wave) throw std::invalid_argument("scene " + a.sceneForAnalysis + " has no wavemaker to take the wave period from");
  GaugeSet set{{}, {}, wave->wave};
  std::stringstream names(list);
  for (std::string name; std::getline(names, name, ',');) {
    auto g = std::find_if(sc.gauges.begin(), sc.gauges.end(), [&](const sph::Gauge& x) { return x.name == name; });
    if (g == sc.gauges.end()) throw std::invalid_argument(option + ": no gauge '" + name + "' in " + a.sceneForAnalysis);
    set.x.push_back(g->x);
    set.levels.push_back(t.column(name));
  }
  return set;
}

// Mansard-Funke separation at three named gauges of the scene, at its wavemaker's wave.
nlohmann::json reflection(const Args& a, const sph::Scene& sc, const sph::SampleTable& t) {
  const GaugeSet g = gaugeSet(a, sc, "--reflection", a.reflection, t);
  const sph::ReflectionAnalysis r =
      sph::separateIncidentReflected(t.column(0), g.levels, g.x, sph::wavenumber(g.wave), g.wave.period, a.from, a.to);
  return {{"gauges", a.reflection}, {"incident_height", 2 * r.incidentAmplitude}, {"reflected_height", 2 * r.reflectedAmplitude},
          {"coefficient", r.coefficient}};
}

// The second harmonic along named gauges split into its bound and free waves, beside Stokes'
// second-order bound amplitude for the scene's wave.
nlohmann::json secondHarmonic(const Args& a, const sph::Scene& sc, const sph::SampleTable& t) {
  const GaugeSet g = gaugeSet(a, sc, "--harmonics", a.harmonics, t);
  sph::WaveParameters doubled = g.wave;
  doubled.period = 0.5 * g.wave.period;
  const sph::SecondHarmonicAnalysis r = sph::separateBoundFree(t.column(0), g.levels, g.x, sph::wavenumber(g.wave),
                                                               sph::wavenumber(doubled), g.wave.period, a.from, a.to);
  return {{"gauges", a.harmonics},
          {"bound_amplitude", r.boundAmplitude},
          {"free_amplitude", r.freeAmplitude},
          {"stokes_bound_amplitude", sph::stokesSecondHarmonic(g.wave)}};
}

// Whether a sample time lies in analyze's window (every time when --to is not after --from).
bool inWindow(const Args& a, double t) { return a.to <= a.from || (t >= a.from && t <= a.to); }

// The extremes, the mean and, with a wavemaker, the significant peak (the mean crest of the
// highest third of the whole paddle periods: a single sample's max does not converge in dp) and
// the first harmonic's amplitude of a force series over the window.
nlohmann::json forceStatistics(const std::vector<double>& time, const std::vector<double>& force, const Args& a,
                               const sph::PistonWave* wave) {
  double lo = INFINITY, hi = -INFINITY, sum = 0.0, first = INFINITY, last = -INFINITY;
  int n = 0;
  for (size_t i = 0; i < force.size(); ++i)
    if (inWindow(a, time[i])) {
      lo = std::min(lo, force[i]), hi = std::max(hi, force[i]), sum += force[i], ++n;
      first = std::min(first, time[i]), last = std::max(last, time[i]);
    }
  if (n == 0) throw std::invalid_argument("no samples between --from and --to");
  // Without a wavemaker there is no period to delimit the waves: none, and no significant peak.
  const sph::SignificantPeak peak =
      wave ? sph::significantPeak(time, force, wave->wave.period, a.from, a.to) : sph::SignificantPeak{};
  nlohmann::json j = {{"max", hi}, {"min", lo}, {"mean", sum / n}, {"peak_waves", peak.waves}};
  if (std::isfinite(peak.value)) j["significant_peak"] = peak.value;  // none under three whole waves
  // A harmonic fit over less than one period is ill-posed: then none is given.
  const double spacing = n > 1 ? (last - first) / (n - 1) : 0.0;
  if (wave && last - first + spacing >= wave->wave.period * (1 - 1e-9))
    j["first_harmonic"] = sph::harmonicAmplitude(time, force, wave->wave.period, 1, a.from, a.to);
  return j;
}

// Horizontal forces on each breakwater row of the scene (N/m), from its face probes.
nlohmann::json plateForces(const Args& a, const sph::Scene& sc, const sph::SampleTable& t) {
  const sph::PistonWave* wave = wavemaker(sc);
  const std::vector<double> time = t.column(0);
  nlohmann::json out;
  for (const sph::RowForces& f : sph::plateForces(sc, t))
    out[f.name] = {{"upstream", forceStatistics(time, f.upstream, a, wave)},
                   {"downstream", forceStatistics(time, f.downstream, a, wave)},
                   {"net", forceStatistics(time, f.net, a, wave)}};
  return out;
}

// The scene that analyze's scene-based options read (once), or none when no option needs one.
std::optional<sph::Scene> analysedScene(const Args& a) {
  std::string option;
  if (!a.reflection.empty()) option = "--reflection";
  else if (!a.harmonics.empty()) option = "--harmonics";
  else if (a.plateForces) option = "--plate-forces";
  else return std::nullopt;
  if (a.sceneForAnalysis.empty())
    throw std::invalid_argument(option + " needs --scene SCENE.json for its gauges, wave and plates");
  return sph::readScene(a.sceneForAnalysis, a.overrides);
}

// Wave statistics (zero up-crossing) of every column of a gauges.csv, for scripts.
int analyze(const Args& a) {
  const sph::SampleTable t = sph::readSampleTable(a.scene);
  const std::vector<double> time = t.column(0);
  nlohmann::json out;
  out["file"] = a.scene;
  out["from"] = a.from;
  out["to"] = a.to;
  for (size_t c = 1; c < t.columns.size(); ++c) {
    const std::vector<double> v = t.column(c);
    const sph::WaveStatistics s = sph::waveStatistics(time, v, a.from, a.to);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < v.size(); ++i)
      if (inWindow(a, time[i]) && std::isfinite(v[i])) lo = std::min(lo, v[i]), hi = std::max(hi, v[i]);
    auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
    out["columns"][t.columns[c]] = {{"mean", num(s.meanLevel)},       {"mean_height", num(s.meanHeight)},
                                    {"max_height", num(s.maxHeight)}, {"waves", s.waves},
                                    {"min", num(lo)},                 {"max", num(hi)}};
    if (s.waves >= 3) {  // how fast the heights fall (a standing wave's decay); fitted when the window has the waves
      const sph::HeightDecay d = sph::heightDecay(time, v, a.from, a.to);
      out["columns"][t.columns[c]]["decay"] = {{"rate", d.rate},     {"rate_error", d.rateError}, {"period", d.period},
                                               {"loss_per_period", d.lossPerPeriod}, {"first_height", d.firstHeight},
                                               {"last_height", d.lastHeight}};
    }
  }
  const std::optional<sph::Scene> sc = analysedScene(a);
  if (!a.reflection.empty()) out["reflection"] = reflection(a, *sc, t);
  if (!a.harmonics.empty()) out["second_harmonic"] = secondHarmonic(a, *sc, t);
  if (a.plateForces) out["plate_forces"] = plateForces(a, *sc, t);
  std::cout << out.dump(2) << "\n";
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << kUsageText;
    return kOk;
  }
  try {
    a = parseArgs(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "sphflume: " << e.what() << "\n" << kUsageText;
    return kUsage;
  }
  if (a.command == "resume") {
    try {
      std::vector<sph::Override> overrides;
      if (a.endTime > 0) overrides.push_back({"run.end_time", nlohmann::json(a.endTime).dump()});
      const sph::Checkpoint c = sph::readCheckpoint((std::filesystem::path(a.scene) / "checkpoint").string());
      const sph::Scene sc = sph::checkpointScene(c, overrides);
      for (const std::string& w : sc.warnings) std::cerr << "sphflume: warning: " << w << "\n";
      if (!a.backendGiven) a.backend.request = c.backend;
      return run(a, sc, &c);
    } catch (const std::exception& e) {  // CheckpointError, or a checkpoint's scene this build rejects
      std::cerr << "sphflume: cannot resume " << a.scene << ": " << e.what() << "\n";
      return kUsage;
    }
  }
  if (a.command == "analyze") {
    try {
      return analyze(a);
    } catch (const std::exception& e) {
      std::cerr << "sphflume: " << e.what() << "\n";
      return kUsage;
    }
  }
  sph::Scene sc;
  try {
    sc = sph::readScene(a.scene, a.overrides);
    for (const std::string& w : sc.warnings) std::cerr << "sphflume: warning: " << w << "\n";
    return a.command == "check" ? check(sc) : run(a, sc);
  } catch (const sph::SceneError& e) {
    std::cerr << "sphflume: " << e.what() << "\n";
    return kUsage;
  } catch (...) {  // check's generation, or a failure outside the run's own handling
    const Outcome o = setupFailure(std::current_exception(), sc);
    std::cerr << "sphflume: " << o.message << "\n";
    return o.code;
  }
}
