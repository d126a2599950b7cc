// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAnalyticSurfelSource.h"

#include "common/Error.h"
#include "surfaces/AnalyticSurfaces.h"
#include "vtkSurfelKitConversion.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkPolyData.h>

vtkAnalyticSurfelSource::vtkAnalyticSurfelSource()
{
  this->SetNumberOfInputPorts(0);
}

int vtkAnalyticSurfelSource::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  surfelkit::SurfacePerturbation perturbation;
  perturbation.NoiseLevel = this->NoiseLevel;
  perturbation.NormalJitter = this->NormalJitter;
  perturbation.OutlierFraction = this->OutlierFraction;
  perturbation.Seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed));
  try
  {
    surfelkit::SurfelSet surfels;
    this->Generate(perturbation, surfels);
    // The generating triangulation stays in Core: the output is a surfel set of vertex cells.
    surfels.faceOffsets.clear();
    surfels.faceIndices.clear();
    output->ShallowCopy(vtkSurfelKitConversion::ToPolyData(surfels));
  }
  catch (const std::exception& e)
  {
    vtkSurfelKitConversion::ClearOutputs(outputVector);
    vtkErrorMacro(<< vtkSurfelKitConversion::ErrorText(e));
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkAnalyticSurfelSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NoiseLevel: " << this->NoiseLevel << "\n";
  os << indent << "NormalJitter: " << this->NormalJitter << "\n";
  os << indent << "OutlierFraction: " << this->OutlierFraction << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
