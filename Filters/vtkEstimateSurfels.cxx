// SPDX-License-Identifier: BSD-3-Clause
#include "vtkEstimateSurfels.h"

#include "common/Error.h"
#include "normals/EstimateSurfels.h"
#include "vtkSurfelKitConversion.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPolyData.h>

#include <cstring>

vtkStandardNewMacro(vtkEstimateSurfels);

int vtkEstimateSurfels::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkEstimateSurfels::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);

  // The bridge reads polydata; any point set shares its points with a bare one.
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(input ? input->GetPoints() : nullptr);

  surfelkit::EstimateSurfelsOptions options;
  options.NeighborCount = this->NeighborCount;
  options.Fit = this->NormalFit == PLANE ? surfelkit::NormalFit::Plane : surfelkit::NormalFit::Quadric;
  options.RadiusNeighbor = this->RadiusNeighbor;
  options.OrientOutward = this->OrientOutward;
  surfelkit::SurfelSet surfels;
  surfelkit::EstimateSurfelsReport measured;
  try
  {
    vtkSurfelKitConversion::RequireChoice("NormalFit", this->NormalFit, { "Plane", "Quadric" });
    vtkSurfelKitConversion::BorrowedSurfels borrowed;
    vtkSurfelKitConversion::Borrow(cloud, borrowed);
    surfels =
      surfelkit::estimateSurfels(borrowed.View, options, [this](double f) { this->UpdateProgress(f); }, &measured);
    surfels.fieldValues = { { "NeighborCountUsed", double(measured.NeighborCountUsed) },
      { "MedianThickness", measured.MedianThickness } };
    output->ShallowCopy(vtkSurfelKitConversion::ToPolyData(surfels));
  }
  catch (const std::exception& e)
  {
    vtkSurfelKitConversion::ClearOutputs(outputVector);
    vtkErrorMacro(<< vtkSurfelKitConversion::ErrorText(e));
    return 0;
  }
  if (!measured.Warning.empty())
  {
    vtkWarningMacro(<< measured.Warning);
  }

  // Keep what the input carried, except what this filter replaces.
  vtkPointData* in = input->GetPointData();
  vtkPointData* out = output->GetPointData();
  for (int a = 0; a < in->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = in->GetAbstractArray(a);
    const char* name = array->GetName();
    if (!name || !std::strcmp(name, "Normals") || !std::strcmp(name, "Radius") || array == in->GetNormals())
    {
      continue;
    }
    out->AddArray(array);
  }
  if (vtkDataArray* scalars = in->GetScalars())
  {
    if (scalars->GetName() && out->GetArray(scalars->GetName()))
    {
      out->SetActiveScalars(scalars->GetName());
    }
  }
  // The input's field data too (the points are the same, so e.g. Surfelize Mesh's record
  // of its mesh still holds), but for this filter's own arrays.
  if (vtkFieldData* fields = input->GetFieldData())
  {
    for (int a = 0; a < fields->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* array = fields->GetAbstractArray(a);
      if (array && array->GetName() && !output->GetFieldData()->GetAbstractArray(array->GetName()))
      {
        output->GetFieldData()->AddArray(array);
      }
    }
  }
  return 1;
}

void vtkEstimateSurfels::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NeighborCount: " << this->NeighborCount << "\n";
  os << indent << "NormalFit: " << (this->NormalFit == PLANE ? "Plane" : "Quadric") << "\n";
  os << indent << "RadiusNeighbor: " << this->RadiusNeighbor << "\n";
  os << indent << "OrientOutward: " << (this->OrientOutward ? "on" : "off") << "\n";
}
