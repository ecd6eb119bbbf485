#include "outcome.hpp"

#include <filesystem>
#include <new>
#include <sstream>

#include "sphflume/generate.hpp"
#include "sphflume/run_errors.hpp"
#include "sphflume/simulation.hpp"

namespace sph::cli {

namespace {

// std::bad_alloc says nothing of the size: the scene's own estimate does.
std::string hostMemoryMessage(const Scene& sc) {
  const SizeEstimate e = estimateSize(sc);
  std::ostringstream s;
  s.precision(3);
  s << "out of memory on the CPU: the scene's about " << e.particles << " particles need about " << e.hostBytes / 1048576.0
    << " MiB (" << kHostBytesPerParticle << " B each) and an allocation failed (other jobs, a ulimit or too little memory). "
    << "Free memory or use a coarser dp: memory grows as 1/dp^2, so dp = " << sc.dp * 1.42 << " needs half";
  return s.str();
}

Outcome internal(const std::string& what) {
  return {kInternal, "internal error", "internal error (a bug in sphflume, please report it with the scene): " + what};
}

}  // namespace

Outcome setupFailure(const std::exception_ptr& error, const Scene& scene) {
  try {
    std::rethrow_exception(error);
  } catch (const std::invalid_argument& e) {  // a command-line choice the backend factory rejects
    return {kUsage, "bad command line", e.what()};
  } catch (const std::bad_alloc&) {
    return {kOutOfMemory, "out of memory", hostMemoryMessage(scene)};
  } catch (const OutOfDeviceMemory& e) {
    return {kOutOfMemory, "out of memory", e.what()};
  } catch (const std::logic_error& e) {
    return internal(e.what());
  } catch (const std::exception& e) {
    return {kBackend, "backend unavailable", std::string("backend unavailable: ") + e.what()};
  } catch (...) {
    return internal("an exception that is not a std::exception");
  }
}

Outcome runFailure(const std::exception_ptr& error, const Scene& scene) {
  try {
    std::rethrow_exception(error);
  } catch (const RunError& e) {
    return {kUnstable, "unstable", e.what()};
  } catch (const Interrupted& e) {
    return {kInterrupted, "interrupted", e.what()};
  } catch (const OutputError& e) {
    return {kOutput, "output failed", e.what()};
  } catch (const std::filesystem::filesystem_error& e) {
    return {kOutput, "output failed", e.what()};
  } catch (const std::bad_alloc&) {
    return {kOutOfMemory, "out of memory", hostMemoryMessage(scene)};
  } catch (const OutOfDeviceMemory& e) {
    return {kOutOfMemory, "out of memory", e.what()};
  } catch (const BackendError& e) {
    return {kBackendFailed, "backend failed", std::string("the backend failed during the run: ") + e.what()};
  } catch (const std::exception& e) {
    return internal(e.what());
  } catch (...) {
    return internal("an exception that is not a std::exception");
  }
}

}  // namespace sph::cli
