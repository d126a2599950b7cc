// SPDX-License-Identifier: BSD-3-Clause
#include "mapping/BijectiveRefinement.h"

#include "common/Error.h"
#include "common/Parallel.h"
#include "surfaces/Polygons.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <string>

namespace surfelkit
{
namespace
{
const char* const Who = "Spherical Mapping (Bijective)";
using Triangle = std::array<std::uint32_t, 3>;
constexpr std::size_t ReferenceTerms = 4096;

std::vector<Triangle> triangles(const BijectiveProblem& p)
{
  if (!p.Points || !p.FaceOffsets || !p.FaceIndices || p.FaceCount == 0)
  {
    throw Error(std::string(Who) +
      ": the bijective mapping needs the faces of a mesh (its fold-free start and its orientation check are "
      "defined on triangles); the input is a point set. Map a mesh, or switch Bijective off.");
  }
  std::vector<Triangle> t;
  t.reserve(p.FaceCount * 2);
  std::vector<std::array<int, 3>> local;
  for (std::size_t f = 0; f < p.FaceCount; ++f)
  {
    const std::int64_t b = p.FaceOffsets[f], e = p.FaceOffsets[f + 1];
    if (e - b < 3)
    {
      throw Error(std::string(Who) + ": face " + std::to_string(f) + " has fewer than 3 vertices.");
    }
    for (std::int64_t k = b; k < e; ++k)
    {
      if (p.FaceIndices[k] < 0 || std::size_t(p.FaceIndices[k]) >= p.N)
      {
        throw Error(std::string(Who) + ": face " + std::to_string(f) + " has a vertex index out of range.");
      }
    }
    // A concave polygon's fan has triangles turned against the face, which no map can
    // keep positive.
    polygonTriangles(p.Points, p.FaceIndices + b, static_cast<int>(e - b), local);
    for (const std::array<int, 3>& l : local)
    {
      t.push_back({ std::uint32_t(p.FaceIndices[b + l[0]]), std::uint32_t(p.FaceIndices[b + l[1]]),
        std::uint32_t(p.FaceIndices[b + l[2]]) });
    }
  }
  return t;
}

// det(a, b, c) = a . (b x c): positive when the spherical triangle abc turns
// counter-clockwise seen from outside (the sign of the foldedFaces test).
double det3(const SpherePoint& a, const SpherePoint& b, const SpherePoint& c)
{
  return a.dot(b.cross(c));
}

// Per vertex, the other two vertices of each incident triangle in the triangle's turning
// order, so that det(x_v, x_p, x_q) is that triangle's orientation.
struct Incidence
{
  std::vector<std::size_t> Offsets; // N + 1
  std::vector<std::array<std::uint32_t, 2>> Others;
  std::vector<std::uint32_t> Faces; // the triangle of each entry of Others
};
Incidence incidence(const std::vector<Triangle>& t, std::size_t N)
{
  Incidence inc;
  inc.Offsets.assign(N + 1, 0);
  for (const Triangle& tri : t)
  {
    for (std::uint32_t v : tri)
    {
      ++inc.Offsets[v + 1];
    }
  }
  for (std::size_t v = 0; v < N; ++v)
  {
    inc.Offsets[v + 1] += inc.Offsets[v];
  }
  inc.Others.resize(inc.Offsets[N]);
  inc.Faces.resize(inc.Offsets[N]);
  std::vector<std::size_t> fill(inc.Offsets.begin(), inc.Offsets.end() - 1);
  for (std::size_t f = 0; f < t.size(); ++f)
  {
    const Triangle& tri = t[f];
    for (int c = 0; c < 3; ++c)
    {
      inc.Faces[fill[tri[c]]] = std::uint32_t(f);
      inc.Others[fill[tri[c]]++] = {tri[(c + 1) % 3], tri[(c + 2) % 3]};
    }
  }
  return inc;
}

// Mesh neighbours (sharing a triangle), sorted, CSR.
struct Adjacency
{
  std::vector<std::size_t> Offsets;
  std::vector<std::uint32_t> Ids;
};
Adjacency adjacency(const Incidence& inc, std::size_t N)
{
  Adjacency adj;
  adj.Offsets.assign(N + 1, 0);
  std::vector<std::vector<std::uint32_t>> lists(N);
  for (std::size_t v = 0; v < N; ++v)
  {
    auto& l = lists[v];
    for (std::size_t i = inc.Offsets[v]; i < inc.Offsets[v + 1]; ++i)
    {
      l.push_back(inc.Others[i][0]);
      l.push_back(inc.Others[i][1]);
    }
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    adj.Offsets[v + 1] = adj.Offsets[v] + l.size();
  }
  adj.Ids.reserve(adj.Offsets[N]);
  for (const auto& l : lists)
  {
    adj.Ids.insert(adj.Ids.end(), l.begin(), l.end());
  }
  return adj;
}

// Greedy colouring in vertex order: no two vertices of a class share a triangle.
std::vector<std::vector<std::uint32_t>> colourClasses(const Adjacency& adj, std::size_t N)
{
  std::vector<int> colour(N, -1);
  std::vector<char> used;
  int colours = 0;
  for (std::size_t v = 0; v < N; ++v)
  {
    used.assign(std::size_t(colours) + 1, 0);
    for (std::size_t i = adj.Offsets[v]; i < adj.Offsets[v + 1]; ++i)
    {
      const int c = colour[adj.Ids[i]];
      if (c >= 0)
      {
        used[std::size_t(c)] = 1;
      }
    }
    int c = 0;
    while (used[std::size_t(c)])
    {
      ++c;
    }
    colour[v] = c;
    colours = std::max(colours, c + 1);
  }
  std::vector<std::vector<std::uint32_t>> classes(static_cast<std::size_t>(colours));
  for (std::size_t v = 0; v < N; ++v)
  {
    classes[std::size_t(colour[v])].push_back(std::uint32_t(v));
  }
  return classes;
}

// Tutte's embedding of the mesh minus triangle 0 (its vertices pinned to an equilateral
// triangle, every other vertex the mean of its neighbours: fold-free for a 3-connected
// planar graph), lifted to the sphere by inverse stereographic projection with the
// median radius on the equator.
std::vector<SpherePoint> tutteStart(
  const std::vector<Triangle>& t, const Adjacency& adj, const std::vector<double>& weight, std::size_t N)
{
  const Triangle& outer = t[0];
  std::vector<long> inner(N, -1);
  std::vector<int> pinned(N, -1);
  for (int k = 0; k < 3; ++k)
  {
    pinned[outer[k]] = k;
  }
  long m = 0;
  for (std::size_t v = 0; v < N; ++v)
  {
    if (pinned[v] < 0)
    {
      inner[v] = m++;
    }
  }
  Eigen::Vector2d corner[3];
  for (int k = 0; k < 3; ++k)
  {
    corner[k] = Eigen::Vector2d(std::cos(2 * M_PI * k / 3), std::sin(2 * M_PI * k / 3));
  }
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
  for (std::size_t v = 0; v < N; ++v)
  {
    if (inner[v] < 0)
    {
      continue;
    }
    double diagonal = 0;
    for (std::size_t i = adj.Offsets[v]; i < adj.Offsets[v + 1]; ++i)
    {
      const std::uint32_t w = adj.Ids[i];
      diagonal += weight[i];
      if (inner[w] >= 0)
      {
        entries.emplace_back(inner[v], inner[w], -weight[i]);
      }
      else
      {
        rhs.row(inner[v]) += weight[i] * corner[pinned[w]].transpose();
      }
    }
    entries.emplace_back(inner[v], inner[v], diagonal);
  }
  Eigen::SparseMatrix<double> laplacian(m, m);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  if (solver.info() != Eigen::Success)
  {
    throw Error(std::string(Who) + ": the Tutte system of the mesh could not be factorised (is every vertex on a face?).");
  }
  const Eigen::MatrixXd uv = solver.solve(rhs);
  std::vector<Eigen::Vector2d> plane(N);
  std::vector<double> radius(N);
  for (std::size_t v = 0; v < N; ++v)
  {
    plane[v] = inner[v] < 0 ? corner[pinned[v]] : Eigen::Vector2d(uv.row(inner[v]).transpose());
    radius[v] = plane[v].norm();
  }
  std::nth_element(radius.begin(), radius.begin() + long(N / 2), radius.end());
  const double s = 1.0 / std::max(1e-300, radius[N / 2]);
  std::vector<SpherePoint> x(N);
  for (std::size_t v = 0; v < N; ++v)
  {
    const Eigen::Vector2d q = s * plane[v];
    x[v] = SpherePoint(2 * q.x(), 2 * q.y(), q.squaredNorm() - 1).normalized();
  }
  return x;
}

std::size_t negativeTriangles(const std::vector<Triangle>& t, const std::vector<SpherePoint>& x, std::size_t& positive)
{
  positive = 0;
  std::size_t negative = 0;
  for (const Triangle& tri : t)
  {
    const double d = det3(x[tri[0]], x[tri[1]], x[tri[2]]);
    positive += d > 0;
    negative += d < 0;
  }
  return negative;
}

// Triangles not turned the way most are, or degenerate.
std::size_t wrongTriangles(const std::vector<Triangle>& t, const std::vector<SpherePoint>& y)
{
  std::size_t positive = 0;
  const std::size_t negative = negativeTriangles(t, y, positive);
  return t.size() - std::max(positive, negative);
}

// Moebius steps toward the centre (see moebiusCentre); guarded: a step that turns more
// triangles than before is halved, then given up.
void centreBy(std::vector<SpherePoint>& x, const std::vector<Triangle>& t, bool guarded)
{
  std::size_t folds = guarded ? wrongTriangles(t, x) : 0;
  std::vector<SpherePoint> moved(x.size());
  for (int it = 0; it < 200; ++it)
  {
    SpherePoint c = SpherePoint::Zero();
    for (const auto& p : x)
    {
      c += p;
    }
    c /= double(x.size());
    if (c.norm() < 1e-4)
    {
      return;
    }
    SpherePoint a = 0.5 * c;
    bool accepted = false;
    for (int halving = 0; halving < 8 && !accepted; ++halving, a *= 0.5)
    {
      for (std::size_t v = 0; v < x.size(); ++v)
      {
        const SpherePoint d = x[v] - a;
        moved[v] = ((1 - a.squaredNorm()) * d / d.squaredNorm() - a).normalized();
      }
      const std::size_t now = guarded ? wrongTriangles(t, moved) : 0;
      if (now <= folds)
      {
        x.swap(moved);
        folds = now;
        accepted = true;
      }
    }
    if (!accepted)
    {
      return;
    }
  }
}

// Moebius maps of the sphere onto itself, x -> (1 - |a|^2)(x - a) / |x - a|^2 - a, moving
// the vertex mean toward the centre, so that the crowded side of the stereographic lift
// spreads out. They are conformal and bijective, but they do not map great-circle edges
// onto great circles, so a long thin triangle can still turn over (measured: 4 of the
// 960 triangles of a 32 x 17 UV sphere, around its poles). So the full centring is kept
// when it turns no more triangles than the lift did; otherwise it is redone with every
// step that turns more triangles than before halved, then given up. (Always guarding
// stalls it on crushed limbs, whose near-zero triangles flicker in sign: camel's start
// then stays so crowded that the error ends at 0.84 instead of 0.28.)
void moebiusCentre(std::vector<SpherePoint>& x, const std::vector<Triangle>& t)
{
  const std::vector<SpherePoint> lift = x;
  centreBy(x, t, false);
  if (wrongTriangles(t, x) > wrongTriangles(t, lift))
  {
    x = lift;
    centreBy(x, t, true);
  }
}

std::uint64_t splitmix(std::uint64_t& state)
{
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// The local model of one vertex's share of the stress: f(p) ~ 0.5 (p - T)^T Q (p - T),
// Q the Gauss-Newton matrix carried into 3-D (rank 2, in the tangent plane).
struct Model
{
  SpherePoint Target;
  Eigen::Matrix3d Q;
};
} // namespace

std::size_t countInvertedTriangles(const BijectiveProblem& problem, const std::vector<SpherePoint>& x)
{
  const std::vector<Triangle> t = triangles(problem);
  std::size_t positive = 0;
  const std::size_t negative = negativeTriangles(t, x, positive);
  return t.size() - std::max(positive, negative);
}

BijectiveResult bijectiveSphericalMap(
  const BijectiveProblem& problem, const BijectiveOptions& o, const std::function<void(double)>& progress)
{

  const auto clockStart = std::chrono::steady_clock::now();
  const std::size_t N = problem.N, n = problem.n;
  const std::vector<Triangle> tris = triangles(problem);
  const Incidence inc = incidence(tris, N);
  const Adjacency adj = adjacency(inc, N);
  for (std::size_t v = 0; v < N; ++v)
  {
    if (inc.Offsets[v + 1] == inc.Offsets[v])
    {
      throw Error(std::string(Who) + ": vertex " + std::to_string(v) + " is on no face.");
    }
  }
  const auto classes = colourClasses(adj, N);

  BijectiveResult result;
  result.Triangles = tris.size();
  result.Colours = int(classes.size());
  std::vector<SpherePoint>& x = result.X;
  std::vector<double> weight(adj.Ids.size(), 1.0);
  x = tutteStart(tris, adj, weight, N);
  moebiusCentre(x, tris);
  std::size_t positive = 0;
  const std::size_t negative = negativeTriangles(tris, x, positive);
  if (negative > positive)
  {
    // The stereographic lift turned the faces clockwise: mirror, so that det > 0 is right.
    for (auto& p : x)
    {
      p.z() = -p.z();
    }
  }
  result.FoldedAtStart = tris.size() - std::max(positive, negative);
  for (const Triangle& tri : tris)
  {
    const SpherePoint &a = x[tri[0]], &b = x[tri[1]], &c = x[tri[2]];
    const double longest = std::max({(a - b).norm(), (b - c).norm(), (c - a).norm()});
    result.BelowFloorAtStart += det3(a, b, c) < o.MinimumArea * longest;
  }
  result.StartSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();

  const double inv = 1.0 / problem.Scale;
  auto cell = [&](std::size_t k) { return problem.ReferenceCell ? problem.ReferenceCell[k] : 1.0; };
  auto weightOf = [&](std::size_t j) { return problem.VertexWeight ? problem.VertexWeight[j] : 0.5; };
  std::vector<char> isReference(N, 0);
  std::vector<long> referenceNumber(N, -1);
  for (std::size_t k = 0; k < n; ++k)
  {
    isReference[problem.References[k]] = 1;
    referenceNumber[problem.References[k]] = long(k);
  }
  // Partners of step 6, drawn once, with their distances estimated as the midpoint of the
  // triangle-inequality bounds through the references (see DenseRefinement::fitPartners);
  // blocks of 64 vertices share them so that their matrix rows stay in the cache.
  const std::size_t P = std::size_t(std::max(0, o.PartnerCount));
  std::vector<std::uint32_t> partner(N * P);
  std::vector<float> partnerDistance(N * P);
  parallelChunks(N, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t j = begin; j < end; ++j)
    {
      std::uint64_t state = o.Seed ^ (0x9e3779b97f4a7c15ull * (j / 64 + 1));
      const Eigen::Map<const Eigen::ArrayXf> own(&problem.ToReferences[j * n], Eigen::Index(n));
      for (std::size_t q = 0; q < P; ++q)
      {
        const std::size_t other = std::size_t(splitmix(state) % N);
        const Eigen::Map<const Eigen::ArrayXf> row(&problem.ToReferences[other * n], Eigen::Index(n));
        partner[j * P + q] = std::uint32_t(other);
        partnerDistance[j * P + q] =
          other == j ? -1.f : float(0.5 * ((own + row).minCoeff() + (own - row).abs().maxCoeff()) * inv);
      }
    }
  }, 256);

  // The references' terms (every columnStride-th vertex of their column, see the
  // targets), gathered once: read in place they are a cache miss each, N x n apart.
  const std::size_t columnStride = std::max<std::size_t>(1, N / ReferenceTerms);
  const std::size_t columnLength = (N + columnStride - 1) / columnStride;
  std::vector<double> column(n * columnLength);
  for (std::size_t m = 0; m < columnLength; ++m)
  {
    for (std::size_t k = 0; k < n; ++k)
    {
      column[k * columnLength + m] = problem.ToReferences[m * columnStride * n + k] * inv;
    }
  }
  const std::size_t stride = std::size_t(std::max(1, o.TermStride));
  std::vector<Model> model(N);
  std::vector<SpherePoint> snapshot, move(N), averaged(N);
  const int rounds = std::max(1, o.Rounds);
  for (int round = 0; round < rounds; ++round)
  {
    // Targets from one Gauss-Newton model per vertex at the round's positions (the
    // rounds repeat, so one damped step each is enough and costs one pass over the terms).
    const auto clockTargets = std::chrono::steady_clock::now();
    snapshot = x;
    parallelChunks(N, [&](std::size_t begin, std::size_t end, unsigned) {
      std::vector<double> ax, ay, az, at, aw;
      auto add = [&](const SpherePoint& a, double t, double w) {
        ax.push_back(a.x());
        ay.push_back(a.y());
        az.push_back(a.z());
        at.push_back(t);
        aw.push_back(w);
      };
      for (std::size_t j = begin; j < end; ++j)
      {
        SpherePoint e1, e2;
        tangentBasis(snapshot[j], e1, e2);
        ax.clear();
        ay.clear();
        az.clear();
        at.clear();
        aw.clear();
        if (isReference[j])
        {
          // Every stride-th vertex of the column: a 2-D model needs no more than a few
          // thousand terms, and all N would cost as much as the other vertices together.
          const std::size_t k = std::size_t(referenceNumber[j]);
          for (std::size_t m = 0; m < columnLength; ++m)
          {
            const std::size_t i = m * columnStride;
            if (i != j)
            {
              add(snapshot[i], column[k * columnLength + m], double(columnStride) * (weightOf(i) + weightOf(j)));
            }
          }
        }
        else
        {
          const float* row = &problem.ToReferences[j * n];
          const std::uint32_t* mine = &partner[j * P];
          const float* estimate = &partnerDistance[j * P];
          // One in TermStride of the terms per round, rotating with the round and the
          // vertex, at weight TermStride (the rounds repeat; the model is a sum).
          const std::size_t phase = (std::size_t(round) + j) % stride;
          for (std::size_t m = phase; m < n + P; m += stride)
          {
            if (m < n)
            {
              add(snapshot[problem.References[m]], row[m] * inv,
                double(stride) * cell(m) * (weightOf(j) + weightOf(problem.References[m])));
            }
            else if (estimate[m - n] >= 0)
            {
              add(snapshot[mine[m - n]], estimate[m - n], double(stride) * (weightOf(j) + weightOf(mine[m - n])));
            }
          }
        }
        Eigen::Vector2d g;
        Eigen::Matrix2d h;
        pointStressPacked(snapshot[j], e1, e2, at.size(), ax.data(), ay.data(), az.data(), at.data(), aw.data(), g, h);
        // Levenberg damping keeps the step inside the model's reach where the terms
        // nearly cancel (h near singular).
        const Eigen::Matrix2d damped = h + 1e-3 * (h.trace() + 1e-12) * Eigen::Matrix2d::Identity();
        const Eigen::Vector2d s = -(damped.inverse() * g);
        Eigen::Matrix<double, 3, 2> basis;
        basis.col(0) = e1;
        basis.col(1) = e2;
        model[j].Q = basis * damped * basis.transpose();
        move[j] = moveOnSphere(snapshot[j], s[0] * e1 + s[1] * e2) - snapshot[j];
      }
    }, 256);
    // Average the moves over mesh neighbours (the partners' estimation errors scatter them).
    for (int pass = 0; pass < o.SmoothingPasses; ++pass)
    {
      parallelChunks(N, [&](std::size_t begin, std::size_t end, unsigned) {
        for (std::size_t v = begin; v < end; ++v)
        {
          SpherePoint sum = move[v];
          for (std::size_t i = adj.Offsets[v]; i < adj.Offsets[v + 1]; ++i)
          {
            sum += move[adj.Ids[i]];
          }
          averaged[v] = sum / double(1 + adj.Offsets[v + 1] - adj.Offsets[v]);
        }
      });
      move.swap(averaged);
    }
    for (std::size_t j = 0; j < N; ++j)
    {
      model[j].Target = (snapshot[j] + move[j]).normalized();
    }
    const auto clockJoint = std::chrono::steady_clock::now();
    result.TargetSeconds += std::chrono::duration<double>(clockJoint - clockTargets).count();
    if (o.CoherentMoves)
    {
      // All vertices jump toward their targets at once (the averaged moves are smooth, so
      // a crushed part opens in one go instead of a ring per sweep); the vertices of any
      // triangle that would fall under its floor halve their steps, until none does
      // (all steps 0 is the fold-free position itself, so this ends).
      std::vector<double> floorOf(tris.size());
      parallelChunks(tris.size(), [&](std::size_t begin, std::size_t end, unsigned) {
        for (std::size_t f = begin; f < end; ++f)
        {
          const SpherePoint &a = x[tris[f][0]], &b = x[tris[f][1]], &c = x[tris[f][2]];
          const double required = 0.5 * o.MinimumArea * std::max({(a - b).norm(), (b - c).norm(), (c - a).norm()});
          const double d = det3(a, b, c);
          floorOf[f] = d >= required ? required : (d > 0 ? (1 - 1e-3) * d : d);
        }
      });
      std::vector<double> alpha(N, 1.0);
      std::vector<SpherePoint> trial(N);
      parallelChunks(N, [&](std::size_t begin, std::size_t end, unsigned) {
        for (std::size_t v = begin; v < end; ++v)
        {
          trial[v] = (x[v] + (model[v].Target - x[v])).normalized();
        }
      });
      // A face's test depends only on its vertices' trial positions, so after the first
      // attempt only the faces around the vertices that halved their steps are tested
      // again: the outcome is that of testing all faces every attempt, at a fraction of
      // the cost (most attempts touch a few hundred vertices).
      std::vector<std::uint32_t> toTest(tris.size()), changed;
      for (std::size_t f = 0; f < tris.size(); ++f)
      {
        toTest[f] = std::uint32_t(f);
      }
      std::vector<char> failed, flagged(N, 0), queued(tris.size(), 0);
      for (int attempt = 0; attempt < 40; ++attempt)
      {
        failed.assign(toTest.size(), 0);
        parallelChunks(toTest.size(), [&](std::size_t begin, std::size_t end, unsigned) {
          for (std::size_t k = begin; k < end; ++k)
          {
            const Triangle& tri = tris[toTest[k]];
            if (alpha[tri[0]] == 0 && alpha[tri[1]] == 0 && alpha[tri[2]] == 0)
            {
              continue;
            }
            failed[k] = !(det3(trial[tri[0]], trial[tri[1]], trial[tri[2]]) >= floorOf[toTest[k]]);
          }
        });
        ++result.JointAttempts;
        changed.clear();
        for (std::size_t k = 0; k < toTest.size(); ++k)
        {
          if (failed[k])
          {
            for (std::uint32_t v : tris[toTest[k]])
            {
              if (!flagged[v])
              {
                flagged[v] = 1;
                changed.push_back(v);
              }
            }
          }
        }
        if (changed.empty())
        {
          x.swap(trial);
          break;
        }
        toTest.clear();
        for (std::uint32_t v : changed)
        {
          flagged[v] = 0;
          alpha[v] = (alpha[v] < 1.0 / 64 || attempt >= 30) ? 0.0 : 0.5 * alpha[v];
          trial[v] = alpha[v] > 0 ? SpherePoint((x[v] + alpha[v] * (model[v].Target - x[v])).normalized()) : x[v];
          for (std::size_t i = inc.Offsets[v]; i < inc.Offsets[v + 1]; ++i)
          {
            if (!queued[inc.Faces[i]])
            {
              queued[inc.Faces[i]] = 1;
              toTest.push_back(inc.Faces[i]);
            }
          }
        }
        for (std::uint32_t f : toTest)
        {
          queued[f] = 0;
        }
      }
    }
    const auto clockSweeps = std::chrono::steady_clock::now();
    result.JointSeconds += std::chrono::duration<double>(clockSweeps - clockJoint).count();

    const double beta = o.BarrierStart *
      std::pow(o.BarrierEnd / o.BarrierStart, rounds > 1 ? double(round) / double(rounds - 1) : 1.0);
    auto sweepOver = [&](const std::vector<std::vector<std::uint32_t>>& sets) {
    for (const auto& cls : sets)
    {
      parallelChunks(cls.size(), [&](std::size_t begin, std::size_t end, unsigned) {
        std::vector<Eigen::Vector2d> grad;
        std::vector<double> c0, floor;
        for (std::size_t q = begin; q < end; ++q)
        {
          const std::uint32_t v = cls[q];
          const SpherePoint xv = x[v];
          SpherePoint e1, e2;
          tangentBasis(xv, e1, e2);
          Eigen::Matrix<double, 3, 2> basis;
          basis.col(0) = e1;
          basis.col(1) = e2;
          const Model& mv = model[v];
          const Eigen::Matrix2d hq = basis.transpose() * mv.Q * basis;
          const Eigen::Vector2d gq0 = basis.transpose() * (mv.Q * (xv - mv.Target));
          // Faces as half-planes of the tangent offset d: det(xv + E d, a, b) = c + grad . d.
          const std::size_t faces = inc.Offsets[v + 1] - inc.Offsets[v];
          grad.resize(faces);
          c0.resize(faces);
          floor.resize(faces);
          double edge2 = 0;
          for (std::size_t i = 0; i < faces; ++i)
          {
            const auto& ab = inc.Others[inc.Offsets[v] + i];
            const SpherePoint& a = x[ab[0]];
            const SpherePoint& b = x[ab[1]];
            const SpherePoint normal = a.cross(b);
            grad[i] = Eigen::Vector2d(e1.dot(normal), e2.dot(normal));
            c0[i] = xv.dot(normal);
            const double longest = std::max({(xv - a).norm(), (xv - b).norm(), (a - b).norm()});
            // Half the floor, so that a face just above it (the normalisation of the
            // previous step shrinks det by |p| >= 1) is not taken for a crushed one;
            // a face under it (crushed in the start) may not shrink at all.
            const double required = 0.5 * o.MinimumArea * longest;
            floor[i] = c0[i] >= required ? required : (c0[i] > 0 ? (1 - 1e-3) * c0[i] : c0[i] - required);
            edge2 += normal.squaredNorm();
          }
          // mu: the barrier's push mu / h (h the distance to a face's line) balances the
          // model's pull 0.5 tr(H) D at h = beta * l for a target D = l away, l the
          // edge length (|a x b| ~ l).
          const double mu = beta * 0.5 * hq.trace() * edge2 / double(faces);
          auto energy = [&](const Eigen::Vector2d& d, bool& feasible) {
            double e = gq0.dot(d) + 0.5 * d.dot(hq * d);
            feasible = true;
            // The sum of the logs as the log of the product: one log per evaluation
            // instead of one per face (the logs were the sweeps' main cost). Slacks are
            // at most 2, and the product is folded into the sum before it could underflow.
            double product = 1, logs = 0;
            for (std::size_t i = 0; i < faces; ++i)
            {
              const double slack = c0[i] + grad[i].dot(d) - floor[i];
              if (!(slack > 0))
              {
                feasible = false;
                return 0.0;
              }
              product *= slack;
              if (product < 1e-150)
              {
                logs += std::log(product);
                product = 1;
              }
            }
            return e - mu * (logs + std::log(product));
          };
          Eigen::Vector2d d = Eigen::Vector2d::Zero();
          bool feasible = true;
          double e = energy(d, feasible);
          if (!feasible)
          {
            continue; // a face already under its floor: leave the vertex where it is
          }
          for (int it = 0; it < 8; ++it)
          {
            Eigen::Vector2d g = gq0 + hq * d;
            Eigen::Matrix2d h = hq;
            for (std::size_t i = 0; i < faces; ++i)
            {
              const double slack = c0[i] + grad[i].dot(d) - floor[i];
              g -= (mu / slack) * grad[i];
              h += (mu / (slack * slack)) * grad[i] * grad[i].transpose();
            }
            const Eigen::Vector2d step = -(h.inverse() * g);
            if (!step.allFinite())
            {
              break;
            }
            // The largest step that keeps every face above its floor (the kernel).
            double alpha = 1.0;
            for (std::size_t i = 0; i < faces; ++i)
            {
              const double rate = grad[i].dot(step);
              if (rate < 0)
              {
                alpha = std::min(alpha, 0.95 * (c0[i] + grad[i].dot(d) - floor[i]) / -rate);
              }
            }
            const double slope = g.dot(step);
            bool accepted = false;
            for (int halving = 0; halving < 20 && !accepted; ++halving, alpha *= 0.5)
            {
              bool ok = false;
              const double trial = energy(d + alpha * step, ok);
              if (ok && trial <= e + 1e-4 * alpha * slope)
              {
                d += alpha * step;
                e = trial;
                accepted = true;
              }
            }
            if (!accepted || alpha * step.norm() < 1e-12)
            {
              break;
            }
          }
          x[v] = (xv + basis * d).normalized();
        }
      }, 512);
    }
    };
    for (int sweep = 0; sweep < o.SweepsPerRound; ++sweep)
    {
      sweepOver(classes);
    }
    const auto clockCrushed = std::chrono::steady_clock::now();
    result.SweepSeconds += std::chrono::duration<double>(clockCrushed - clockSweeps).count();

    // Crushed parts (limbs squeezed by the harmonic start) open by about one ring of
    // vertices per sweep: their vertices get more sweeps, which cost little as they are few.
    if (o.CrushedSweeps > 0)
    {
      // det is twice the area of a small triangle; the mean area is 4 pi / triangles.
      const double crushedDet = o.CrushedFraction * 8 * M_PI / double(tris.size());
      std::vector<std::vector<std::uint32_t>> crushed(classes.size());
      for (std::size_t c = 0; c < classes.size(); ++c)
      {
        for (std::uint32_t v : classes[c])
        {
          for (std::size_t i = inc.Offsets[v]; i < inc.Offsets[v + 1]; ++i)
          {
            const SpherePoint& a = x[inc.Others[i][0]];
            const SpherePoint& b = x[inc.Others[i][1]];
            if (det3(x[v], a, b) < crushedDet)
            {
              crushed[c].push_back(v);
              break;
            }
          }
        }
      }
      for (const auto& c : crushed)
      {
        result.CrushedVisits += c.size();
      }
      for (int sweep = 0; sweep < o.CrushedSweeps; ++sweep)
      {
        sweepOver(crushed);
      }
    }
    result.CrushedSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - clockCrushed).count();
    if (progress)
    {
      progress(double(round + 1) / double(rounds));
    }
  }
  return result;
}
} // namespace surfelkit
