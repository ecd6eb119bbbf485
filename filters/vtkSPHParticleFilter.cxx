#include "vtkSPHParticleFilter.h"

#include "vtkDemandDrivenPipeline.h"
#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkSPHParticleFilter::vtkSPHParticleFilter()
  : DensityArrayName(nullptr)
  , TypeArrayName(nullptr)
  , FluidType(0)
  , SmoothingLength(0.0)
  , ParticleMass(0.0)
  , Kernel(0)
{
  this->SetNumberOfInputPorts(1);
  this->SetDensityArrayName("Density");
  this->SetTypeArrayName("Type");
}

vtkSPHParticleFilter::~vtkSPHParticleFilter()
{
  this->SetDensityArrayName(nullptr);
  this->SetTypeArrayName(nullptr);
}

void vtkSPHParticleFilter::SetInputData(vtkDataObject* input)
{
  this->SetInputDataInternal(0, input);
}

// The passes of the pipeline that the filters take part in, as vtkPolyDataAlgorithm and
// vtkTableAlgorithm route them.
vtkTypeBool vtkSPHParticleFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inputVector, outputVector);
  }
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    return this->RequestUpdateExtent(request, inputVector, outputVector);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    return this->RequestInformation(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkSPHParticleFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkSPHParticleFilter::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1;
}

int vtkSPHParticleFilter::RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1;
}

void vtkSPHParticleFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DensityArrayName: " << (this->DensityArrayName ? this->DensityArrayName : "") << "\n";
  os << indent << "TypeArrayName: " << (this->TypeArrayName ? this->TypeArrayName : "") << "\n";
  os << indent << "FluidType: " << this->FluidType << "\n";
  os << indent << "SmoothingLength: " << this->SmoothingLength << "\n";
  os << indent << "ParticleMass: " << this->ParticleMass << "\n";
  os << indent << "Kernel: " << this->Kernel << "\n";
}
