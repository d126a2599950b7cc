// SPDX-License-Identifier: BSD-3-Clause
#include "retrieval/GeodesicDistanceMatrix.h"

#include "common/Error.h"
#include "common/Parallel.h"
#include "common/Validate.h"
#include "graph/FarthestPointSampling.h"
#include "graph/ShortestPaths.h"
#include "io/AtomicFile.h"
#include "io/Endian.h"
#include "io/TextFile.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

namespace surfelkit
{
namespace
{
const char* const Who = "Geodesic Distance Matrix";
const char Magic[] = "SurfelKit GDM 1\n";

void checkOptions(const GdmOptions& o)
{
  if (o.ReferenceCount < 2)
  {
    throw Error(std::string(Who) + ": ReferenceCount (M) must be at least 2, got " + std::to_string(o.ReferenceCount) + ".");
  }
  if (o.BinCount < 1 || o.BinCount > 4096)
  {
    throw Error(std::string(Who) + ": BinCount (B) must lie in 1..4096, got " + std::to_string(o.BinCount) + ".");
  }
  if (!(o.HistogramRange > 0) || !std::isfinite(o.HistogramRange))
  {
    throw Error(std::string(Who) + ": HistogramRange must be a positive number.");
  }
  if (!(o.PoissonRadius >= 0) || !std::isfinite(o.PoissonRadius))
  {
    throw Error(std::string(Who) + ": PoissonRadius must be 0 (estimated) or a positive length, got " +
      std::to_string(o.PoissonRadius) + ".");
  }
}

// The surfels of the largest connected component of the graph, with their input ids.
SurfelSet largestComponent(const SurfelView& s, const SurfelGraph& graph, std::vector<std::uint32_t>& ids)
{
  std::vector<std::size_t> size(graph.componentCount(), 0);
  for (std::size_t i = 0; i < s.count; ++i)
  {
    ++size[graph.componentOfInternal(graph.internalId(static_cast<std::uint32_t>(i)))];
  }
  const std::size_t keep = std::max_element(size.begin(), size.end()) - size.begin();
  SurfelSet out;
  for (std::size_t i = 0; i < s.count; ++i)
  {
    if (graph.componentOfInternal(graph.internalId(static_cast<std::uint32_t>(i))) == keep)
    {
      ids.push_back(static_cast<std::uint32_t>(i));
      out.points.insert(out.points.end(), s.points + 3 * i, s.points + 3 * i + 3);
      out.normals.insert(out.normals.end(), s.normals + 3 * i, s.normals + 3 * i + 3);
      out.radii.push_back(s.radii[i]);
    }
  }
  return out;
}

// One surfel per occupied cell of a voxel grid sized for about `limit` cells: the one
// nearest the mean of the cell's centres (lowest id on ties), its radius raised to the
// voxel size so that the thinned disks still overlap. ids receives the input id of each
// kept surfel (ascending, so the result does not depend on the hash order).
SurfelSet thinOnVoxelGrid(const SurfelView& s, std::size_t limit, std::vector<std::uint32_t>& ids)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t i = 0; i < s.count; ++i)
  {
    const Eigen::Vector3d p(s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2]);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  auto keyOf = [&](std::size_t i, double size) {
    std::uint64_t key = 0;
    for (int a = 0; a < 3; ++a)
    {
      key = key * 2097152u + static_cast<std::uint64_t>((s.points[3 * i + a] - lo[a]) / size) % 2097152u;
    }
    return key;
  };
  // The occupied count of a surface grows as 1 / size^2: a few corrections land near limit.
  double size = std::max((hi - lo).norm(), 1e-30) / std::sqrt(double(limit));
  std::unordered_map<std::uint64_t, std::uint32_t> cellOf;
  for (int pass = 0; pass < 4; ++pass)
  {
    cellOf.clear();
    for (std::size_t i = 0; i < s.count; ++i)
    {
      cellOf.emplace(keyOf(i, size), static_cast<std::uint32_t>(cellOf.size()));
    }
    size *= std::sqrt(double(cellOf.size()) / double(limit));
  }
  cellOf.clear();
  std::vector<std::uint32_t> cell(s.count);
  for (std::size_t i = 0; i < s.count; ++i)
  {
    cell[i] = cellOf.emplace(keyOf(i, size), static_cast<std::uint32_t>(cellOf.size())).first->second;
  }
  std::vector<Eigen::Vector3d> mean(cellOf.size(), Eigen::Vector3d::Zero());
  std::vector<double> count(cellOf.size(), 0.0), best(cellOf.size(), std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> chosen(cellOf.size(), 0);
  auto point = [&](std::size_t i) { return Eigen::Vector3d(s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2]); };
  for (std::size_t i = 0; i < s.count; ++i)
  {
    mean[cell[i]] += point(i);
    count[cell[i]] += 1;
  }
  for (std::size_t i = 0; i < s.count; ++i)
  {
    const double d = (point(i) - mean[cell[i]] / count[cell[i]]).squaredNorm();
    if (d < best[cell[i]])
    {
      best[cell[i]] = d;
      chosen[cell[i]] = static_cast<std::uint32_t>(i);
    }
  }
  std::sort(chosen.begin(), chosen.end());
  SurfelSet out;
  for (std::uint32_t i : chosen)
  {
    ids.push_back(i);
    out.points.insert(out.points.end(), s.points + 3 * i, s.points + 3 * i + 3);
    out.normals.insert(out.normals.end(), s.normals + 3 * i, s.normals + 3 * i + 3);
    out.radii.push_back(std::max(s.radii[i], static_cast<float>(size)));
  }
  return out;
}

// Row r of the GDM: one-to-all Dijkstra from reference r, read at every reference.
// Rows are independent, so the two cores each take rows (one single-threaded distance
// field per row scales better than splitting each field between threads, which only
// pays off on graphs of several hundred thousand vertices).
std::vector<double> distanceRows(const SurfelGraph& graph, const std::vector<std::uint32_t>& refs,
  const std::function<void(double)>& progress)
{
  const std::size_t m = refs.size();
  std::vector<double> matrix(m * m);
  parallelItems(
    m,
    [&](std::size_t r) {
      const std::vector<double> d = distanceField(graph, { refs[r] }, 1);
      for (std::size_t c = 0; c < m; ++c)
      {
        matrix[r * m + c] = d[refs[c]];
      }
    },
    progress);
  return matrix;
}

template <class T>
void putLittleEndian(std::ostream& out, T value)
{
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if (!hostIsLittleEndian())
  {
    std::reverse(b, b + sizeof(T));
  }
  out.write(reinterpret_cast<const char*>(b), sizeof(T));
}

template <class T>
T getLittleEndian(std::string_view bytes, std::size_t& at)
{
  unsigned char b[sizeof(T)];
  std::memcpy(b, bytes.data() + at, sizeof(T));
  at += sizeof(T);
  if (!hostIsLittleEndian())
  {
    std::reverse(b, b + sizeof(T));
  }
  T value;
  std::memcpy(&value, b, sizeof(T));
  return value;
}
} // namespace

GdmDescriptor rowHistograms(const std::vector<double>& matrix, int m, int b, double range)
{
  GdmDescriptor d;
  d.ReferenceCount = m;
  d.BinCount = b;
  d.HistogramRange = range;
  d.Histograms.assign(std::size_t(m) * b, 0.f);
  // Entries relative to the mean off-diagonal entry (the matrix sums to 1).
  const double toMean = double(m) * double(m - 1);
  const float share = 1.0f / float(m - 1);
  for (int i = 0; i < m; ++i)
  {
    float* h = d.Histograms.data() + std::size_t(i) * b;
    for (int j = 0; j < m; ++j)
    {
      if (j != i)
      {
        const double x = matrix[std::size_t(i) * m + j] * toMean / range * b;
        h[std::min(b - 1, static_cast<int>(x))] += share;
      }
    }
  }
  return d;
}

GdmResult computeGeodesicDistanceMatrix(
  const SurfelView& input, const GdmOptions& options, const std::function<void(double)>& progress)
{
  requirePoints(input, Who);
  requireNormals(input, Who);
  requireRadii(input, Who);
  checkOptions(options);
  auto report = [&](double f) {
    if (progress)
    {
      progress(f);
    }
  };
  const std::size_t m = static_cast<std::size_t>(options.ReferenceCount);
  if (m > input.count)
  {
    throw Error(std::string(Who) + ": ReferenceCount " + std::to_string(m) + " exceeds the " +
      std::to_string(input.count) + " surfels of the input.");
  }

  GdmResult result;
  // The graph is built on `working`: the input, or its voxel thinning, or the largest
  // component of either; inputIdOf maps its ids back (empty: they are the input's).
  SurfelView working = input;
  SurfelSet thinned, kept;
  std::vector<std::uint32_t> inputIdOf;
  if (options.GraphSurfelLimit > 0 && input.count > options.GraphSurfelLimit)
  {
    thinned = thinOnVoxelGrid(input, options.GraphSurfelLimit, inputIdOf);
    working = thinned.view();
  }
  if (m > working.count)
  {
    throw Error(std::string(Who) + ": ReferenceCount " + std::to_string(m) + " exceeds the " +
      std::to_string(working.count) + " surfels left after thinning; raise GraphSurfelLimit.");
  }
  SurfelGraph graph = SurfelGraph::build(working, options.Graph);
  result.NormalOrientationWarning = normalOrientationWarning(graph);
  if (graph.componentCount() > 1)
  {
    if (!options.LargestComponentOnly)
    {
      const std::string& orientation = result.NormalOrientationWarning;
      throw Error(std::string(Who) + ": the surfel graph (eSIG) of the input has " +
        std::to_string(graph.componentCount()) +
        " connected components, so some geodesic distances are undefined; turn on LargestComponentOnly "
        "or fill the gaps (larger radii or NeighborCount)." +
        (orientation.empty() ? "" : " " + orientation));
    }
    std::vector<std::uint32_t> componentIds;
    kept = largestComponent(working, graph, componentIds);
    if (kept.size() < m)
    {
      throw Error(std::string(Who) + ": the largest connected component has only " + std::to_string(kept.size()) +
        " surfels, fewer than ReferenceCount " + std::to_string(m) + ".");
    }
    for (std::uint32_t& id : componentIds)
    {
      id = inputIdOf.empty() ? id : inputIdOf[id];
    }
    inputIdOf = std::move(componentIds);
    graph = SurfelGraph::build(kept.view(), options.Graph);
  }
  result.SurfelsUsed = graph.vertexCount();
  report(0.1);

  std::vector<std::uint32_t> refs = options.Sampling == ReferenceSampling::DartThrowing
    ? geodesicDartThrowing(graph, m, options.PoissonRadius, options.Seed)
    : farthestPointSampling(graph, m, options.Seed);
  report(0.2);

  std::vector<double> matrix = distanceRows(graph, refs, [&](double f) { report(0.2 + 0.75 * f); });
  // Graph distances are symmetric up to the order of the floating-point sums; averaging
  // makes the matrix exactly symmetric. Then the sum, in a fixed order.
  double sum = 0;
  for (std::size_t i = 0; i < m; ++i)
  {
    matrix[i * m + i] = 0;
    for (std::size_t j = i + 1; j < m; ++j)
    {
      const double v = 0.5 * (matrix[i * m + j] + matrix[j * m + i]);
      matrix[i * m + j] = matrix[j * m + i] = v;
      sum += 2 * v;
    }
  }
  if (!(sum > 0) || !std::isfinite(sum))
  {
    throw Error(std::string(Who) + ": the reference points are all at geodesic distance 0.");
  }
  for (double& v : matrix)
  {
    v /= sum;
  }
  result.Descriptor = rowHistograms(matrix, options.ReferenceCount, options.BinCount, options.HistogramRange);
  result.Matrix = std::move(matrix);
  for (std::uint32_t& r : refs)
  {
    r = inputIdOf.empty() ? r : inputIdOf[r];
    result.ReferencePoints.insert(result.ReferencePoints.end(), input.points + 3 * std::size_t(r),
      input.points + 3 * std::size_t(r) + 3);
  }
  result.ReferenceIds = std::move(refs);
  report(1.0);
  return result;
}

void requireValidDescriptor(const GdmDescriptor& d, const std::string& who)
{
  if (d.ReferenceCount < 2 || d.BinCount < 1)
  {
    throw Error(who + ": a GDM descriptor needs at least 2 rows and 1 bin, got " + std::to_string(d.ReferenceCount) +
      " x " + std::to_string(d.BinCount) + ".");
  }
  if (d.Histograms.size() != std::size_t(d.ReferenceCount) * d.BinCount)
  {
    throw Error(who + ": the descriptor has " + std::to_string(d.Histograms.size()) + " values, expected M x B = " +
      std::to_string(std::size_t(d.ReferenceCount) * d.BinCount) + ".");
  }
  for (float v : d.Histograms)
  {
    if (!(v >= 0) || !std::isfinite(v))
    {
      throw Error(who + ": the descriptor has a negative or non-finite histogram value.");
    }
  }
}

void writeGdmDescriptor(const std::string& path, const GdmDescriptor& d)
{
  requireValidDescriptor(d, "writing " + path);
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(Magic, sizeof(Magic) - 1);
    putLittleEndian<std::uint32_t>(out, static_cast<std::uint32_t>(d.ReferenceCount));
    putLittleEndian<std::uint32_t>(out, static_cast<std::uint32_t>(d.BinCount));
    putLittleEndian<double>(out, d.HistogramRange);
    for (float v : d.Histograms)
    {
      putLittleEndian<float>(out, v);
    }
  });
}

GdmDescriptor readGdmDescriptor(const std::string& path)
{
  return parseGdmDescriptor(readFileContent(path), path);
}

GdmDescriptor parseGdmDescriptor(std::string_view bytes, const std::string& name)
{
  const std::size_t header = sizeof(Magic) - 1 + 4 + 4 + 8;
  if (bytes.size() < header || bytes.compare(0, sizeof(Magic) - 1, Magic) != 0)
  {
    throw Error(name + ": not a SurfelKit GDM descriptor file (bad header).");
  }
  std::size_t at = sizeof(Magic) - 1;
  GdmDescriptor d;
  // In 64 bits, so that corrupt counts cannot wrap the expected size round to the real one.
  const std::uint64_t m = getLittleEndian<std::uint32_t>(bytes, at), b = getLittleEndian<std::uint32_t>(bytes, at);
  d.HistogramRange = getLittleEndian<double>(bytes, at);
  const std::uint64_t values = m * b;
  if (m > std::uint64_t(std::numeric_limits<int>::max()) || b > std::uint64_t(std::numeric_limits<int>::max()) ||
    bytes.size() - header != 4 * values)
  {
    throw Error(name + ": truncated or corrupt GDM descriptor (" + std::to_string(bytes.size()) + " bytes; its header's " +
      std::to_string(m) + " x " + std::to_string(b) + " histogram values need " + std::to_string(header) + " + 4 x " +
      std::to_string(m) + " x " + std::to_string(b) + ").");
  }
  d.ReferenceCount = static_cast<int>(m);
  d.BinCount = static_cast<int>(b);
  d.Histograms.resize(values);
  for (float& v : d.Histograms)
  {
    v = getLittleEndian<float>(bytes, at);
  }
  requireValidDescriptor(d, name);
  return d;
}
} // namespace surfelkit
