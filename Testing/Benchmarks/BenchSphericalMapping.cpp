// SPDX-License-Identifier: BSD-3-Clause
// Dense spherical mapping against the square baseline (issue 5; thesis Tables 3.1/3.2).
//
//   BenchSphericalMapping [--meshes DIR] [--models a,b,...] [--runs METHOD:n,...] [--iterations K] [--validation K]
//                         [--partners K] [--partner-rounds R] [--fold-repair on|off]
//                         [--fold-repair-rounds R] [--cell-weights on|off] [--error-weights on|off]
//                         [--error-samples K] [--seed S] [--split-triangles K] [--bijective on|off] [--bijective-rounds R]
//                         [--quick] [--large] [--huge]
//
// Models: the closed meshes of DIR (libcgal-demo's data/meshes) turned into surfels at
// their vertices (surfelsFromMesh: face-averaged normals, covering radii), skipped with
// the reason when the mesh is not a consistently oriented closed genus-0 mesh, plus
// generated ellipsoids. Per model: RMS mapping error (eq. 3.3, 100 random surfels, the
// same for every run), time and folded fraction (the mapping's FoldedFraction, from the
// faces when the model is a mesh; the neighbour test of foldedSurfels on every model; the
// faces' check: folded faces and the surfels on them) for Dense with n = 10, 50, 100, 150 and
// SquareInterpolated with n = 1000, 2000, 5000 (n clamped to N, reported as n_used).
// --large adds the timing row of a 134,345-surfel ellipsoid (Igea's size; Fibonacci
// points with estimated surfels; with --bijective on also ellipsoid_3_2_1_lattice183, the
// 133,958-vertex mesh of the same ellipsoid), --huge the 1,048,578-surfel ellipsoid (level-9
// sphere scaled), both with Dense n = 100 (or the --runs when given), with the peak
// resident memory of the process.
// --models picks models (mesh names in DIR, ellipsoid_A_B_C_levelL for the ellipsoid of
// semi-axes A/2, B/2, C/2 on the level-L sphere, e.g. ellipsoid_3_2_1_level5, or
// ellipsoid_A_B_C_latticeK for it meshed by the octahedron's edges cut into K, 4 K^2 + 2
// vertices, a mesh of any size between the levels: K = 183 gives 133,958, near Igea's
// 134,345; '' for none); --runs replaces the table (e.g.
// Dense:100,SquareInterpolated:5000). --iterations and --validation set the Dense
// options Iterations and ValidationSampleCount (0: the relaxation unchecked), --partners
// and --partner-rounds PartnerCount and PartnerRounds (step 6; 0: none, for before/after),
// --cell-weights and --error-weights CellWeights and ErrorWeights (steps 3-6), --error-samples
// ErrorSampleCount (|S_r| of eq. 3.3, 100; more partners lower its sampling noise, and change
// the scale D, which is taken from their fields), --seed the Seed (1). --split-triangles K
// splits every mesh triangle into four K times before the surfels are taken at the
// vertices (surfaces/MeshSurfels.h splitTriangles; the model is named MESH_splitK; the generated ellipsoids are
// not split): the thesis' model sizes. --bijective on runs
// the Bijective mode on every model with faces (the meshes, and the generated ellipsoids,
// which then get their triangulation; --bijective-rounds sets BijectiveRounds).
// --mesh-start-rounds sets MeshStartRounds (0: Dense without the mesh start). --quick:
// one small ellipsoid, two runs. Prints one JSON object; progress to stderr.
//
// Model size decides the Dense / SquareInterpolated comparison. The meshes' vertex sets
// have 2,027-37,706 surfels, so SquareInterpolated n = 5000 is the square stress over
// half of camel's and all of homer's, blobby's and the level-5 ellipsoid's surfels (there
// is nothing left to interpolate): the two tie within +-0.0023 (camel: the square stress
// over all 9,770 surfels gives 0.1692, n = 5000 0.1703, Dense n = 100 0.1725). At the
// thesis' sizes (Igea 134,345), seed 1, eq. 3.3 against 100 partners, Dense n = 100 /
// SquareInterpolated n = 5000: bunny00 --split-triangles 1 (150,818 surfels) 0.1778 /
// 0.1849, camel 2 (156,290) 0.2074 / 0.2220, armadillo 1 (104,002) 0.1991 / 0.2003, homer
// 2 (78,850) 0.1586 / 0.1591, blobby 3 (129,602) 0.1335 / 0.1348, the level-7 ellipsoid
// (65,538) 0.1255 / 0.1256, the --large ellipsoid (134,345) 0.11405 / 0.11398. Against
// 1000 partners (--error-samples 1000): the --large ellipsoid 0.11614 / 0.11646, level 7
// 0.12312 / 0.12324, homer 0.15787 / 0.15814, armadillo 0.19682 / 0.19757.
// Seed 1 is not typical of the vertex sets over 5000 surfels: over seeds 1-5 (100
// partners, Dense with its two starts) Dense / S5000 average bunny00 0.1834 / 0.1901 (Dense
// ahead at 5 of 5 seeds), camel 0.1737 / 0.1798 (4 of 5), armadillo 0.1959 / 0.1960 (4 of
// 5); seed 1 is the one where S5000 is ahead on camel and armadillo.
#include "common/Error.h"
#include "graph/SurfelGraph.h"
#include "io/OffIO.h"
#include "mapping/SphericalMapping.h"
#include "normals/EstimateSurfels.h"
#include "surfaces/AnalyticSurfaces.h"
#include "surfaces/MeshSurfels.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace surfelkit;

namespace
{
struct Model
{
  std::string Name;
  SurfelSet Surfels;
  SurfelSet Mesh; // faces for the genus check (empty for point sets)
};

struct Run
{
  SphericalMappingMethod Method;
  int References;
};

double seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Peak resident set of this process (VmHWM), in MiB; -1 where /proc is missing.
double peakMemoryMiB()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind("VmHWM:", 0) == 0)
    {
      std::istringstream row(line.substr(6));
      double kib = 0;
      row >> kib;
      return kib / 1024.0;
    }
  }
  return -1;
}

// The 3:2:1 ellipsoid (semi-axes a, b, c) as a closed mesh of 4 k^2 + 2 vertices: the
// integer points of the octahedron |x| + |y| + |z| = k, each face a triangular grid,
// pushed radially onto the sphere and scaled. Unlike the Loop levels (x4 per level) it
// reaches any size, e.g. the 134 K of the Bijective speed bar with a mesh, which the
// Fibonacci points lack.
SurfelSet latticeEllipsoidMesh(int k, double a, double b, double c)
{
  const long side = 2L * k + 1;
  std::vector<long> id(std::size_t(side * side * side), -1);
  SurfelSet mesh;
  auto vertex = [&](long i, long j, long l) {
    long& v = id[std::size_t(((i + k) * side + (j + k)) * side + (l + k))];
    if (v < 0)
    {
      v = long(mesh.size());
      const double norm = std::sqrt(double(i * i + j * j + l * l));
      mesh.points.push_back(float(a * double(i) / norm));
      mesh.points.push_back(float(b * double(j) / norm));
      mesh.points.push_back(float(c * double(l) / norm));
    }
    return v;
  };
  mesh.faceOffsets.push_back(0);
  auto face = [&](long p, long q, long r, int sx, int sy, int sz) {
    // Outward: the grid triangle's normal along the octant's diagonal (sx, sy, sz).
    const long u[3] = { sx, sy, sz };
    const long* P[3];
    long coords[3][3];
    for (int t = 0; t < 3; ++t)
    {
      const long w = t == 0 ? p : (t == 1 ? q : r);
      for (int d = 0; d < 3; ++d)
      {
        coords[t][d] = (w >> (20 * d)) & 0xfffff;
      }
      P[t] = coords[t];
    }
    long e1[3], e2[3];
    for (int d = 0; d < 3; ++d)
    {
      e1[d] = P[1][d] - P[0][d];
      e2[d] = P[2][d] - P[0][d];
    }
    const long n[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0] };
    // coords are the octant's magnitudes (a, b, c >= 0); its sign flips turn the normal
    // by sx sy sz, so the orientation is right when n . (1,1,1) * sx sy sz > 0.
    const bool outward = (n[0] + n[1] + n[2]) * u[0] * u[1] * u[2] > 0;
    long ids[3];
    for (int t = 0; t < 3; ++t)
    {
      ids[t] = vertex(sx * P[t][0], sy * P[t][1], sz * P[t][2]);
    }
    mesh.faceIndices.push_back(ids[0]);
    mesh.faceIndices.push_back(outward ? ids[1] : ids[2]);
    mesh.faceIndices.push_back(outward ? ids[2] : ids[1]);
    mesh.faceOffsets.push_back(std::int64_t(mesh.faceIndices.size()));
  };
  auto pack = [](long i, long j, long l) { return i | (j << 20) | (l << 40); };
  for (int sx : { 1, -1 })
  {
    for (int sy : { 1, -1 })
    {
      for (int sz : { 1, -1 })
      {
        for (long i = 0; i < k; ++i)
        {
          for (long j = 0; i + j < k; ++j)
          {
            const long l = k - i - j;
            face(pack(i, j, l), pack(i + 1, j, l - 1), pack(i, j + 1, l - 1), sx, sy, sz);
            if (i + j + 2 <= k)
            {
              face(pack(i + 1, j, l - 1), pack(i + 1, j + 1, l - 2), pack(i, j + 1, l - 1), sx, sy, sz);
            }
          }
        }
      }
    }
  }
  return mesh;
}

// N points of a Fibonacci lattice on the sphere, scaled onto the ellipsoid, with
// estimated normals and radii (a point set without faces, as a scan would be).
SurfelSet fibonacciEllipsoid(std::size_t n, double a, double b, double c)
{
  SurfelSet cloud;
  cloud.points.resize(3 * n);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < n; ++i)
  {
    const double z = 1.0 - (2.0 * double(i) + 1.0) / double(n);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * double(i);
    cloud.points[3 * i] = float(a * r * std::cos(phi));
    cloud.points[3 * i + 1] = float(b * r * std::sin(phi));
    cloud.points[3 * i + 2] = float(c * z);
  }
  return estimateSurfels(cloud.view());
}

// s with the characters JSON strings cannot hold as they are escaped.
std::string jsonText(const std::string& s)
{
  std::string out;
  for (char c : s)
  {
    if (c == '"' || c == '\\')
    {
      out += '\\';
    }
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

std::string methodName(SphericalMappingMethod m)
{
  return m == SphericalMappingMethod::Dense ? "Dense" : "SquareInterpolated";
}

int OuterIterations = SphericalMappingOptions().Iterations; // --iterations
int ValidationSamples = SphericalMappingOptions().ValidationSampleCount; // --validation
int Partners = SphericalMappingOptions().PartnerCount; // --partners
int PartnerRounds = SphericalMappingOptions().PartnerRounds; // --partner-rounds
bool CellWeights = SphericalMappingOptions().CellWeights;     // --cell-weights
int ErrorSamples = SphericalMappingOptions().ErrorSampleCount; // --error-samples
std::uint64_t Seed = 1; // --seed
int SplitTimes = 0;     // --split-triangles
bool ErrorWeights = SphericalMappingOptions().ErrorWeights;   // --error-weights
bool FoldRepair = SphericalMappingOptions().FoldRepair; // --fold-repair on|off
int FoldRepairRounds = SphericalMappingOptions().FoldRepairRounds; // --fold-repair-rounds
bool Bijective = SphericalMappingOptions().Bijective; // --bijective on|off
int BijectiveRounds = SphericalMappingOptions().BijectiveRounds; // --bijective-rounds
int MeshStartRounds = SphericalMappingOptions().MeshStartRounds; // --mesh-start-rounds

// One mapping as a JSON object.
std::string runJson(const Model& model, const Run& run)
{
  SphericalMappingOptions options;
  options.Method = run.Method;
  options.Iterations = OuterIterations;
  options.ValidationSampleCount = ValidationSamples;
  options.PartnerCount = Partners;
  options.CellWeights = CellWeights;
  options.ErrorWeights = ErrorWeights;
  options.PartnerRounds = PartnerRounds;
  options.FoldRepair = FoldRepair;
  options.FoldRepairRounds = FoldRepairRounds;
  options.Bijective = Bijective && model.Mesh.faceCount() > 0;
  options.BijectiveRounds = BijectiveRounds;
  options.MeshStartRounds = MeshStartRounds;
  options.ReferenceCount = run.References;
  options.Seed = Seed;
  options.ErrorSampleCount = ErrorSamples;
  MeshFaces faces;
  faces.Offsets = model.Mesh.faceOffsets.data();
  faces.Indices = model.Mesh.faceIndices.data();
  faces.FaceCount = model.Mesh.faceCount();
  const auto t0 = std::chrono::steady_clock::now();
  const SphericalMappingResult r =
    sphericalMapping(model.Surfels.view(), options, {}, faces.FaceCount > 0 ? &faces : nullptr);
  const double total = seconds(t0);
  // The fold measure checked on the faces (the mesh's, or a generated model's own).
  const SurfelSet& faced = model.Mesh.faceCount() > 0 ? model.Mesh : model.Surfels;
  const MeshFaces check{ faced.faceOffsets.data(), faced.faceIndices.data(), faced.faceCount() };
  const FaceFolds folds = check.FaceCount > 0 ? foldedFaces(check, r.SphereCoordinates) : FaceFolds{};
  std::size_t onFolded = 0;
  for (std::uint8_t f : folds.OnFoldedFace)
  {
    onFolded += f;
  }
  // The neighbour test too, which is FoldedFraction's for point sets (r's for meshes is
  // surfels_on_folded_faces). Its graph is built here, after the mapping, for each run:
  // kept for the whole model it would add to the peak memory the timing rows report.
  const std::vector<std::uint8_t> neighbourFolds =
    foldedSurfels(SurfelGraph::build(model.Surfels.view()), model.Surfels.view(), r.SphereCoordinates);
  const double neighbourFolded =
    double(std::count(neighbourFolds.begin(), neighbourFolds.end(), std::uint8_t(1))) / double(neighbourFolds.size());
  std::ostringstream out;
  out.precision(6);
  out << "{\"method\": \"" << methodName(run.Method) << "\", \"n\": " << run.References
      << ", \"n_used\": " << r.References.size() << ", \"rms_mapping_error\": " << r.RMSMappingError
      << ", \"stress\": " << r.Stress << ", \"folded_fraction\": " << r.FoldedFraction
      << ", \"fold_repaired\": " << (r.FoldRepaired ? "true" : "false")
      << ", \"bijective\": " << (r.Bijective ? "true" : "false") << ", \"mesh_start_kept\": " << (r.MeshStartKept ? "true" : "false") << ", \"inverted_triangles\": " << r.InvertedTriangles
      << ", \"joint_attempts\": " << r.BijectiveJointAttempts << ", \"crushed_visits\": " << r.BijectiveCrushedVisits
      << ", \"folded_fraction_before_repair\": " << r.FoldedFractionBeforeRepair
      << ", \"patches_reflected\": " << r.PatchesReflected
      << ", \"folded_face_fraction\": " << (folds.Faces ? double(folds.Folded) / double(folds.Faces) : -1.0)
      << ", \"surfels_on_folded_faces\": " << (folds.Faces ? double(onFolded) / double(r.SphereCoordinates.size() / 3) : -1.0)
      << ", \"neighbour_folded_fraction\": " << neighbourFolded
      << ", \"validation_error\": " << r.ValidationError << ", \"relaxation_rejected\": " << (r.RelaxationRejected ? "true" : "false")
      << ", \"partner_rounds\": " << r.PartnerRoundsKept << ", \"partner_rejected\": " << (r.PartnerRejected ? "true" : "false")
      << ", \"outer_iterations\": " << r.OuterIterations << ", \"cg_iterations\": " << r.ConjugateGradientIterations
      << ", \"seconds\": " << total << ", \"stages\": {";
  for (std::size_t i = 0; i < r.Seconds.size(); ++i)
  {
    out << (i ? ", " : "") << "\"" << r.Seconds[i].first << "\": " << r.Seconds[i].second;
  }
  out << "}}";
  std::fprintf(stderr, "  %s n=%d: rms %.4f, folded %.4f %% (faces %.4f %%), %.2f s, rounds %d%s, partner rounds %d, repair %s (folded before %.4f %%, %zu patches reflected)\n",
    methodName(run.Method).c_str(), run.References, r.RMSMappingError, 100.0 * r.FoldedFraction,
    folds.Faces ? 100.0 * double(folds.Folded) / double(folds.Faces) : -1.0, total, r.OuterIterations,
    r.RelaxationRejected ? " (+1 undone)" : "", r.PartnerRoundsKept, r.FoldRepaired ? "on" : "off",
    100.0 * r.FoldedFractionBeforeRepair, r.PatchesReflected);
  return out.str();
}

std::string modelJson(const Model& model, const std::vector<Run>& runs, bool withMemory)
{
  std::fprintf(stderr, "%s: %zu surfels\n", model.Name.c_str(), model.Surfels.size());
  std::ostringstream out;
  out << "{\"model\": \"" << model.Name << "\", \"surfels\": " << model.Surfels.size() << ", \"runs\": [";
  for (std::size_t i = 0; i < runs.size(); ++i)
  {
    std::string row;
    try
    {
      row = runJson(model, runs[i]);
    }
    catch (const Error& e)
    {
      row = "{\"method\": \"" + methodName(runs[i].Method) + "\", \"n\": " + std::to_string(runs[i].References) +
        ", \"error\": \"" + jsonText(e.what()) + "\"}";
    }
    out << (i ? ",\n      " : "\n      ") << row;
  }
  out << "]";
  if (withMemory)
  {
    out << ", \"peak_resident_mib\": " << peakMemoryMiB();
  }
  out << "}";
  return out.str();
}

std::vector<std::string> split(const std::string& list)
{
  std::vector<std::string> names;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ','))
  {
    if (!name.empty())
    {
      names.push_back(name);
    }
  }
  return names;
}
// ellipsoid_A_B_C_levelL (the level-L sphere scaled) or ellipsoid_A_B_C_latticeK
// (latticeEllipsoidMesh): semi-axes A / 2, B / 2, C / 2, whole numbers.
struct Ellipsoid
{
  double A = 0, B = 0, C = 0;
  int Size = 0;
  bool Lattice = false;
};
bool generatedEllipsoid(const std::string& name, Ellipsoid& e)
{
  int a = 0, b = 0, c = 0, size = 0, used = 0;
  char kind[8] = {};
  if (std::sscanf(name.c_str(), "ellipsoid_%d_%d_%d_%7[a-z]%d%n", &a, &b, &c, kind, &size, &used) != 5 ||
    used != int(name.size()) || a < 1 || b < 1 || c < 1 || size < 0)
  {
    return false;
  }
  const std::string k = kind;
  if (k != "level" && k != "lattice")
  {
    return false;
  }
  e = { 0.5 * a, 0.5 * b, 0.5 * c, size, k == "lattice" };
  return true;
}
} // namespace

int main(int argc, char* argv[])
{
  std::string meshDir;
  std::vector<std::string> names = { "bunny00", "elephant", "cow", "armadillo", "camel", "man", "homer",
    "ellipsoid_3_2_1_level5", "ellipsoid_3_2_1_level6" };
  bool quick = false, large = false, huge = false, runsGiven = false;
  std::vector<Run> runs = { { SphericalMappingMethod::Dense, 10 }, { SphericalMappingMethod::Dense, 50 },
    { SphericalMappingMethod::Dense, 100 }, { SphericalMappingMethod::Dense, 150 },
    { SphericalMappingMethod::SquareInterpolated, 1000 }, { SphericalMappingMethod::SquareInterpolated, 2000 },
    { SphericalMappingMethod::SquareInterpolated, 5000 } };
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--meshes" && i + 1 < argc)
    {
      meshDir = argv[++i];
    }
    else if (a == "--models" && i + 1 < argc)
    {
      names = split(argv[++i]);
    }
    else if (a == "--runs" && i + 1 < argc)
    {
      runs.clear();
      runsGiven = true;
      for (const std::string& item : split(argv[++i]))
      {
        const std::size_t colon = item.find(':');
        const std::string method = item.substr(0, colon);
        runs.push_back({ method == "Dense" ? SphericalMappingMethod::Dense : SphericalMappingMethod::SquareInterpolated,
          colon == std::string::npos ? 100 : std::stoi(item.substr(colon + 1)) });
      }
    }
    else if (a == "--validation" && i + 1 < argc)
    {
      ValidationSamples = std::stoi(argv[++i]);
    }
    else if (a == "--partners" && i + 1 < argc)
    {
      Partners = std::stoi(argv[++i]);
    }
    else if (a == "--partner-rounds" && i + 1 < argc)
    {
      PartnerRounds = std::stoi(argv[++i]);
    }
    else if (a == "--error-samples" && i + 1 < argc)
    {
      ErrorSamples = std::stoi(argv[++i]);
    }
    else if (a == "--seed" && i + 1 < argc)
    {
      Seed = std::stoull(argv[++i]);
    }
    else if (a == "--split-triangles" && i + 1 < argc)
    {
      SplitTimes = std::stoi(argv[++i]);
    }
    else if (a == "--cell-weights" && i + 1 < argc)
    {
      CellWeights = std::string(argv[++i]) == "on";
    }
    else if (a == "--error-weights" && i + 1 < argc)
    {
      ErrorWeights = std::string(argv[++i]) == "on";
    }
    else if (a == "--fold-repair" && i + 1 < argc)
    {
      const std::string m = argv[++i];
      FoldRepair = m == "on";
    }
    else if (a == "--fold-repair-rounds" && i + 1 < argc)
    {
      FoldRepairRounds = std::stoi(argv[++i]);
    }
    else if (a == "--bijective" && i + 1 < argc)
    {
      const std::string m = argv[++i];
      Bijective = m == "on";
    }
    else if (a == "--bijective-rounds" && i + 1 < argc)
    {
      BijectiveRounds = std::stoi(argv[++i]);
    }
    else if (a == "--mesh-start-rounds" && i + 1 < argc)
    {
      MeshStartRounds = std::stoi(argv[++i]);
    }
    else if (a == "--iterations" && i + 1 < argc)
    {
      OuterIterations = std::stoi(argv[++i]);
    }
    else if (a == "--quick")
    {
      quick = true;
    }
    else if (a == "--large")
    {
      large = true;
    }
    else if (a == "--huge")
    {
      huge = true;
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--meshes DIR] [--models a,b,...] [--runs Dense:100,SquareInterpolated:1000,...] [--iterations K] [--validation K] [--partners K] [--partner-rounds R] [--fold-repair on|off] [--fold-repair-rounds R] [--cell-weights on|off] [--error-weights on|off] [--error-samples K] [--seed S] [--split-triangles K] [--bijective on|off] [--bijective-rounds R] [--mesh-start-rounds R] [--quick] [--large] [--huge]\n", argv[0]);
      return 2;
    }
  }
  const std::vector<Run>& table = runs;
  std::vector<std::string> rows, skipped;
  if (quick)
  {
    Model m{ "ellipsoid_1026", makeEllipsoid(4, 1.0, 0.8, 0.6), {} };
    rows.push_back(modelJson(m, { { SphericalMappingMethod::Dense, 10 }, { SphericalMappingMethod::SquareInterpolated, 200 } }, false));
  }
  else
  {
    for (const std::string& name : names)
    {
      Ellipsoid e;
      if (generatedEllipsoid(name, e) && e.Lattice)
      {
        Model m{ name, {}, latticeEllipsoidMesh(e.Size, e.A, e.B, e.C) };
        m.Surfels = surfelsFromMesh(m.Mesh);
        rows.push_back(modelJson(m, table, false));
      }
      else if (generatedEllipsoid(name, e))
      {
        Model m{ name, makeEllipsoid(e.Size, e.A, e.B, e.C), {} };
        if (Bijective)
        {
          m.Mesh = m.Surfels; // its triangulation: the bijective mode needs it
        }
        rows.push_back(modelJson(m, table, false));
      }
      else if (!meshDir.empty())
      {
        const std::string path = meshDir + "/" + name + ".off";
        try
        {
          Model m{ name, {}, readOff(path) };
          if (SplitTimes > 0)
          {
            m.Name += "_split" + std::to_string(SplitTimes);
            m.Mesh = splitTriangles(std::move(m.Mesh), SplitTimes);
          }
          MeshFaces faces{ m.Mesh.faceOffsets.data(), m.Mesh.faceIndices.data(), m.Mesh.faceCount() };
          const MeshTopology t = meshTopology(m.Mesh.size(), faces);
          // The face check of the fold measure needs consistently oriented faces.
          if (t.EulerCharacteristic != 2 || t.BoundaryEdges || t.NonManifoldEdges || t.MisorientedEdges)
          {
            skipped.push_back("{\"model\": \"" + name + "\", \"reason\": \"Euler characteristic " +
              std::to_string(t.EulerCharacteristic) + ", " + std::to_string(t.BoundaryEdges) + " boundary edges, " +
              std::to_string(t.NonManifoldEdges) + " non-manifold edges, " + std::to_string(t.MisorientedEdges) +
              " misoriented edges: not a consistently oriented closed genus-0 mesh\"}");
            std::fprintf(stderr, "%s skipped: chi %lld, %zu boundary edges\n", name.c_str(),
              static_cast<long long>(t.EulerCharacteristic), t.BoundaryEdges);
            continue;
          }
          m.Surfels = surfelsFromMesh(m.Mesh);
          SurfelGraph::build(m.Surfels.view()); // throws for what the eSIG refuses (duplicate points)
          rows.push_back(modelJson(m, table, false));
        }
        catch (const Error& e)
        {
          skipped.push_back("{\"model\": \"" + name + "\", \"reason\": \"" + jsonText(e.what()) + "\"}");
        }
      }
    }
  }
  std::vector<std::string> timing;
  // The timing rows run Dense n = 100, or the --runs when given.
  const std::vector<Run> dense100 =
    runsGiven ? runs : std::vector<Run>{ { SphericalMappingMethod::Dense, 100 } };
  if (large)
  {
    Model m{ "fibonacci_ellipsoid_134345", fibonacciEllipsoid(134345, 1.5, 1.0, 0.5), {} };
    timing.push_back(modelJson(m, dense100, true));
    if (Bijective)
    {
      // The same size as a mesh, for the Bijective mode (which needs faces).
      Model meshed{ "ellipsoid_3_2_1_lattice183", {}, latticeEllipsoidMesh(183, 1.5, 1.0, 0.5) };
      meshed.Surfels = surfelsFromMesh(meshed.Mesh);
      timing.push_back(modelJson(meshed, dense100, true));
    }
  }
  if (huge)
  {
    Model m{ "ellipsoid_1048578", makeEllipsoid(9, 1.5, 1.0, 0.5), {} };
    timing.push_back(modelJson(m, dense100, true));
  }
  auto list = [](const std::vector<std::string>& items) {
    std::string s;
    for (std::size_t i = 0; i < items.size(); ++i)
    {
      s += (i ? ",\n    " : "\n    ") + items[i];
    }
    return s;
  };
  std::printf("{\"benchmark\": \"spherical_mapping\", \"seed\": %llu, \"error_samples\": %d,\n"
              "  \"notes\": \"rms_mapping_error is eq. 3.3 against the eSIG's shortest-path distances (the ones both methods "
              "fit), not exact geodesics\",\n  \"models\": [%s],\n"
              "  \"skipped\": [%s],\n  \"timing\": [%s]}\n",
    (unsigned long long)Seed, ErrorSamples, list(rows).c_str(), list(skipped).c_str(), list(timing).c_str());
  return 0;
}
