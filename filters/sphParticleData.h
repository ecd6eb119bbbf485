// Particles of a vtkPointSet as the core's sph::ParticleView, with the SPH constants
// (smoothing length, mass, kernel) taken from the filter's properties or, when those are
// left at 0, from the field data the SPH Flume source writes. Private to the filters.
#ifndef sphParticleData_h
#define sphParticleData_h

#include <cstdint>
#include <string>
#include <vector>

#include "sphflume/gauges.hpp"
#include "sphflume/kernels.hpp"

class vtkDataObject;
class vtkFieldData;
class vtkPointSet;
class vtkSPHParticleFilter;

namespace sphvtk
{

// What a filter asks for: array names and constants (0 / empty: from the field data).
struct ParticleSettings
{
  std::string densityArray = "Density";
  std::string pressureArray = "Pressure";
  std::string typeArray = "Type";
  std::string partArray = "Part";
  int fluidType = 0;       // the Type value of fluid particles
  double h = 0.0;          // smoothing length (m)
  double mass = 0.0;       // mass of one particle (kg per metre of width in 2-D)
  int kernel = 0;          // 0: from field data (else Wendland C2), 1: Wendland C2, 2: cubic spline
  double spacing = 0.0;    // particle spacing dp (m)
};

// The settings every filter has (vtkSPHParticleFilter's properties); a filter with more
// (pressure, part, spacing) sets those on top.
ParticleSettings CommonSettings(vtkSPHParticleFilter* filter);

class ParticleData
{
public:
  // Reads the particles; false with a message naming the array or property to set.
  bool Load(vtkPointSet* input, const ParticleSettings& settings, bool needPressure, bool needPart,
    std::string& error);

  // Reads the pressure array after Load(); false with a message.
  bool LoadPressure(vtkPointSet* input, const std::string& name, std::string& error);

  // All particles; isFluid from the Type array (all fluid when there is no Type array).
  sph::ParticleView View() const;
  // The same with isFluid replaced by mask (one byte per particle).
  sph::ParticleView View(const std::vector<uint8_t>& mask) const;

  size_t Count = 0;
  const float* X = nullptr;
  const float* Z = nullptr;
  size_t Stride = 3;
  std::vector<float> Density, Pressure;
  std::vector<uint8_t> Fluid;
  std::vector<long> Type, Part;
  bool HasType = false;
  double H = 0.0, Mass = 0.0, Spacing = 0.0;
  sph::KernelKind Kernel = sph::KernelKind::WendlandC2;

  // From the field data when present: the core's gauge scan range, gauges, part names.
  bool HasGaugeRange = false;
  double GaugeZMin = 0.0, GaugeZMax = 0.0;
  std::vector<std::string> GaugeNames, PartNames, ProbeNames;
  std::vector<double> GaugeX, ProbeX, ProbeZ;
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
  double Time = 0.0;
  bool HasTime = false;

private:
  std::vector<float> XZCopy;
};

// A number from a one-value field array, or fallback.
double FieldNumber(vtkFieldData* fd, const char* name, double fallback);
std::string FieldString(vtkFieldData* fd, const char* name, const std::string& fallback);

// The data time of a data object (DATA_TIME_STEP), or fallback.
double DataTime(vtkDataObject* data, double fallback, bool* has = nullptr);

} // namespace sphvtk

#endif
