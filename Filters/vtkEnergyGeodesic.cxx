// SPDX-License-Identifier: BSD-3-Clause
#include "vtkEnergyGeodesic.h"

#include "vtkSurfelKitConversion.h"

#include "common/Error.h"
#include "common/Validate.h"
#include "geodesics/GeodesicSolver.h"
#include "graph/SurfelGraph.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cstdio>
#include <string>
#include <utility>

vtkStandardNewMacro(vtkEnergyGeodesic);

namespace
{
const char* const Who = "Energy Geodesic";

// Polylines with their per-path arrays, filled path by path and then moved into a
// vtkPolyData: the same layout serves the geodesics and the initial paths.
struct PolylineBuilder
{
  vtkNew<vtkPoints> Points;
  vtkNew<vtkCellArray> Lines;
  vtkNew<vtkDoubleArray> Length;

  PolylineBuilder()
  {
    this->Points->SetDataTypeToDouble(); // paths leave the float surfel centres
    this->Length->SetName("Length");
  }

  void add(const std::vector<Eigen::Vector3d>& path, double length)
  {
    this->Lines->InsertNextCell(static_cast<vtkIdType>(path.size()));
    for (const Eigen::Vector3d& p : path)
    {
      this->Lines->InsertCellPoint(this->Points->InsertNextPoint(p.x(), p.y(), p.z()));
    }
    this->Length->InsertNextValue(length);
  }

  // Length goes to the field data (the documented path contract, one tuple per path)
  // and to the cell data (so paths can be coloured by it).
  void fill(vtkPolyData* output)
  {
    output->SetPoints(this->Points);
    output->SetLines(this->Lines);
    output->GetFieldData()->AddArray(this->Length);
    output->GetCellData()->AddArray(this->Length);
  }
};

void checkId(vtkIdType id, vtkIdType count, const char* which)
{
  if (id < 0 || id >= count)
  {
    throw surfelkit::Error(std::string(which) + " id " + std::to_string(id) + " is out of range: the input has " +
      std::to_string(count) + " surfels (ids 0.." + std::to_string(count - 1) + ").");
  }
}
} // namespace

vtkEnergyGeodesic::vtkEnergyGeodesic()
{
  this->SetNumberOfOutputPorts(2);
  // One source of truth for the defaults: Core's options.
  const surfelkit::GeodesicOptions defaults;
  this->Alpha = defaults.Alpha;
  this->Beta = defaults.Beta;
  this->SurfaceModel = defaults.Surface == surfelkit::SurfaceModel::MLS ? MLS : SURFELS;
  this->Method = defaults.Method == surfelkit::GeodesicMethod::HoferPottmann ? HOFER_POTTMANN : ENERGY;
  this->Tolerance = defaults.Tolerance;
  this->MaxIterations = defaults.MaxIterations;
  this->CurvatureThreshold = defaults.CurvatureThreshold;
  this->DistanceThreshold = defaults.DistanceThreshold;
  this->MultiResolution = defaults.MultiResolution;
  this->MaxRefinements = defaults.MaxRefinements;
  this->MlsBandwidth = defaults.Mls.BandwidthFactor;
  this->MlsFit = defaults.Mls.Fit == surfelkit::MlsFit::Plane ? MLS_PLANE : MLS_SPHERE;
  this->NoiseThreshold = defaults.NoiseThreshold;
  this->NoiseBandwidth = defaults.DenoiseBandwidth;
  this->CurvedDisks = defaults.CurvedDisks;
  this->PenaltyRounds = defaults.PenaltyRounds;
  this->PenaltyGrowth = defaults.PenaltyGrowth;
}

vtkEnergyGeodesic::~vtkEnergyGeodesic() = default;

void vtkEnergyGeodesic::AddIdPair(vtkIdType start, vtkIdType end)
{
  this->IdPairs.push_back(start);
  this->IdPairs.push_back(end);
  this->Modified();
}

void vtkEnergyGeodesic::AddIdPairId(vtkIdType id)
{
  this->IdPairs.push_back(id);
  this->Modified();
}

void vtkEnergyGeodesic::RemoveAllIdPairs()
{
  if (!this->IdPairs.empty())
  {
    this->IdPairs.clear();
    this->Modified();
  }
}

int vtkEnergyGeodesic::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* initialOutput = vtkPolyData::GetData(outputVector, 1);

  surfelkit::GeodesicOptions options;
  options.Alpha = this->Alpha;
  options.Beta = this->Beta;
  options.Surface = this->SurfaceModel == MLS ? surfelkit::SurfaceModel::MLS : surfelkit::SurfaceModel::Surfels;
  options.Method =
    this->Method == HOFER_POTTMANN ? surfelkit::GeodesicMethod::HoferPottmann : surfelkit::GeodesicMethod::Energy;
  options.Tolerance = this->Tolerance;
  options.MaxIterations = this->MaxIterations;
  options.CurvatureThreshold = this->CurvatureThreshold;
  options.DistanceThreshold = this->DistanceThreshold;
  options.MultiResolution = this->MultiResolution;
  options.MaxRefinements = this->MaxRefinements;
  options.Mls.BandwidthFactor = this->MlsBandwidth;
  options.Mls.Fit = this->MlsFit == MLS_PLANE ? surfelkit::MlsFit::Plane : surfelkit::MlsFit::Sphere;
  options.NoiseThreshold = this->NoiseThreshold;
  options.DenoiseBandwidth = this->NoiseBandwidth;
  options.CurvedDisks = this->CurvedDisks;
  options.PenaltyRounds = this->PenaltyRounds;
  options.PenaltyGrowth = this->PenaltyGrowth;

  try
  {
    vtkSurfelKitConversion::RequireChoice("SurfaceModel", this->SurfaceModel, { "Surfels", "MLS" });
    vtkSurfelKitConversion::RequireChoice("Method", this->Method, { "Energy", "Hofer-Pottmann" });
    vtkSurfelKitConversion::RequireChoice("MlsFit", this->MlsFit, { "Sphere", "Plane" });
    if (this->IdPairs.size() % 2 != 0)
    {
      throw surfelkit::Error("IdPairs holds " + std::to_string(this->IdPairs.size()) +
        " ids, an odd number: give them as start, end pairs (s0 e0 s1 e1 ...).");
    }
    std::vector<std::pair<vtkIdType, vtkIdType>> pairs;
    if (this->IdPairs.empty())
    {
      pairs.emplace_back(this->StartId, this->EndId);
    }
    for (std::size_t i = 0; i + 1 < this->IdPairs.size(); i += 2)
    {
      pairs.emplace_back(this->IdPairs[i], this->IdPairs[i + 1]);
    }

    vtkSurfelKitConversion::BorrowedSurfels surfels;
    vtkSurfelKitConversion::Borrow(input, surfels);
    surfelkit::requirePoints(surfels.View, Who);
    surfelkit::requireNormals(surfels.View, Who);
    surfelkit::requireRadii(surfels.View, Who);
    // Ids are checked here, before the narrowing to Core's 32-bit ids could wrap a
    // negative or huge id into a valid one, and before the (costly) solver is built.
    const vtkIdType n = input->GetNumberOfPoints();
    for (const auto& [start, end] : pairs)
    {
      checkId(start, n, "start");
      checkId(end, n, "end");
    }

    // The eSIG, kd-tree and MLS surface depend only on the input and the options,
    // which are fixed during this update: build them once for all pairs. A Surfel Graph
    // upstream (its EdgeCount field matching its line cells) gives the eSIG; other
    // polylines (scan lines, say) are no surfel graph, and paths on them would detour.
    std::vector<std::uint32_t> graphEdges;
    vtkDataArray* edgeCount = input->GetFieldData() ? input->GetFieldData()->GetArray("EdgeCount") : nullptr;
    if (edgeCount && edgeCount->GetNumberOfTuples() == 1 && input->GetLines() &&
      edgeCount->GetTuple1(0) == double(input->GetLines()->GetNumberOfCells()))
    {
      graphEdges = vtkSurfelKitConversion::LineEdges(input);
    }
    surfelkit::GeodesicSolver solver(surfels.View, options, &graphEdges);
    const std::string stiff = surfelkit::stiffPenaltyWarning(options);
    if (!stiff.empty())
    {
      vtkWarningMacro(<< stiff);
    }
    const std::string orientation = surfelkit::normalOrientationWarning(solver.graph());
    if (!orientation.empty())
    {
      vtkWarningMacro(<< orientation);
    }
    if (options.Surface == surfelkit::SurfaceModel::Surfels && options.Method == surfelkit::GeodesicMethod::Energy)
    {
      const std::string small = surfelkit::smallRadiusWarning(solver.graph(), surfels.View);
      if (!small.empty())
      {
        vtkWarningMacro(<< small);
      }
    }
    const double setupShare = 0.1;
    this->UpdateProgress(setupShare);

    PolylineBuilder geodesics, initial;
    vtkNew<vtkDoubleArray> initialLength;
    initialLength->SetName("InitialLength");
    vtkNew<vtkIntArray> iterations;
    iterations->SetName("Iterations");
    vtkNew<vtkUnsignedCharArray> converged;
    converged->SetName("Converged");
    vtkNew<vtkUnsignedCharArray> leftSurface;
    leftSurface->SetName("LeftSurface");
    vtkNew<vtkIdTypeArray> startIds, endIds;
    startIds->SetName("StartId");
    endIds->SetName("EndId");

    // The eSIG path runs on the surfels, within a few percent of the geodesic, or shorter
    // where it cuts across a gap; a minimised path far longer than it has been led off the
    // surface (measured on libcgal-demo's blobby.xyz with SurfaceModel MLS: 15 times
    // before points outside the MLS support were pulled back, 2.7 times before the noise
    // averaging (PCA-plane normals), 1.05-1.08 times now; the surfels' and HP's paths
    // 1.2 and 1.3 times).
    constexpr double SuspectRatio = 1.5;
    std::size_t suspect = 0, left = 0;
    vtkIdType leftStart = 0, leftEnd = 0;
    double worstRatio = 0;
    vtkIdType worstStart = 0, worstEnd = 0;
    // The pairs run on every core (GeodesicSolver::solveAll); progress and ParaView's
    // abort button are served from this thread. An aborted batch keeps the paths before
    // the first one not done.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ids;
    for (const auto& [start, end] : pairs)
    {
      ids.emplace_back(static_cast<std::uint32_t>(start), static_cast<std::uint32_t>(end));
    }
    const std::vector<surfelkit::GeodesicResult> results = solver.solveAll(ids, [&](std::size_t done) {
      this->UpdateProgress(setupShare + (1.0 - setupShare) * double(done) / double(pairs.size()));
      return !this->GetAbortExecute();
    });
    for (std::size_t k = 0; k < results.size(); ++k)
    {
      const auto [start, end] = pairs[k];
      const surfelkit::GeodesicResult& result = results[k];
      geodesics.add(result.Path, result.Length);
      const double ratio = result.InitialLength > 0 ? result.Length / result.InitialLength : 1.0;
      if (ratio > SuspectRatio)
      {
        ++suspect;
        if (ratio > worstRatio)
        {
          worstRatio = ratio;
          worstStart = start;
          worstEnd = end;
        }
      }
      initial.add(result.InitialPath, result.InitialLength);
      initialLength->InsertNextValue(result.InitialLength);
      iterations->InsertNextValue(result.Iterations);
      converged->InsertNextValue(result.Converged ? 1 : 0);
      leftSurface->InsertNextValue(result.LeftSurface ? 1 : 0);
      if (result.LeftSurface && left++ == 0)
      {
        leftStart = start;
        leftEnd = end;
      }
      startIds->InsertNextValue(start);
      endIds->InsertNextValue(end);
    }

    if (suspect > 0)
    {
      char worst[32];
      std::snprintf(worst, sizeof worst, "%.2f", worstRatio);
      vtkWarningMacro(<< suspect << " of " << pairs.size() << " paths came out more than " << SuspectRatio
                      << " times as long as their eSIG initial path (the worst " << worst << " times, between "
                      << worstStart << " and " << worstEnd << "): the surface model led the minimisation away "
                      << "from the surfels. Compare with another SurfaceModel or Method.");
    }
    if (left > 0)
    {
      vtkWarningMacro(<< left << " of " << pairs.size() << " paths (the first between " << leftStart << " and "
                      << leftEnd << ") left the surface when minimised, across a gap between two sheets or "
                      << "through a thin part, and were minimised again in pieces between the vertices of "
                      << "their eSIG path (cell array LeftSurface): those are longer than the geodesic by up to "
                      << "the eSIG path's own error. Denser surfels across the thin part help.");
    }
    geodesics.fill(output);
    output->GetFieldData()->AddArray(initialLength);
    output->GetCellData()->AddArray(initialLength);
    output->GetCellData()->AddArray(iterations);
    output->GetCellData()->AddArray(converged);
    output->GetCellData()->AddArray(leftSurface);
    output->GetCellData()->AddArray(startIds);
    output->GetCellData()->AddArray(endIds);
    initial.fill(initialOutput);
  }
  catch (const std::exception& error)
  {
    vtkSurfelKitConversion::ClearOutputs(outputVector);
    vtkErrorMacro(<< vtkSurfelKitConversion::ErrorText(Who, error));
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkEnergyGeodesic::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StartId: " << this->StartId << "\n";
  os << indent << "EndId: " << this->EndId << "\n";
  os << indent << "IdPairs:";
  for (std::size_t i = 0; i + 1 < this->IdPairs.size(); i += 2)
  {
    os << " (" << this->IdPairs[i] << ", " << this->IdPairs[i + 1] << ")";
  }
  if (this->IdPairs.size() % 2 != 0)
  {
    os << " " << this->IdPairs.back() << " (unpaired)";
  }
  os << "\n" << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "Beta: " << this->Beta << "\n";
  os << indent << "SurfaceModel: " << (this->SurfaceModel == MLS ? "MLS" : "Surfels") << "\n";
  os << indent << "Method: " << (this->Method == HOFER_POTTMANN ? "Hofer-Pottmann" : "Energy") << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "CurvatureThreshold: " << this->CurvatureThreshold << "\n";
  os << indent << "DistanceThreshold: " << this->DistanceThreshold << "\n";
  os << indent << "MultiResolution: " << this->MultiResolution << "\n";
  os << indent << "MaxRefinements: " << this->MaxRefinements << "\n";
  os << indent << "MlsBandwidth: " << this->MlsBandwidth << "\n";
  os << indent << "MlsFit: " << (this->MlsFit == MLS_PLANE ? "Plane" : "Sphere") << "\n";
  os << indent << "NoiseThreshold: " << this->NoiseThreshold << "\n";
  os << indent << "NoiseBandwidth: " << this->NoiseBandwidth << "\n";
  os << indent << "CurvedDisks: " << (this->CurvedDisks ? "on" : "off") << "\n";
  os << indent << "PenaltyRounds: " << this->PenaltyRounds << "\n";
  os << indent << "PenaltyGrowth: " << this->PenaltyGrowth << "\n";
}
