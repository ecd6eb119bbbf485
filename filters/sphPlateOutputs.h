// The three outputs of vtkSPHPlatePressure as they fill: the face polylines with Pressure and
// Wet, the profile table and the force table, a sample, a face and a row at a time. Private
// to the filters.
#ifndef sphPlateOutputs_h
#define sphPlateOutputs_h

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"

class vtkPolyData;
class vtkTable;

namespace sphvtk
{

class PlateOutputs
{
public:
  PlateOutputs();

  // A face polyline of plate `plate` in row `row` (face 0 upstream, 1 downstream).
  void BeginFace(int row, int plate, int face, int samples);
  // The next point of the face begun last; pr is NaN where the face is dry.
  void Sample(int row, int plate, int face, double xf, double z, double pr);
  // A row's face positions, forces (N/m) and water levels beside it, upstream then downstream.
  void Row(int row, const double faceX[2], const double force[2], const double level[2]);

  void WriteTo(vtkPolyData* lines, vtkTable* profiles, vtkTable* forces);

private:
  vtkNew<vtkPoints> Points;
  vtkNew<vtkCellArray> Cells;
  vtkNew<vtkDoubleArray> Pressure, Wet;
  vtkNew<vtkIntArray> CellRow, CellPlate, CellFace;
  vtkNew<vtkIntArray> TRow, TPlate, TFace;
  vtkNew<vtkDoubleArray> TX, TZ, TP;
  vtkNew<vtkIntArray> FRow;
  vtkNew<vtkDoubleArray> FXu, FXd, FUp, FDown, FNet, FLu, FLd;
};

} // namespace sphvtk

#endif
