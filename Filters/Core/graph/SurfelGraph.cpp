// SPDX-License-Identifier: BSD-3-Clause
#include "graph/SurfelGraph.h"

#include "common/Error.h"
#include "common/KdTree.h"
#include "common/MortonOrder.h"
#include "common/Parallel.h"
#include "common/Validate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <string>

namespace surfelkit
{
namespace
{
const char* const Who = "Surfel Graph";

// Linear-interpolated quantile of a sorted sample (the usual "type 7" definition).
float quantile(const float* sorted, std::size_t n, double q)
{
  const double pos = q * double(n - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double t = pos - double(i);
  return i + 1 < n ? float(sorted[i] * (1.0 - t) + sorted[i + 1] * t) : sorted[i];
}

// Regular samplings make exact ties common (touching spheres, edges at the pruning
// threshold); they count as met, whatever the float rounding.
constexpr float TieTolerance = 1e-6f;

struct Candidate
{
  SurfelGraph::Index A, B;
  float Length;
};

// Compressed rows holding both directions of every undirected edge, with its length.
void compressRows(std::size_t n, std::vector<std::vector<Candidate>>& lists, std::vector<SurfelGraph::Index>& offsets,
  std::vector<SurfelGraph::Index>& targets, std::vector<float>& lengths)
{
  using Index = SurfelGraph::Index;
  std::size_t total = 0;
  offsets.assign(n + 1, 0);
  for (const auto& list : lists)
  {
    total += list.size();
    for (const Candidate& c : list)
    {
      ++offsets[c.A + 1];
      ++offsets[c.B + 1];
    }
  }
  if (2 * total > std::numeric_limits<Index>::max())
  {
    throw Error(std::string(Who) + ": too many edges for 32-bit offsets; lower NeighborCount.");
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  targets.resize(offsets[n]);
  lengths.resize(offsets[n]);
  std::vector<Index> cursor(offsets.begin(), offsets.end() - 1);
  for (auto& list : lists)
  {
    for (const Candidate& c : list)
    {
      targets[cursor[c.A]] = c.B;
      lengths[cursor[c.A]++] = c.Length;
      targets[cursor[c.B]] = c.A;
      lengths[cursor[c.B]++] = c.Length;
    }
    std::vector<Candidate>().swap(list);
  }
}
// Surfel radii are about the point spacing: over libcgal-demo's meshes surfelized at
// 2,000 to 20,000 surfels and at the default spacing, the median of radius over the k-th
// neighbour distance (k = 4) is at most 11.3 (polygon_mesh at 2,000; bull 8.5), and on
// the analytic surfaces and Estimate Surfels' output at most 1.7; and it is at least
// 0.6 (disks at mesh vertices, perVertexSurfels: knot1 0.61, bunny00 0.73; the
// surfelizer's lattice 0.71; the sphere source 1.01). Far above that the
// spheres of influence take in whole stretches of the surface: chords through it come
// out as graph edges, and the graph grows to O(N^2) (a level-6 sphere whose points a
// ParaView Transform scaled by 1e-2, leaving Radius as it was: ratio 100, 117 million
// edges in 51 s, and graph and energy paths alike cut through the sphere).
float median(std::vector<float> values)
{
  auto middle = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// Returns that median.
float requireRadiiFitSpacing(std::vector<float> spread, std::size_t k)
{
  constexpr float MaxMedianSpread = 50;
  const float middle = median(std::move(spread));
  if (middle > MaxMedianSpread)
  {
    char ratio[32];
    std::snprintf(ratio, sizeof ratio, "%.3g", double(middle));
    throw Error(std::string(Who) + ": the surfel radii are far larger than the point spacing: the median radius is " +
      ratio + " times the distance to a surfel's k-th nearest neighbour (k = " + std::to_string(k) + "), where " +
      "surfels covering a surface give about 1, so the graph would join surfels across the surface. Points scaled " +
      "without their Radius array do this (ParaView's Transform scales points and normals only): scale Radius by the " +
      "same factor, e.g. with a Calculator.");
  }
  return middle;
}
} // namespace

SurfelGraph SurfelGraph::build(
  const SurfelView& s, const SurfelGraphOptions& opt, const std::function<void(double)>& progress)
{
  auto report = [&](double f) {
    if (progress)
    {
      progress(f);
    }
  };
  requirePoints(s, Who);
  if (opt.UseNormals)
  {
    requireNormals(s, Who, "run 'Estimate Surfels' first (on a triangle mesh, 'Surfelize Mesh'), or turn UseNormals off");
  }
  if (opt.UseSurfelRadius)
  {
    requireRadii(s, Who, "run 'Estimate Surfels' first (on a triangle mesh, 'Surfelize Mesh'), or turn UseSurfelRadius off");
  }
  if (!(opt.MaxChordTilt >= 0.0))
  {
    throw Error(std::string(Who) + ": MaxChordTilt must be at least 0 degrees (90 turns the tilt test off).");
  }
  if (opt.NeighborCount < 1 || opt.NeighborCount > 64)
  {
    throw Error(std::string(Who) + ": NeighborCount must lie in 1..64, got " + std::to_string(opt.NeighborCount) + ".");
  }
  if (!(opt.MaxNormalAngle >= 0.0 && opt.MaxNormalAngle <= 180.0))
  {
    throw Error(std::string(Who) + ": MaxNormalAngle must lie in [0, 180] degrees, got " +
      std::to_string(opt.MaxNormalAngle) + ".");
  }
  if (!(opt.IQRFactor >= 0.0) || !std::isfinite(opt.IQRFactor))
  {
    throw Error(
      std::string(Who) + ": IQRFactor must be a finite number >= 0, got " + std::to_string(opt.IQRFactor) + ".");
  }
  const std::size_t n = s.count;
  if (n > std::numeric_limits<Index>::max() / 2)
  {
    throw Error(std::string(Who) + ": too many points for 32-bit vertex ids.");
  }
  if (n <= static_cast<std::size_t>(opt.NeighborCount))
  {
    // Also reached from the filters that build the graph inside (geodesics, mapping),
    // which have no NeighborCount property: the count comes first, the option second.
    throw Error(std::string(Who) + ": the input has " + std::to_string(n) +
      " points, too few for a surfel graph: it needs at least " + std::to_string(opt.NeighborCount + 1) +
      " (NeighborCount + 1, each surfel's nearest-neighbour candidates and itself).");
  }

  SurfelGraph g;
  g.reorder(s.points, n);
  std::vector<float> normals(opt.UseNormals ? 3 * n : 0);
  std::vector<float> radius(n);
  for (std::size_t i = 0; i < n && opt.UseNormals; ++i)
  {
    const float* nn = s.normals + 3 * std::size_t(g.Order[i]);
    const float len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
    for (int d = 0; d < 3; ++d)
    {
      normals[3 * i + d] = nn[d] / len;
    }
  }
  report(0.1);

  const KdTree tree(g.Points.data(), n);
  report(0.25);

  // Sphere-of-influence radii; a zero nearest distance is a duplicate point. The same
  // neighbours say which surfels are flat on their own side, as the two faces of a crease
  // are and noisy ones are not (the sharp-crease test below).
  const std::size_t k = static_cast<std::size_t>(opt.NeighborCount);
  const bool joinCreases = opt.UseNormals && opt.JoinSharpCreases;
  std::vector<char> flat(joinCreases ? n : 0, 0);
  const float CosAgreeing = float(std::cos(30.0 * M_PI / 180.0)), FlatSine = 0.2f;
  std::vector<float> spread(opt.UseSurfelRadius ? n : 0); // radius over k-th neighbour distance
  std::vector<std::array<Index, 2>> duplicates(workerCount(n), { 0, 0 });
  std::vector<char> hasDuplicate(duplicates.size(), 0);
  parallelChunks(n, [&](std::size_t b, std::size_t e, unsigned t) {
    std::vector<Index> idx(k + 1);
    std::vector<float> d2(k + 1);
    for (std::size_t i = b; i < e; ++i)
    {
      const std::size_t found = tree.knn(&g.Points[3 * i], k + 1, idx.data(), d2.data());
      // The query point itself is among the results at distance 0; a second zero is a duplicate.
      std::size_t zeros = 0;
      Index other = 0;
      for (std::size_t r = 0; r < found && d2[r] == 0.f; ++r)
      {
        ++zeros;
        if (idx[r] != i)
        {
          other = idx[r];
        }
      }
      if (zeros > 1 && !hasDuplicate[t])
      {
        hasDuplicate[t] = 1;
        duplicates[t] = { static_cast<Index>(i), other };
      }
      if (joinCreases)
      {
        // Flat on its own side: at least two of the k nearest whose normals are within 30
        // degrees of its own, and every such chord within about 11.5 degrees (sine 0.2)
        // of its tangent plane.
        const float* a = &normals[3 * i];
        int agreeing = 0;
        bool flatSide = true;
        for (std::size_t r = 0; r < found; ++r)
        {
          const float* c = &normals[3 * std::size_t(idx[r])];
          if (idx[r] == i || a[0] * c[0] + a[1] * c[1] + a[2] * c[2] < CosAgreeing)
          {
            continue;
          }
          ++agreeing;
          const float* q = &g.Points[3 * std::size_t(idx[r])];
          const float* p = &g.Points[3 * i];
          const float along = a[0] * (q[0] - p[0]) + a[1] * (q[1] - p[1]) + a[2] * (q[2] - p[2]);
          flatSide = flatSide && along * along <= FlatSine * FlatSine * d2[r];
        }
        flat[i] = agreeing >= 2 && flatSide;
      }
      float r = std::sqrt(d2[found - 1]);
      if (opt.UseSurfelRadius)
      {
        spread[i] = s.radii[g.Order[i]] / r;
        r = std::max(r, s.radii[g.Order[i]]);
      }
      radius[i] = r;
    }
  });
  for (std::size_t t = 0; t < duplicates.size(); ++t)
  {
    if (hasDuplicate[t])
    {
      Index a = g.Order[duplicates[t][0]], b = g.Order[duplicates[t][1]];
      throw Error(std::string(Who) + ": points " + std::to_string(std::min(a, b)) + " and " +
        std::to_string(std::max(a, b)) + " are duplicates (same coordinates); remove duplicate points first." +
        roundingNote(s));
    }
  }
  if (opt.UseSurfelRadius)
  {
    // As if to the 4th neighbour, whatever NeighborCount: on a surface the k-th
    // neighbour's distance grows as sqrt(k).
    g.MedianRadiusSpread = requireRadiiFitSpacing(std::move(spread), k) * float(std::sqrt(double(k) / 4.0));
  }
  report(0.45);

  // Candidate edges: spheres of influence meet and normals agree. Each edge is emitted
  // once, by its endpoint with the larger sphere (ties: smaller id), whose search radius
  // 2 r_i >= r_i + r_j is sure to reach the other.
  const double cosMax = std::cos(opt.MaxNormalAngle * M_PI / 180.0);
  const bool checkTilt = opt.MaxChordTilt < 90.0;
  const double sinMargin = std::sin(opt.MaxChordTilt * M_PI / 180.0);
  const double cosMargin = std::cos(opt.MaxChordTilt * M_PI / 180.0);
  // The chord p -> q against the mean tangent plane of unit normals a and c: the sine of
  // its tilt is |(a + c) . (q - p)| / (|a + c| |q - p|), compared with the sine of half
  // the normal angle plus the margin (by the half-angle formulas, without a trig call per
  // candidate).
  auto tooTilted = [&](const float* a, const float* c, double cosNormals, const float* p, const float* q) {
    double along = 0, chord2 = 0;
    for (int d = 0; d < 3; ++d)
    {
      const double step = double(q[d]) - p[d];
      along += (double(a[d]) + c[d]) * step;
      chord2 += step * step;
    }
    const double mean2 = 2.0 * (1.0 + cosNormals) * chord2; // |a + c|^2 |q - p|^2
    // The limit is at least the margin: most chords lie within it, and need no square root.
    if (along * along <= sinMargin * sinMargin * mean2)
    {
      return false;
    }
    const double sinHalf = std::sqrt(std::max(0.0, 0.5 * (1.0 - cosNormals)));
    const double cosHalf = std::sqrt(std::max(0.0, 0.5 * (1.0 + cosNormals)));
    if (cosHalf <= sinMargin)
    {
      return false; // the limit reaches 90 degrees
    }
    const double sinLimit = sinHalf * cosMargin + cosHalf * sinMargin;
    return along * along > sinLimit * sinLimit * mean2;
  };
  // A pair beyond MaxNormalAngle on the two faces of a sharp crease (JoinSharpCreases;
  // a tetrahedron's normals turn by 109 degrees, the spikes of coarse meshes such as
  // cow.off by more): each surfel lies below the other's tangent plane (convex) or each
  // above (concave), so the offsets along the two normals have opposite signs, and each
  // lies within its sphere of influence of the line where the two tangent planes meet.
  // The distance of p from that line, in its plane, is its height over the other plane
  // divided by the sine of the normal angle. Sheets stacked along their normals (a thin
  // plate's two sides, back to back or facing) pass the sign test too, but their planes
  // are nearly parallel, which puts the line far off; a flipped normal on a curved sheet
  // gives offsets of one sign. Normals over 170 degrees apart are left to the normal
  // test: there the line is too ill-placed to tell a knife edge from a sheet doubled back
  // on itself (libcgal-demo's cylinder_locally_refined has one, at 179 degrees). Both
  // surfels must also be flat on their own side (see the radii above): with noisy
  // normals the planes of neighbours cross near them by chance, and without that gate
  // the test added 5 % more edges to blobby.xyz's estimated surfels (3,664), one of
  // them on the eSIG path whose MLS geodesic it then led 14 % longer; with it, none.
  const double cosKnife = std::cos(170.0 * M_PI / 180.0);
  auto onSharpCrease = [cosKnife](const float* a, const float* c, double cosNormals, const float* p,
                         const float* q, float rp, float rq) {
    if (cosNormals < cosKnife)
    {
      return false;
    }
    double alongA = 0, alongC = 0;
    for (int d = 0; d < 3; ++d)
    {
      const double step = double(q[d]) - p[d];
      alongA += a[d] * step;
      alongC += c[d] * step;
    }
    if (!(alongA * alongC < 0))
    {
      return false;
    }
    const double sine = std::sqrt(std::max(0.0, 1.0 - cosNormals * cosNormals));
    return std::abs(alongC) <= double(rp) * sine && std::abs(alongA) <= double(rq) * sine;
  };
  // Pairs whose spheres meet, and among them the ones side by side on one sheet with
  // opposite normals: normals more than 150 degrees apart, and the chord within 30
  // degrees of both tangent planes. Two sheets of a thin plate, back to back or facing
  // each other, pass that too when the plate is thinner than the spacing; they are told
  // apart by each surfel lying off the other's plane (more than 10 degrees), on the side
  // its normal says is the plate's inside (back to back) or the gap (facing), so that the
  // two offsets along the normals have opposite signs. A flipped normal on one curved
  // sheet gives offsets of the same sign, noise either sign. Sheets closer than about a
  // quarter of their spacing fail the 10 degrees on diagonal pairs and count: there a
  // plate and a noisy sheet with flipped normals look alike.
  const double cosOpposite = std::cos(150.0 * M_PI / 180.0), sinInPlane = std::sin(30.0 * M_PI / 180.0),
               sinPlate = std::sin(10.0 * M_PI / 180.0);
  std::vector<std::array<std::size_t, 2>> pairCounts(workerCount(n), { 0, 0 });
  std::vector<std::vector<Candidate>> perThread(workerCount(n));
  parallelChunks(n, [&](std::size_t b, std::size_t e, unsigned t) {
    auto& out = perThread[t];
    std::size_t meeting = 0, opposite = 0; // stored once per chunk: no shared cache line in the loop
    out.reserve((e - b) * 8);
    for (std::size_t i = b; i < e; ++i)
    {
      const float ri = radius[i];
      const float* pi = &g.Points[3 * i];
      tree.forEachWithin(pi, 2.f * ri * (1.f + TieTolerance), [&](Index j, float d2) {
        const float rj = radius[j];
        if (j == i || rj > ri || (rj == ri && j < i))
        {
          return;
        }
        const float reach = (ri + rj) * (1.f + TieTolerance);
        if (d2 > reach * reach)
        {
          return;
        }
        ++meeting;
        if (opt.UseNormals)
        {
          const float* a = &normals[3 * i];
          const float* c = &normals[3 * std::size_t(j)];
          const double cosNormals = a[0] * c[0] + a[1] * c[1] + a[2] * c[2];
          if (cosNormals < cosOpposite && cosNormals < cosMax) // only pairs the normal test drops
          {
            const float* pj = &g.Points[3 * std::size_t(j)];
            double alongA = 0, alongC = 0;
            for (int d = 0; d < 3; ++d)
            {
              const double step = double(pj[d]) - pi[d];
              alongA += a[d] * step;
              alongC += c[d] * step;
            }
            const double limit2 = sinInPlane * sinInPlane * double(d2);
            const double plate2 = sinPlate * sinPlate * double(d2);
            const bool plate = alongA * alongC < 0 && alongA * alongA > plate2 && alongC * alongC > plate2;
            opposite += alongA * alongA <= limit2 && alongC * alongC <= limit2 && !plate;
          }
          if (cosNormals < cosMax)
          {
            if (!joinCreases || !flat[i] || !flat[j] ||
              !onSharpCrease(a, c, cosNormals, pi, &g.Points[3 * std::size_t(j)], ri, rj))
            {
              return;
            }
          }
          else if (checkTilt && tooTilted(a, c, cosNormals, pi, &g.Points[3 * std::size_t(j)]))
          {
            return;
          }
        }
        out.push_back({ static_cast<Index>(i), j, std::sqrt(d2) });
      });
    }
    pairCounts[t][0] += meeting;
    pairCounts[t][1] += opposite;
  });
  report(0.7);
  for (const auto& counts : pairCounts)
  {
    g.MeetingPairs += counts[0];
    g.OppositeSideBySidePairs += counts[1];
  }

  std::vector<Index> offsets, targets;
  std::vector<float> lengths;
  compressRows(n, perThread, offsets, targets, lengths);

  // Statistical pruning: vertex i rejects its edges longer than Q3 + f * IQR; an edge
  // survives only when neither endpoint rejects it.
  std::vector<float> limit(n, std::numeric_limits<float>::infinity());
  if (opt.PruneLongEdges)
  {
    parallelChunks(n, [&](std::size_t b, std::size_t e, unsigned) {
      std::vector<float> sorted;
      for (std::size_t i = b; i < e; ++i)
      {
        const std::size_t m = offsets[i + 1] - offsets[i];
        if (m < 2)
        {
          continue;
        }
        sorted.assign(lengths.begin() + offsets[i], lengths.begin() + offsets[i + 1]);
        std::sort(sorted.begin(), sorted.end());
        const float q1 = quantile(sorted.data(), m, 0.25), q3 = quantile(sorted.data(), m, 0.75);
        // (with f = 0.5 and two edges the threshold is the longer edge itself)
        limit[i] = (q3 + float(opt.IQRFactor) * (q3 - q1)) * (1.f + TieTolerance);
      }
    });
  }
  Index kept = 0;
  float shortest = std::numeric_limits<float>::infinity(), longest = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const Index begin = offsets[i];
    offsets[i] = kept;
    for (Index e = begin; e < offsets[i + 1]; ++e)
    {
      if (lengths[e] <= limit[i] && lengths[e] <= limit[targets[e]])
      {
        targets[kept++] = targets[e];
        shortest = std::min(shortest, lengths[e]);
        longest = std::max(longest, lengths[e]);
      }
    }
  }
  offsets[n] = kept;
  targets.resize(kept);
  targets.shrink_to_fit();
  report(0.9);
  g.finish(std::move(offsets), std::move(targets), shortest, longest);
  report(1.0);
  return g;
}

std::string smallRadiusWarning(const SurfelGraph& graph, const SurfelView& surfels)
{
  constexpr float MinMedianSpread = 0.4f;
  float spread = graph.medianRadiusSpread();
  if (spread == 0 && surfels.radii && surfels.count > 4)
  {
    // build() measures it on its own k-NN pass; here the 4th neighbours are looked up.
    const KdTree tree(surfels.points, surfels.count);
    std::vector<float> ratio(surfels.count);
    parallelChunks(surfels.count, [&](std::size_t begin, std::size_t end, unsigned) {
      std::uint32_t ids[5];
      float d2[5];
      for (std::size_t i = begin; i < end; ++i)
      {
        tree.knn(surfels.points + 3 * i, 5, ids, d2);
        ratio[i] = d2[4] > 0 ? surfels.radii[i] / std::sqrt(d2[4]) : 0.f;
      }
    });
    spread = median(std::move(ratio));
  }
  if (spread == 0 || spread >= MinMedianSpread)
  {
    return {};
  }
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.2g", double(spread));
  return std::string("The surfel radii are small for the point spacing: the median radius is ") + ratio +
    " times the distance to a surfel's 4th nearest neighbour, where disks that cover the surface give 0.6 or more, "
    "so the disks leave gaps between them, and paths on them (SurfaceModel Surfels) come out long. Radii in "
    "other units than the points, or scaled apart from them, do this: 'Estimate Surfels' sets radii that cover.";
}

std::string normalOrientationWarning(const SurfelGraph& graph)
{
  const std::size_t opposite = graph.oppositeSideBySidePairs(), pairs = graph.meetingPairs();
  // Single flipped surfels split off as components of their own long before they reach
  // 2 % of the pairs (1 % flipped on a level-5 sphere: 34 components at 1.8 %), so a
  // graph with components of at most TinyComponent surfels is told of any such pair;
  // not one that splits otherwise (libcgal-demo's man: 17,443 + 52 surfels, 0.7 % of
  // its pairs from sheets that nearly touch).
  constexpr std::size_t TinyComponent = 3;
  std::size_t tiny = 0;
  if (graph.componentCount() > 1 && opposite > 0)
  {
    std::vector<std::size_t> sizes(graph.componentCount(), 0);
    for (SurfelGraph::Index v = 0; v < graph.vertexCount(); ++v)
    {
      ++sizes[graph.componentOfInternal(v)];
    }
    tiny = std::size_t(std::count_if(sizes.begin(), sizes.end(), [](std::size_t n) { return n <= TinyComponent; }));
  }
  const bool split = tiny > 0;
  if (split ? opposite == 0 : opposite * 50 <= pairs)
  {
    return {};
  }
  char share[32];
  std::snprintf(share, sizeof share, "%.1f", 100.0 * double(opposite) / double(pairs));
  return "The normals look inconsistently oriented: " + std::to_string(opposite) + " of " + std::to_string(pairs) +
    " neighbouring surfel pairs (" + share + " %, consistent input stays under 1 %) lie side by side with opposite "
    "normals. The surfel graph drops those pairs, so geodesics detour or cannot cross; orient the normals "
    "consistently ('Estimate Surfels' recomputes and orients those of a point set; for a mesh, orient its faces). " +
    (split ? "Single flipped surfels split off as components of their own (" + std::to_string(tiny) +
        " components of at most " + std::to_string(TinyComponent) + " surfels here). " : std::string()) +
    "Two sheets closer than about a quarter of their spacing read like this too.";
}

SurfelGraph SurfelGraph::fromEdges(const SurfelView& s, const std::vector<std::uint32_t>& ends)
{
  requirePoints(s, Who);
  const std::size_t n = s.count;
  SurfelGraph g;
  g.reorder(s.points, n);
  std::vector<std::vector<Candidate>> edges(1);
  edges[0].reserve(ends.size() / 2);
  for (std::size_t e = 0; e + 1 < ends.size(); e += 2)
  {
    if (ends[e] >= n || ends[e + 1] >= n)
    {
      throw Error(std::string(Who) + ": edge " + std::to_string(e / 2) + " refers to a point id beyond " +
        std::to_string(n) + " points.");
    }
    if (ends[e] != ends[e + 1])
    {
      const Index a = g.Rank[ends[e]], b = g.Rank[ends[e + 1]];
      edges[0].push_back({ a, b, static_cast<float>(g.length(a, b)) });
    }
  }
  float shortest = std::numeric_limits<float>::infinity(), longest = 0;
  for (const Candidate& edge : edges[0])
  {
    shortest = std::min(shortest, edge.Length);
    longest = std::max(longest, edge.Length);
  }
  std::vector<Index> offsets, targets;
  std::vector<float> lengths;
  compressRows(n, edges, offsets, targets, lengths);
  g.finish(std::move(offsets), std::move(targets), shortest, longest);
  return g;
}

void SurfelGraph::reorder(const float* points, std::size_t n)
{
  Order = mortonOrder(points, n);
  Rank.resize(n);
  Points.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i)
  {
    Rank[Order[i]] = static_cast<Index>(i);
    std::copy_n(points + 3 * std::size_t(Order[i]), 3, &Points[3 * i]);
  }
}

void SurfelGraph::finish(std::vector<Index>&& offsets, std::vector<Index>&& targets, float shortest, float longest)
{
  Offsets = std::move(offsets);
  Targets = std::move(targets);
  ShortestEdge = Targets.empty() ? 0 : shortest;
  LongestEdge = Targets.empty() ? 0 : longest;
  // Connected components by breadth-first search.
  const std::size_t n = Order.size();
  constexpr Index unset = std::numeric_limits<Index>::max();
  Component.assign(n, unset);
  ComponentCount = 0;
  std::vector<Index> queue;
  for (std::size_t seed = 0; seed < n; ++seed)
  {
    if (Component[seed] != unset)
    {
      continue;
    }
    const Index c = static_cast<Index>(ComponentCount++);
    Component[seed] = c;
    queue.assign(1, static_cast<Index>(seed));
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
      const Index v = queue[head];
      for (const Index* w = neighborsBegin(v); w != neighborsEnd(v); ++w)
      {
        if (Component[*w] == unset)
        {
          Component[*w] = c;
          queue.push_back(*w);
        }
      }
    }
  }
}

std::size_t SurfelGraph::memoryBytes() const
{
  return sizeof(float) * Points.capacity() +
    sizeof(Index) * (Order.capacity() + Rank.capacity() + Offsets.capacity() + Targets.capacity() +
                      Component.capacity());
}
} // namespace surfelkit
