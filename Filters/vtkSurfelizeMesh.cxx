// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfelizeMesh.h"

#include "common/Error.h"
#include "io/Color.h"
#include "surfelize/Surfelizer.h"
#include "vtkSurfelKitConversion.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSurfelizeMesh);

namespace
{
// Face colours from cell data, by the rule of point colours (vtkSurfelKitConversion):
// the array named 'RGB', else unsigned-char scalars; integer arrays as 0..255, floating
// point ones as 0..1. Polygons are the cells after the vertices and lines.
std::vector<std::uint8_t> FaceColors(vtkPolyData* mesh)
{
  vtkCellData* cd = mesh->GetCellData();
  vtkDataArray* rgb = cd->GetArray("RGB");
  if (!rgb && cd->GetScalars() && cd->GetScalars()->GetDataType() == VTK_UNSIGNED_CHAR)
  {
    rgb = cd->GetScalars();
  }
  std::vector<std::uint8_t> colors;
  const int components = rgb ? rgb->GetNumberOfComponents() : 0;
  if (!rgb || (rgb != cd->GetArray("RGB") && components != 3 && components != 4))
  {
    return colors; // none, or unsigned-char scalars that are labels, not colours
  }
  if (components != 3 && components != 4)
  {
    throw surfelkit::Error("the colour cell array '" + std::string(rgb->GetName() ? rgb->GetName() : "RGB") +
      "' has " + std::to_string(components) + " components, expected 3 (RGB) or 4 (RGBA)");
  }
  if (rgb->GetNumberOfTuples() != mesh->GetNumberOfCells())
  {
    throw surfelkit::Error("the colour cell array has " + std::to_string(rgb->GetNumberOfTuples()) +
      " tuples, but the mesh has " + std::to_string(mesh->GetNumberOfCells()) + " cells");
  }
  const bool unitRange = rgb->GetDataType() == VTK_FLOAT || rgb->GetDataType() == VTK_DOUBLE;
  const vtkIdType first = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
  const vtkIdType polys = mesh->GetNumberOfPolys();
  colors.resize(3 * static_cast<std::size_t>(polys));
  for (vtkIdType f = 0; f < polys; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      colors[3 * f + c] = surfelkit::colorByte(rgb->GetComponent(first + f, c), unitRange);
    }
  }
  return colors;
}
} // namespace

int vtkSurfelizeMesh::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkSurfelizeMesh::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);

  // Core fan-triangulates polygons itself. Strips go through vtkTriangleFilter here, not
  // through CollectFaces, so that each of their triangles keeps its strip's cell colour.
  vtkSmartPointer<vtkPolyData> mesh = input;
  if (input && input->GetNumberOfStrips() > 0)
  {
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(input);
    triangles->PassVertsOff();
    triangles->PassLinesOff();
    triangles->Update();
    mesh = triangles->GetOutput();
  }

  surfelkit::SurfelizeOptions options;
  options.CreaseAngle = this->CreaseAngle;
  options.FlatnessThreshold = this->FlatnessThreshold;
  options.OverEdgeError = this->OverEdgeError;
  options.MinRadius = this->RadiusRange[0];
  options.MaxRadius = this->RadiusRange[1];
  options.UseTargetCount = this->SpacingMode == TARGET_COUNT;
  options.LatticeSpacing = this->LatticeSpacing;
  options.TargetCount = static_cast<std::size_t>(this->TargetCount); // under 1 is refused below
  surfelkit::SurfelizeResult result;
  try
  {
    vtkSurfelKitConversion::RequireChoice("SpacingMode", this->SpacingMode, { "Spacing", "TargetCount" });
    if (this->SpacingMode == TARGET_COUNT && this->TargetCount < 1)
    {
      throw surfelkit::Error("TargetCount must be at least 1, got " + std::to_string(this->TargetCount));
    }
    // Unsigned-char point scalars count as colours (the suite's rule) only when they
    // have 3 or 4 components: a one-component label must not fail the conversion.
    vtkNew<vtkPolyData> shallow;
    shallow->ShallowCopy(mesh);
    vtkPointData* pd = shallow->GetPointData();
    vtkDataArray* scalars = pd->GetScalars();
    if (!pd->GetArray("RGB") && scalars && scalars->GetNumberOfComponents() != 3 &&
      scalars->GetNumberOfComponents() != 4)
    {
      pd->SetActiveAttribute(-1, vtkDataSetAttributes::SCALARS);
    }
    surfelkit::SurfelSet set;
    vtkSurfelKitConversion::ToSurfelSet(shallow, set);
    const std::vector<std::uint8_t> faceColors = set.hasColors() ? std::vector<std::uint8_t>() : FaceColors(mesh);
    surfelkit::MeshView view = surfelkit::meshView(set);
    view.faceColors = faceColors.empty() ? nullptr : faceColors.data();
    result = surfelkit::surfelize(view, options, [this](double f) { this->UpdateProgress(f); });
  }
  catch (const std::exception& e)
  {
    vtkSurfelKitConversion::ClearOutputs(outputVector);
    vtkErrorMacro(<< vtkSurfelKitConversion::ErrorText(e));
    return 0;
  }
  if (options.UseTargetCount &&
    std::abs(double(result.surfels.size()) - double(this->TargetCount)) > 0.1 * double(this->TargetCount))
  {
    // The properties are fractions of the diagonal, the field data absolute: both here.
    std::ostringstream spacing;
    spacing << result.latticeSpacing << " (" << result.latticeSpacing / result.diagonal
            << " of the bounding-box diagonal)";
    if (double(result.surfels.size()) > double(this->TargetCount))
    {
      std::ostringstream relaxed;
      if (result.featureRelaxation > 1)
      {
        relaxed << " even with OverEdgeError and RadiusRange[1] scaled up " << result.featureRelaxation << " times";
      }
      vtkWarningMacro(<< "TargetCount " << this->TargetCount << " not met: " << result.surfels.size()
                      << " surfels at lattice spacing " << spacing.str() << relaxed.str()
                      << ". The crease and boundary rows need " << result.featureSurfels
                      << " surfels, and every triangle smaller than a lattice pixel that no vertex disk holds (the "
                      << "mesh curved or noisy within FlatnessThreshold there) one, which sets a floor (a larger "
                      << "CreaseAngle needs fewer rows, a larger FlatnessThreshold more vertex disks).");
    }
    else
    {
      vtkWarningMacro(<< "TargetCount " << this->TargetCount << " not met: " << result.surfels.size()
                      << " surfels at the finest lattice spacing " << spacing.str()
                      << " (lattice radius RadiusRange[0]; a smaller RadiusRange[0] allows more)");
    }
  }
  result.surfels.fieldValues = { { "LatticeSpacing", result.latticeSpacing },
    { "OverEdgeErrorUsed", result.overEdgeError }, { "MaxRadiusUsed", result.maxRadius },
    { "FeatureRelaxation", result.featureRelaxation }, { "CreaseEdges", double(result.creaseEdges) },
    { "BoundaryEdges", double(result.boundaryEdges) }, { "NonManifoldEdges", double(result.nonManifoldEdges) },
    { "EulerCharacteristic", double(result.eulerCharacteristic) }, { "MeshComponents", double(result.components) },
    { "SurfelCount", double(result.surfels.size()) } };
  try
  {
    output->ShallowCopy(vtkSurfelKitConversion::ToPolyData(result.surfels));
  }
  catch (const std::exception& e)
  {
    vtkSurfelKitConversion::ClearOutputs(outputVector);
    vtkErrorMacro(<< vtkSurfelKitConversion::ErrorText(e));
    return 0;
  }
  return 1;
}

void vtkSurfelizeMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CreaseAngle: " << this->CreaseAngle << "\n";
  os << indent << "FlatnessThreshold: " << this->FlatnessThreshold << "\n";
  os << indent << "OverEdgeError: " << this->OverEdgeError << "\n";
  os << indent << "RadiusRange: " << this->RadiusRange[0] << " " << this->RadiusRange[1] << "\n";
  os << indent << "SpacingMode: " << (this->SpacingMode == TARGET_COUNT ? "TargetCount" : "Spacing") << "\n";
  os << indent << "LatticeSpacing: " << this->LatticeSpacing << "\n";
  os << indent << "TargetCount: " << this->TargetCount << "\n";
}
