// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGeodesicDistanceMatrix.h"

#include "vtkGDMDescriptorBridge.h"
#include "vtkSurfelKitConversion.h"

#include "common/Error.h"
#include "retrieval/GeodesicDistanceMatrix.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTable.h>

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkGeodesicDistanceMatrix);

namespace
{
const char* const Who = "Geodesic Distance Matrix";
} // namespace

vtkGeodesicDistanceMatrix::vtkGeodesicDistanceMatrix()
{
  this->SetNumberOfOutputPorts(3);
  // One source of truth for the defaults: Core's options.
  const surfelkit::GdmOptions defaults;
  this->ReferenceCount = defaults.ReferenceCount;
  this->BinCount = defaults.BinCount;
  this->Seed = static_cast<int>(defaults.Seed);
  this->Sampling = defaults.Sampling == surfelkit::ReferenceSampling::DartThrowing ? DART_THROWING : FARTHEST_POINT;
  this->PoissonRadius = defaults.PoissonRadius;
  this->HistogramRange = defaults.HistogramRange;
  this->GraphSurfelLimit = static_cast<int>(defaults.GraphSurfelLimit);
  this->NeighborCount = defaults.Graph.NeighborCount;
  this->LargestComponentOnly = defaults.LargestComponentOnly;
}

vtkGeodesicDistanceMatrix::~vtkGeodesicDistanceMatrix()
{
  this->SetDescriptorFileName(nullptr);
}

int vtkGeodesicDistanceMatrix::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  if (port == 2)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkImageData");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkGeodesicDistanceMatrix::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The matrix image is M x M (dart throwing also returns exactly M points).
  const int extent[6] = { 0, this->ReferenceCount - 1, 0, this->ReferenceCount - 1, 0, 0 };
  outputVector->GetInformationObject(2)->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

int vtkGeodesicDistanceMatrix::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  const vtkMTimeType now = std::max(this->GetMTime(), input ? input->GetMTime() : 0);
  if (now == this->FailedAt)
  {
    // The same inputs and properties as the failure just reported; VTK has passed the
    // input's field data on again.
    vtkSurfelKitConversion::ClearOutputs(outputVector);
    return 0;
  }
  vtkPolyData* points = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  vtkImageData* image = vtkImageData::GetData(outputVector, 2);
  surfelkit::GdmOptions options;
  options.ReferenceCount = this->ReferenceCount;
  options.BinCount = this->BinCount;
  options.Seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed));
  options.Sampling =
    this->Sampling == DART_THROWING ? surfelkit::ReferenceSampling::DartThrowing : surfelkit::ReferenceSampling::FarthestPoint;
  options.PoissonRadius = this->PoissonRadius;
  options.HistogramRange = this->HistogramRange;
  options.GraphSurfelLimit = static_cast<std::size_t>(this->GraphSurfelLimit); // checked below
  options.Graph.NeighborCount = this->NeighborCount;
  options.LargestComponentOnly = this->LargestComponentOnly;
  try
  {
    vtkSurfelKitConversion::RequireChoice("Sampling", this->Sampling, { "Farthest Point", "Dart Throwing" });
    if (this->GraphSurfelLimit < 0)
    {
      throw surfelkit::Error("GraphSurfelLimit must be 0 (never thin) or a surfel count, got " +
        std::to_string(this->GraphSurfelLimit));
    }
    const surfelkit::GdmResult result =
      vtkGDMDescriptorBridge::Compute(input, options, [this](double f) { this->UpdateProgress(0.99 * f); });
    if (!result.NormalOrientationWarning.empty())
    {
      vtkWarningMacro(<< result.NormalOrientationWarning);
    }
    const int m = static_cast<int>(result.ReferenceIds.size());

    vtkNew<vtkPoints> refPoints;
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName("SurfelId");
    vtkNew<vtkIntArray> order;
    order->SetName("SamplingOrder");
    for (int i = 0; i < m; ++i)
    {
      const float* p = result.ReferencePoints.data() + 3 * i;
      refPoints->InsertNextPoint(p[0], p[1], p[2]);
      const std::uint32_t id = result.ReferenceIds[i];
      ids->InsertNextValue(id == vtkGDMDescriptorBridge::NoInputId ? vtkIdType(-1) : vtkIdType(id));
      order->InsertNextValue(i);
    }
    points->SetPoints(refPoints);
    points->GetPointData()->AddArray(ids);
    points->GetPointData()->AddArray(order);
    vtkSurfelKitConversion::AddVertexCells(points);

    vtkGDMDescriptorBridge::ToTable(result.Descriptor, table);

    image->SetExtent(0, m - 1, 0, m - 1, 0, 0);
    vtkNew<vtkDoubleArray> gdm;
    gdm->SetName("GDM");
    gdm->SetNumberOfValues(vtkIdType(m) * m);
    for (vtkIdType k = 0; k < vtkIdType(m) * m; ++k)
    {
      gdm->SetValue(k, result.Matrix[k]);
    }
    image->GetPointData()->SetScalars(gdm);

    if (this->DescriptorFileName && *this->DescriptorFileName)
    {
      surfelkit::writeGdmDescriptor(this->DescriptorFileName, result.Descriptor);
    }
  }
  catch (const std::exception& error)
  {
    vtkSurfelKitConversion::ClearOutputs(outputVector);
    vtkErrorMacro(<< vtkSurfelKitConversion::ErrorText(Who, error));
    this->FailedAt = now;
    return 0;
  }
  this->FailedAt = 0;
  this->UpdateProgress(1.0);
  return 1;
}

void vtkGeodesicDistanceMatrix::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ReferenceCount: " << this->ReferenceCount << "\n";
  os << indent << "BinCount: " << this->BinCount << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Sampling: " << (this->Sampling == DART_THROWING ? "DartThrowing" : "FarthestPoint") << "\n";
  os << indent << "PoissonRadius: " << this->PoissonRadius << "\n";
  os << indent << "HistogramRange: " << this->HistogramRange << "\n";
  os << indent << "GraphSurfelLimit: " << this->GraphSurfelLimit << "\n";
  os << indent << "NeighborCount: " << this->NeighborCount << "\n";
  os << indent << "LargestComponentOnly: " << this->LargestComponentOnly << "\n";
  os << indent << "DescriptorFileName: " << (this->DescriptorFileName ? this->DescriptorFileName : "(none)") << "\n";
}
