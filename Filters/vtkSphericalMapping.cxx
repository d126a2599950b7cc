// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSphericalMapping.h"

#include "vtkSurfelKitConversion.h"

#include "common/Error.h"
#include "mapping/SphericalMapping.h"
#include "surfaces/MeshSurfels.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSphericalMapping);

namespace
{
const char* const Who = "Spherical Mapping";
// Fewer references than this let the map come out mirrored in parts (see the fold warning).
constexpr int FewReferences = 10;

void addFieldValue(vtkPolyData* output, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  output->GetFieldData()->AddArray(array);
}

// The topology Surfelize Mesh records of the mesh it sampled, when the field data holds
// it and still describes these points (its SurfelCount is theirs; a filter that drops
// or adds points keeps field data as it was).
surfelkit::SourceMeshTopology SourceMeshTopology(vtkPolyData* input)
{
  surfelkit::SourceMeshTopology t;
  vtkFieldData* fd = input->GetFieldData();
  double value[5];
  const char* names[5] = { "SurfelCount", "EulerCharacteristic", "MeshComponents", "BoundaryEdges", "NonManifoldEdges" };
  for (int k = 0; k < 5; ++k)
  {
    vtkDataArray* a = fd ? fd->GetArray(names[k]) : nullptr;
    if (!a || a->GetNumberOfTuples() != 1 || a->GetNumberOfComponents() != 1)
    {
      return t;
    }
    value[k] = a->GetTuple1(0);
    if (!(std::abs(value[k]) < 1e15) || value[k] != std::round(value[k]) || (k != 1 && value[k] < 0))
    {
      return t;
    }
  }
  if (value[0] != double(input->GetNumberOfPoints()))
  {
    return t;
  }
  t.Known = true;
  t.EulerCharacteristic = static_cast<std::int64_t>(value[1]);
  t.Components = static_cast<std::size_t>(value[2]);
  t.BoundaryEdges = static_cast<std::size_t>(value[3]);
  t.NonManifoldEdges = static_cast<std::size_t>(value[4]);
  return t;
}
} // namespace

vtkSphericalMapping::vtkSphericalMapping()
{
  this->SetNumberOfOutputPorts(2);
  // One source of truth for the defaults: Core's options.
  const surfelkit::SphericalMappingOptions defaults;
  this->ReferenceCount = defaults.ReferenceCount;
  this->Seed = static_cast<int>(defaults.Seed);
  this->Method = defaults.Method == surfelkit::SphericalMappingMethod::SquareInterpolated ? SQUARE_INTERPOLATED : DENSE;
  this->Iterations = defaults.Iterations;
  this->Tolerance = defaults.Tolerance;
  this->FoldRepair = defaults.FoldRepair;
  this->Bijective = defaults.Bijective;
  this->BijectiveRounds = defaults.BijectiveRounds;
  this->MeshStartRounds = defaults.MeshStartRounds;
}

vtkSphericalMapping::~vtkSphericalMapping() = default;

int vtkSphericalMapping::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* sphereOutput = vtkPolyData::GetData(outputVector, 1);

  surfelkit::SphericalMappingOptions options;
  options.ReferenceCount = this->ReferenceCount;
  options.Seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed));
  options.Method = this->Method == SQUARE_INTERPOLATED ? surfelkit::SphericalMappingMethod::SquareInterpolated
                                                       : surfelkit::SphericalMappingMethod::Dense;
  options.Iterations = this->Iterations;
  options.Tolerance = this->Tolerance;
  options.FoldRepair = this->FoldRepair;
  options.Bijective = this->Bijective;
  options.BijectiveRounds = this->BijectiveRounds;
  options.MeshStartRounds = this->MeshStartRounds;

  surfelkit::SphericalMappingResult result;
  surfelkit::SurfelSet derived; // the vertex surfels of a mesh without Normals or Radius
  bool mesh = false;
  try
  {
    vtkSurfelKitConversion::RequireChoice("Method", this->Method, { "Dense", "Square Interpolated" });
    vtkSurfelKitConversion::BorrowedSurfels surfels;
    vtkSurfelKitConversion::Borrow(input, surfels);
    std::vector<std::int64_t> offsets, indices;
    vtkSurfelKitConversion::CollectFaces(input, offsets, indices);
    surfelkit::MeshFaces faces{ offsets.data(), indices.data(), offsets.empty() ? 0 : offsets.size() - 1 };
    mesh = faces.FaceCount > 0;
    if (mesh && (!surfels.View.normals || !surfels.View.radii))
    {
      // A bare mesh (an OFF file as read): surfels at its vertices, from its faces, so
      // that it can be mapped as it is, with the exact mesh checks and Bijective.
      surfelkit::SurfelSet faced;
      faced.points.assign(surfels.View.points, surfels.View.points + 3 * surfels.View.count);
      faced.faceOffsets = offsets;
      faced.faceIndices = indices;
      derived = surfelkit::surfelsFromMesh(faced);
      surfels.View = derived.view();
    }
    if (!mesh)
    {
      options.SourceMesh = SourceMeshTopology(input);
    }
    result = surfelkit::sphericalMapping(
      surfels.View, options, [this](double f) { this->UpdateProgress(0.98 * f); }, faces.FaceCount ? &faces : nullptr);
  }
  catch (const std::exception& error)
  {
    // Core's messages name the filter; the conversion's do not.
    vtkSurfelKitConversion::ClearOutputs(outputVector);
    vtkErrorMacro(<< vtkSurfelKitConversion::ErrorText(Who, error));
    return 0;
  }

  if (!result.NormalOrientationWarning.empty())
  {
    vtkWarningMacro(<< result.NormalOrientationWarning);
  }
  if (!result.GapWarning.empty())
  {
    vtkWarningMacro(<< result.GapWarning);
  }
  if (!result.HandleWarning.empty())
  {
    vtkWarningMacro(<< result.HandleWarning);
  }
  auto coordinates =
    vtkSurfelKitConversion::NewPointArray<vtkDoubleArray>("SphereCoordinates", 3, result.SphereCoordinates);
  auto error = vtkSurfelKitConversion::NewPointArray<vtkFloatArray>("MappingError", 1, result.MappingError);
  auto folded = vtkSurfelKitConversion::NewPointArray<vtkUnsignedCharArray>("Folded", 1, result.Folded);
  if (result.FoldedFraction > 0.01)
  {
    // The figure is the bar for smooth closed models; a folded map cannot be
    // resampled on the sphere as it stands (compression), so the user hears of it.
    char percent[32];
    std::snprintf(percent, sizeof percent, "%.1f", 100.0 * result.FoldedFraction);
    if (result.Bijective)
    {
      vtkWarningMacro(<< "The map folds " << percent << " % of the surfels (point array Folded marks them) although "
                      << "Bijective was on: " << result.InvertedTriangles << " faces stayed turned over.");
    }
    else if (result.References.size() < std::size_t(FewReferences))
    {
      // Measured (Dense, seeds 0-2): the level-5 sphere folds 50 % with 4 references and
      // none with 5; the 3:2:1 ellipsoid 35-48 % with 4, 11-21 % with 5, none with 6-10.
      vtkWarningMacro(<< "The map folds " << percent << " % of the surfels (point array Folded marks them). With "
                      << result.References.size() << " references a surfel's distances to them fit its mirror "
                      << "image almost as well as itself (4 references of a sphere lie on one great circle, which "
                      << "fits it exactly), so parts come out mirrored; give ReferenceCount " << FewReferences
                      << " or more (the default is 100)"
                      << (mesh ? ", or turn Bijective on (Method Dense) for a map without folds." : "."));
    }
    else
    {
      const char* remedy = mesh ? (this->Method == DENSE ? "turn Bijective on" : "use Method Dense with Bijective on")
                                : "give a mesh (surfels with their polygons), Method Dense, Bijective on";
      vtkWarningMacro(<< "The map folds " << percent << " % of the surfels (point array Folded marks them). The "
                      << "stress optimum folds elongated parts (limbs, ears, spheroids from an axis ratio of about "
                      << "3); for a fold-free map, " << remedy << "."
                      << (mesh ? "" : " A handle folds the map too, and the point-set handle test can miss one."));
    }
  }
  vtkNew<vtkIdTypeArray> references;
  references->SetName("ReferenceIds");
  for (std::uint32_t id : result.References)
  {
    references->InsertNextValue(id);
  }
  for (vtkPolyData* out : { output, sphereOutput })
  {
    out->ShallowCopy(input);
    out->GetPointData()->AddArray(coordinates);
    out->GetPointData()->AddArray(error);
    out->GetPointData()->AddArray(folded);
    addFieldValue(out, "RMSMappingError", result.RMSMappingError);
    addFieldValue(out, "Stress", result.Stress);
    addFieldValue(out, "FoldedFraction", result.FoldedFraction);
    addFieldValue(out, "DistanceScale", result.DistanceScale);
    addFieldValue(out, "MeshStartKept", result.MeshStartKept ? 1.0 : 0.0);
    out->GetFieldData()->AddArray(references);
  }
  if (derived.size() > 0)
  {
    // The surfels that were mapped, for showing the mesh as surfels too.
    using Conversion = vtkSurfelKitConversion;
    output->GetPointData()->SetNormals(Conversion::NewPointArray<vtkFloatArray>("Normals", 3, derived.normals));
    output->GetPointData()->AddArray(Conversion::NewPointArray<vtkFloatArray>("Radius", 1, derived.radii));
  }
  output->GetPointData()->SetActiveScalars("MappingError");

  // The sphere view: centres on the sphere, radial normals, radii in sphere units
  // (DistanceScale spans half a great circle).
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  sphereOutput->SetPoints(points);
  auto normals = vtkSurfelKitConversion::NewPointArray<vtkFloatArray>("Normals", 3, result.SphereCoordinates);
  sphereOutput->GetPointData()->SetNormals(normals);
  if (vtkDataArray* radius = output->GetPointData()->GetArray("Radius"))
  {
    vtkNew<vtkFloatArray> scaled;
    scaled->SetName("Radius");
    scaled->SetNumberOfTuples(radius->GetNumberOfTuples());
    const double scale = M_PI / result.DistanceScale;
    for (vtkIdType i = 0; i < radius->GetNumberOfTuples(); ++i)
    {
      scaled->SetValue(i, static_cast<float>(scale * radius->GetComponent(i, 0)));
    }
    sphereOutput->GetPointData()->AddArray(scaled);
  }
  sphereOutput->GetPointData()->SetActiveScalars("MappingError");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSphericalMapping::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ReferenceCount: " << this->ReferenceCount << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Method: " << (this->Method == SQUARE_INTERPOLATED ? "SquareInterpolated" : "Dense") << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "FoldRepair: " << (this->FoldRepair ? "on" : "off") << "\n";
  os << indent << "Bijective: " << (this->Bijective ? "on" : "off") << "\n";
  os << indent << "BijectiveRounds: " << this->BijectiveRounds << "\n";
  os << indent << "MeshStartRounds: " << this->MeshStartRounds << "\n";
}
