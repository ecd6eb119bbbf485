#include "sphPlateOutputs.h"

#include "vtkCellData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <cmath>
#include <initializer_list>

namespace sphvtk
{
namespace
{
void AddColumns(vtkTable* table, std::initializer_list<vtkAbstractArray*> columns)
{
  for (vtkAbstractArray* c : columns)
  {
    table->AddColumn(c);
  }
}
} // namespace

PlateOutputs::PlateOutputs()
{
  this->Pressure->SetName("Pressure");
  this->Wet->SetName("Wet");
  this->CellRow->SetName("Row");
  this->CellPlate->SetName("Plate");
  this->CellFace->SetName("Face");
  this->TRow->SetName("row");
  this->TPlate->SetName("plate");
  this->TFace->SetName("face");
  this->TX->SetName("x");
  this->TZ->SetName("z");
  this->TP->SetName("pressure");
  this->FRow->SetName("row");
  this->FXu->SetName("x_upstream");
  this->FXd->SetName("x_downstream");
  this->FUp->SetName("force_upstream");
  this->FDown->SetName("force_downstream");
  this->FNet->SetName("net_force");
  this->FLu->SetName("level_upstream");
  this->FLd->SetName("level_downstream");
}

void PlateOutputs::BeginFace(int row, int plate, int face, int samples)
{
  this->Cells->InsertNextCell(samples);
  this->CellRow->InsertNextValue(row);
  this->CellPlate->InsertNextValue(plate);
  this->CellFace->InsertNextValue(face);
}

void PlateOutputs::Sample(int row, int plate, int face, double xf, double z, double pr)
{
  const bool isWet = std::isfinite(pr);
  this->Cells->InsertCellPoint(this->Points->InsertNextPoint(xf, 0.0, z));
  this->Pressure->InsertNextValue(isWet ? pr : 0.0);
  this->Wet->InsertNextValue(isWet ? 1.0 : 0.0);
  this->TRow->InsertNextValue(row);
  this->TPlate->InsertNextValue(plate);
  this->TFace->InsertNextValue(face);
  this->TX->InsertNextValue(xf);
  this->TZ->InsertNextValue(z);
  this->TP->InsertNextValue(pr);
}

void PlateOutputs::Row(int row, const double faceX[2], const double force[2], const double level[2])
{
  this->FRow->InsertNextValue(row);
  this->FXu->InsertNextValue(faceX[0]);
  this->FXd->InsertNextValue(faceX[1]);
  this->FUp->InsertNextValue(force[0]);
  this->FDown->InsertNextValue(force[1]);
  this->FNet->InsertNextValue(force[0] - force[1]);
  this->FLu->InsertNextValue(level[0]);
  this->FLd->InsertNextValue(level[1]);
}

void PlateOutputs::WriteTo(vtkPolyData* lines, vtkTable* profiles, vtkTable* forces)
{
  lines->SetPoints(this->Points);
  lines->SetLines(this->Cells);
  lines->GetPointData()->AddArray(this->Pressure);
  lines->GetPointData()->AddArray(this->Wet);
  lines->GetPointData()->SetActiveScalars("Pressure");
  lines->GetCellData()->AddArray(this->CellRow);
  lines->GetCellData()->AddArray(this->CellPlate);
  lines->GetCellData()->AddArray(this->CellFace);
  AddColumns(profiles, { this->TRow, this->TPlate, this->TFace, this->TX, this->TZ, this->TP });
  AddColumns(forces, { this->FRow, this->FXu, this->FXd, this->FUp, this->FDown, this->FNet, this->FLu, this->FLd });
}

} // namespace sphvtk
