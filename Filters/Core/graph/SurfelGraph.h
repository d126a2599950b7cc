// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The extended sphere-of-influence graph (eSIG) of thesis section 2.3.1.
//
// Vertex i gets a sphere of influence of radius r_i = max(distance to its k-th nearest
// neighbour, surfel radius); i and j are joined when their spheres meet
// (|p_i - p_j| <= r_i + r_j) and their normals differ by less than theta_t. Each vertex
// then drops its edges longer than Q3 + f * IQR of its own edge lengths, which removes
// the long edges a k-SIG grows across gaps.
//
// Not in the thesis: an edge is also dropped when its chord tilts out of the two
// surfels' mean tangent plane by more than half their normal angle plus a margin.
// On a smooth surface the chord lies in that plane to second order, and across one
// crease it tilts by at most half the normal angle; a steeper chord joins two sheets
// stacked along their normals (a flap over the surface, an eyelid, lips), which the
// normal test lets through because the sheets face the same way. The margin, 45 degrees,
// leaves noise its zigzag chords: with 30, the graph paths of the 100 % noise rows of
// thesis Table 2.6 came out 0.14-0.25 points of EG longer than with no tilt test; with
// 45 they are within 0.07 of it. The edge that took the surfelized camel's graph paths
// across a fold tilts 63 degrees at normals 29 degrees apart and goes with either.
//
// Storage is compressed sparse rows over the vertices reordered along a Morton curve:
// neighbouring surfels sit close in memory, which makes the kd-tree queries and the
// shortest-path searches 2-3x faster than in input order. Edge lengths are not stored:
// every weight is the Euclidean distance of its endpoints, recomputed from the reordered
// points, which halves the memory of the graph (about 4 bytes per half-edge).
#include "common/SurfelSet.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace surfelkit
{
struct SurfelGraphOptions
{
  int NeighborCount = 4;         // k of the k-SIG (thesis: 4)
  bool UseSurfelRadius = true;   // r_i = max(k-th neighbour distance, surfel radius)
  bool UseNormals = true;        // orientation pre-pruning
  double MaxNormalAngle = 100.0; // theta_t in degrees, "slightly more than a right angle"
  bool PruneLongEdges = true;    // per-vertex Q3 + f * IQR pruning
  double IQRFactor = 1.0;        // f (thesis: 1)
  double MaxChordTilt = 45.0;    // the margin in degrees of the tilt test; 90 turns it off
  bool JoinSharpCreases = true; // keep pairs beyond MaxNormalAngle on the two flat faces of a crease (.cpp)
};

class SurfelGraph
{
public:
  using Index = std::uint32_t;

  // Builds the eSIG of the surfels. Throws surfelkit::Error on bad input (empty set,
  // NaN/Inf coordinates, missing or zero normals/radii when the options need them,
  // duplicate points). progress, when given, receives fractions in [0, 1].
  static SurfelGraph build(const SurfelView& surfels, const SurfelGraphOptions& options = {},
    const std::function<void(double)>& progress = {});

  std::size_t vertexCount() const { return Order.size(); }
  std::size_t edgeCount() const { return Targets.size() / 2; }

  // The graph with exactly the given undirected edges (input ids), e.g. one built
  // earlier and passed along a pipeline as line cells. Throws on ids out of range.
  static SurfelGraph fromEdges(const SurfelView& surfels, const std::vector<std::uint32_t>& edgeEnds);

  // Connected components (computed once at build time).
  std::size_t componentCount() const { return ComponentCount; }

  // Of build()'s candidate pairs (spheres of influence meet; meetingPairs), those lying
  // side by side within both tangent planes with normals over 150 degrees apart (and
  // beyond MaxNormalAngle, so that the normal test drops them), and not the two sides of
  // a thin plate (SurfelGraph.cpp says how they differ): the trace of inconsistently
  // oriented normals.
  // Both 0 for fromEdges(); the second also when UseNormals is off.
  std::size_t meetingPairs() const { return MeetingPairs; }
  std::size_t oppositeSideBySidePairs() const { return OppositeSideBySidePairs; }
  // build() with UseSurfelRadius: the median over the surfels of radius / distance to the
  // k-th nearest neighbour, times sqrt(k / 4) (as if to the 4th; about 1 where the disks
  // cover the surface); else 0.
  float medianRadiusSpread() const { return MedianRadiusSpread; }

  // Calls visit(i, j, length) once per undirected edge, i < j, in input ids.
  template <class Visit>
  void forEachEdge(Visit&& visit) const
  {
    for (Index v = 0; v + 1 < Offsets.size(); ++v)
    {
      for (const Index* w = neighborsBegin(v); w != neighborsEnd(v); ++w)
      {
        if (Order[v] < Order[*w])
        {
          visit(Order[v], Order[*w], static_cast<float>(length(v, *w)));
        }
      }
    }
  }

  // Internal (Morton-ordered) layout, for the shortest-path code.
  Index internalId(Index inputId) const { return Rank[inputId]; }
  Index inputId(Index internal) const { return Order[internal]; }
  const float* internalPoint(Index internal) const { return Points.data() + 3 * std::size_t(internal); }
  const Index* neighborsBegin(Index internal) const { return Targets.data() + Offsets[internal]; }
  const Index* neighborsEnd(Index internal) const { return Targets.data() + Offsets[internal + 1]; }
  double length(Index a, Index b) const
  {
    const float* p = internalPoint(a);
    const float* q = internalPoint(b);
    const double dx = double(p[0]) - q[0], dy = double(p[1]) - q[1], dz = double(p[2]) - q[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  Index componentOfInternal(Index internal) const { return Component[internal]; }
  // Range of the edge lengths (0 and 0 without edges); sizes the shortest-path buckets.
  float shortestEdge() const { return ShortestEdge; }
  float longestEdge() const { return LongestEdge; }

  // Bytes held by the graph (points, order, adjacency, components).
  std::size_t memoryBytes() const;

private:
  // Sets Order, Rank and Points (Morton order).
  void reorder(const float* points, std::size_t n);
  // Takes the compressed rows and their length range, labels the connected components.
  void finish(std::vector<Index>&& offsets, std::vector<Index>&& targets, float shortest, float longest);

  std::vector<float> Points;     // 3 * N, internal order
  std::vector<Index> Order;      // internal -> input id
  std::vector<Index> Rank;       // input id -> internal
  std::vector<Index> Offsets;    // N + 1
  std::vector<Index> Targets;    // both directions of every edge
  std::vector<Index> Component;  // internal -> component id
  std::size_t ComponentCount = 0;
  std::size_t MeetingPairs = 0, OppositeSideBySidePairs = 0;
  float ShortestEdge = 0, LongestEdge = 0;
  float MedianRadiusSpread = 0;
};

// What to tell the user when the graph's input looks inconsistently oriented: more than
// 2 % of its candidate pairs are oppositeSideBySidePairs. Otherwise empty. Measured on
// consistent input, the share stays under 0.8 % (libcgal-demo's man.off at its vertices
// 0.74 %, camel 0.39 %, surfelized cow 0.33 %; noisy analytic surfaces and two sheets
// half a spacing apart 0; sheets closer than about a quarter spacing count, see the .cpp).
// With 5 % of the normals flipped at random it is 2.5-8 %, and
// with half of them flipped 14-50 %. (With 1 % flipped it is 0.6-1.8 %, but the graph
// then falls into dozens of components: a graph with components of at most 3 surfels
// is warned of any such pair.) Such input splits the graph or makes its paths detour,
// since the normal test drops the flipped pairs.
std::string normalOrientationWarning(const SurfelGraph& graph);

// What to tell the user when the surfel disks are too small to cover the surface they
// sample: medianRadiusSpread under 0.4 (disks by the surfelizer, at mesh vertices, from
// Estimate Surfels and on the sources read 0.6-11.3; see SurfelGraph.cpp), so that a
// model made of the disks has gaps (the Surfels model of Energy Geodesic: measured on the
// level-5 sphere with its radii scaled by 0.3, paths 3-7 % long, no other sign).
// Otherwise empty. A graph built without the radii (UseSurfelRadius off, fromEdges)
// carries no such median: it is then measured from the surfels (a k-NN pass).
std::string smallRadiusWarning(const SurfelGraph& graph, const SurfelView& surfels);
} // namespace surfelkit
