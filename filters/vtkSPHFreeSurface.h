/**
 * @class   vtkSPHFreeSurface
 * @brief   the free-surface line of 2-D SPH particles (x-z plane)
 *
 * The particles are interpolated onto a regular x-z grid with vtkSPHInterpolator and the
 * scene's kernel (Wendland C2 or cubic spline, 2-D normalisation, smoothing length h):
 * the Shepard sum sum_j (m_j / rho_j) W_ij of all particles is the volume fraction, and
 * the Shepard-normalised fluid indicator is the fluid share (fluid / all). The free
 * surface is the contour VolumeFraction = ContourValue (default 1/2, the level the wave
 * gauges use) where the fluid share is at least MinimumFluidShare, which removes the
 * outer edges of walls and dry wall faces.
 *
 * Output 0 (vtkPolyData): the free-surface polylines at (x, 0, z).
 * Output 1 (vtkImageData): the grid (x-z plane, y = 0) with point arrays VolumeFraction
 * and FluidShare, for probing and contouring the particles as a field.
 *
 * Array names, the fluid Type value and the SPH constants: vtkSPHParticleFilter.
 */

#ifndef vtkSPHFreeSurface_h
#define vtkSPHFreeSurface_h

#include "SPHFlumeFiltersModule.h" // for export macro
#include "vtkSPHParticleFilter.h"

class vtkPolyData;

class SPHFLUMEFILTERS_EXPORT vtkSPHFreeSurface : public vtkSPHParticleFilter
{
public:
  static vtkSPHFreeSurface* New();
  vtkTypeMacro(vtkSPHFreeSurface, vtkSPHParticleFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Grid spacing as a fraction of the smoothing length. Default 0.25.
   */
  vtkSetClampMacro(GridSpacingFactor, double, 0.01, 10.0);
  vtkGetMacro(GridSpacingFactor, double);
  ///@}

  ///@{
  /**
   * The volume fraction of the surface. Default 0.5.
   */
  vtkSetClampMacro(ContourValue, double, 0.0, 1.0);
  vtkGetMacro(ContourValue, double);
  ///@}

  ///@{
  /**
   * Keep the surface only where the fluid share is at least this. Default 0.5.
   */
  vtkSetClampMacro(MinimumFluidShare, double, 0.0, 1.0);
  vtkGetMacro(MinimumFluidShare, double);
  ///@}

  ///@{
  /**
   * Keep the surface only where the volume fraction 2h into its air side is at most this.
   * Default 0.25; 1 keeps every contour.
   */
  vtkSetClampMacro(MaximumAirSideFraction, double, 0.0, 1.0);
  vtkGetMacro(MaximumAirSideFraction, double);
  ///@}

  /**
   * Output 0, the free surface.
   */
  vtkPolyData* GetOutput();

protected:
  vtkSPHFreeSurface();
  ~vtkSPHFreeSurface() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double GridSpacingFactor;
  double ContourValue;
  double MinimumFluidShare;
  double MaximumAirSideFraction;

private:
  vtkSPHFreeSurface(const vtkSPHFreeSurface&) = delete;
  void operator=(const vtkSPHFreeSurface&) = delete;
};

#endif
