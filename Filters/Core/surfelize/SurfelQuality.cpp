// SPDX-License-Identifier: BSD-3-Clause
#include "SurfelQuality.h"

#include "common/Error.h"
#include "common/KdTree.h"
#include "common/Parallel.h"
#include "common/Validate.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <thread>
#include <vector>

namespace surfelkit
{
namespace
{
using Vec3 = Eigen::Vector3d;

Vec3 corner(const PreparedMesh& mesh, std::uint32_t t, int k)
{
  const float* p = mesh.points + 3 * mesh.triangles[t][k];
  return Vec3(p[0], p[1], p[2]);
}

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5):
// written out here because Core has no geometry kernel and the benchmark needs exact
// point-to-mesh distances, not distances to mesh samples.
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct Accumulator
{
  double sum2 = 0.0, max = 0.0;
  std::size_t count = 0;
  void add(double x)
  {
    sum2 += x * x;
    max = std::max(max, x);
    ++count;
  }
  void merge(const Accumulator& o)
  {
    sum2 += o.sum2;
    max = std::max(max, o.max);
    count += o.count;
  }
  double rms() const { return count ? std::sqrt(sum2 / count) : 0.0; }
};

// The disks near a query: nearest distance, its normal, and whether one covers it.
class DiskIndex
{
public:
  DiskIndex(const SurfelSet& s, double tolerance)
    : S(s)
    , Tree(s.points.data(), s.size())
    , Tolerance(tolerance)
  {
    for (float r : s.radii)
    {
      MaxRadius = std::max(MaxRadius, double(r));
    }
  }

  struct Hit
  {
    double distance;
    std::uint32_t disk;
    bool covered;
  };

  Hit query(const float* q) const
  {
    constexpr std::size_t K = 8;
    std::uint32_t ids[K] = {};
    float d2[K];
    const std::size_t found = Tree.knn(q, K, ids, d2);
    Hit hit{ std::numeric_limits<double>::infinity(), ids[0], false };
    for (std::size_t i = 0; i < found; ++i)
    {
      consider(q, ids[i], hit);
    }
    // Any disk nearer than the best so far has its centre within best + r_max.
    const double reach = std::max(hit.distance, Tolerance) + MaxRadius;
    Tree.forEachWithin(q, float(reach * (1 + 1e-6)), [&](std::uint32_t i, float) { consider(q, i, hit); });
    return hit;
  }

private:
  void consider(const float* q, std::uint32_t i, Hit& hit) const
  {
    double inPlane, off;
    const double d = diskDistance(q, S.points.data() + 3 * i, S.normals.data() + 3 * i, S.radii[i], &inPlane, &off);
    if (inPlane <= S.radii[i] && std::abs(off) <= Tolerance)
    {
      hit.covered = true;
    }
    if (d < hit.distance)
    {
      hit.distance = d;
      hit.disk = i;
    }
  }

  const SurfelSet& S;
  KdTree Tree;
  double Tolerance, MaxRadius = 0.0;
};
} // namespace

double diskDistance(const float* q, const float* c, const float* n, float r, double* inPlane, double* offPlane)
{
  double off = 0.0, along2 = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    off += (double(q[k]) - c[k]) * n[k];
    along2 += (double(q[k]) - c[k]) * (double(q[k]) - c[k]);
  }
  const double rho = std::sqrt(std::max(0.0, along2 - off * off));
  if (inPlane)
  {
    *inPlane = rho;
  }
  if (offPlane)
  {
    *offPlane = off;
  }
  return rho <= r ? std::abs(off) : std::hypot(rho - r, off);
}

SurfelQuality measureQuality(const PreparedMesh& mesh, const SurfelSet& surfels, const QualityOptions& o)
{
  const SurfelView view = surfels.view();
  requirePoints(view, "surfel quality");
  requireNormals(view, "surfel quality", "surfelize the mesh first");
  requireRadii(view, "surfel quality", "surfelize the mesh first");
  const double D = mesh.diagonal;
  const DiskIndex disks(surfels, o.OffPlaneTolerance * D);
  std::mt19937_64 random(o.Seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SurfelQuality q;

  // Mesh samples, uniform by area (the sqrt trick for uniform barycentric coordinates).
  std::vector<double> cumulative(mesh.triangles.size());
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    cumulative[t] = (total += mesh.areas[t]);
  }
  std::vector<float> samples(3 * o.Samples);
  std::vector<std::uint32_t> sampleTriangle(o.Samples);
  for (std::size_t i = 0; i < o.Samples; ++i)
  {
    const double pick = unit(random) * total;
    const std::size_t t = std::min<std::size_t>(
      std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(), cumulative.size() - 1);
    const double s = std::sqrt(unit(random)), v = unit(random);
    const Vec3 p = (1 - s) * corner(mesh, t, 0) + s * (1 - v) * corner(mesh, t, 1) + s * v * corner(mesh, t, 2);
    for (int k = 0; k < 3; ++k)
    {
      samples[3 * i + k] = float(p[k]);
    }
    sampleTriangle[i] = static_cast<std::uint32_t>(t);
  }
  const unsigned threads = hardwareThreads();
  std::vector<Accumulator> distance(threads), angle(threads);
  std::vector<std::size_t> covered(threads, 0);
  parallelChunks(o.Samples, [&](std::size_t b, std::size_t e, unsigned th) {
    for (std::size_t i = b; i < e; ++i)
    {
      const DiskIndex::Hit hit = disks.query(&samples[3 * i]);
      covered[th] += hit.covered;
      distance[th].add(hit.distance / D);
      const auto& fn = mesh.normals[sampleTriangle[i]];
      const float* n = surfels.normals.data() + 3 * hit.disk;
      const double cosine = std::abs(fn[0] * n[0] + fn[1] * n[1] + fn[2] * n[2]);
      angle[th].add(std::acos(std::min(1.0, cosine)) * 180.0 / M_PI);
    }
  }, 1024);
  for (unsigned th = 1; th < threads; ++th)
  {
    distance[0].merge(distance[th]);
    angle[0].merge(angle[th]);
    covered[0] += covered[th];
  }
  q.coverage = o.Samples ? double(covered[0]) / double(o.Samples) : 0.0;
  q.sampleRms = distance[0].rms();
  q.sampleMax = distance[0].max;
  q.normalRmsDegrees = angle[0].rms();
  q.normalMaxDegrees = angle[0].max;

  // Surfel centres -> mesh: triangles near a centre have their centroid within the
  // best distance so far plus the largest centroid-to-corner distance.
  std::vector<float> centroids(3 * mesh.triangles.size());
  double reach = 0.0;
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
  {
    const Vec3 c = (corner(mesh, t, 0) + corner(mesh, t, 1) + corner(mesh, t, 2)) / 3.0;
    for (int k = 0; k < 3; ++k)
    {
      centroids[3 * t + k] = float(c[k]);
      reach = std::max(reach, (corner(mesh, t, k) - c).norm());
    }
  }
  const KdTree triangles(centroids.data(), mesh.triangles.size());
  std::vector<std::uint32_t> centres(surfels.size());
  std::iota(centres.begin(), centres.end(), 0u);
  if (centres.size() > o.Samples)
  {
    std::shuffle(centres.begin(), centres.end(), random);
    centres.resize(o.Samples);
  }
  std::vector<Accumulator> centreDistance(threads);
  parallelChunks(centres.size(), [&](std::size_t b, std::size_t e, unsigned th) {
    for (std::size_t i = b; i < e; ++i)
    {
      const float* c = surfels.points.data() + 3 * centres[i];
      const Vec3 p(c[0], c[1], c[2]);
      std::uint32_t nearest;
      float d2;
      triangles.knn(c, 1, &nearest, &d2);
      const auto distanceTo = [&](std::uint32_t t) {
        return (closestOnTriangle(p, corner(mesh, t, 0), corner(mesh, t, 1), corner(mesh, t, 2)) - p).norm();
      };
      double best = distanceTo(nearest);
      triangles.forEachWithin(c, float((best + reach) * (1 + 1e-6)), [&](std::uint32_t t, float) {
        best = std::min(best, distanceTo(t));
      });
      centreDistance[th].add(best / D);
    }
  }, 1024);
  for (unsigned th = 1; th < threads; ++th)
  {
    centreDistance[0].merge(centreDistance[th]);
  }
  q.centreRms = centreDistance[0].rms();
  q.centreMax = centreDistance[0].max;

  // Samples along the preserved edges, uniform by length.
  if (!mesh.featureEdges.empty() && o.FeatureSamples > 0)
  {
    std::vector<double> edgeLength(mesh.featureEdges.size());
    double length = 0.0;
    for (std::size_t i = 0; i < mesh.featureEdges.size(); ++i)
    {
      const float* a = mesh.points + 3 * mesh.featureEdges[i][0];
      const float* b = mesh.points + 3 * mesh.featureEdges[i][1];
      length += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
      edgeLength[i] = length;
    }
    Accumulator feature;
    for (std::size_t i = 0; i < o.FeatureSamples; ++i)
    {
      const std::size_t e = std::min<std::size_t>(
        std::lower_bound(edgeLength.begin(), edgeLength.end(), unit(random) * length) - edgeLength.begin(),
        edgeLength.size() - 1);
      const float* a = mesh.points + 3 * mesh.featureEdges[e][0];
      const float* b = mesh.points + 3 * mesh.featureEdges[e][1];
      const double s = unit(random);
      const float p[3] = { float(a[0] + s * (b[0] - a[0])), float(a[1] + s * (b[1] - a[1])), float(a[2] + s * (b[2] - a[2])) };
      feature.add(disks.query(p).distance / D);
    }
    q.featureSamples = feature.count;
    q.featureRms = feature.rms();
    q.featureMax = feature.max;
  }
  return q;
}
} // namespace surfelkit
