// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A fold-free (bijective) spherical map of a closed genus-0 triangle mesh that fits the
// same distances as the Dense stress (SphericalMapping's Bijective option; not in the
// thesis).
//
// The stress of eqs. 3.2/3.3 sees only distances, so it cannot tell a patch from its
// mirror image: ears and limbs come out mirrored, folded over their rims (bunny00 20 %
// of the faces, camel 48 %); on elongated parts that fold is the stress's optimum (see
// SphericalMapping.h: a 3:1:1 spheroid folds too). Here orientation is a constraint
// instead:
//   1. Start: the Tutte embedding (uniform weights) of the mesh minus one triangle into
//      a triangle in the plane, lifted to the sphere by inverse stereographic
//      projection, then Moebius-centred (the vertex mean moved to the centre), the
//      centring redone with a guard if it turned any triangle (see moebiusCentre).
//      The start is fold-free but, being nearly conformal, crushes limbs: camel has
//      3,135 of its 19,536 triangles under the floor below.
//   2. Rounds. Each vertex gets a target: one damped Gauss-Newton step from its
//      position on its share of the stress (non-reference vertices: their n reference
//      distances plus PartnerCount partners whose distances are estimated through the
//      references, as in step 6, one in TermStride of these terms per round, rotating;
//      references: their column, every stride-th vertex so that at most 4,096 terms),
//      with the Gauss-Newton matrix as the local model of that share. The moves toward
//      the targets are averaged over mesh neighbours (estimation errors scatter them,
//      see step 6). With CoherentMoves all vertices then jump toward their targets at
//      once, the vertices of any triangle that would fall under its floor halving their
//      steps until none does.
//   3. Within a round, Gauss-Seidel sweeps over the vertices, one colour class at a
//      time (vertices of one colour share no face, so they move in parallel and the
//      result does not depend on the threads): each vertex minimises its quadratic
//      model plus the barrier -mu sum log det(x, a, b) over its incident faces (a, b
//      the face's other vertices, det > 0 for a correctly turned spherical triangle),
//      by Newton steps in its tangent plane. det(x, a, b) is linear in the tangent
//      offset of x, so each face is a half-plane there and the feasible set is the
//      1-ring's kernel, a convex polygon: the largest step that keeps every face
//      turned correctly is exact, and no face inverts but by rounding. mu is set per vertex from
//      its model and its edge lengths (see the .cpp) and falls over the rounds from
//      BarrierStart to BarrierEnd. A crushed part opens by about one ring per sweep, so
//      the vertices of triangles smaller than CrushedFraction of the mean get
//      CrushedSweeps more sweeps per round.
//   Every face also keeps det >= MinimumArea / 2 times its longest edge (or, if it is
//   already below, does not shrink), so that rounding the result to float does not
//   flip the faces at or above that floor. Faces still under it at the end (crushed by
//   the start and never reopened) can flip when rounded: camel had 94-122 inverted
//   triangles (0.49-0.62 %, below) in float, where in double 6-7 are, crushed faces
//   whose det is too small for its sign to be sure; so SphericalMapping keeps double.
// The terms carry the eq. 3.3 weights of the Dense fits when the caller gives them
// (ReferenceCell, VertexWeight). Measured (Dense n = 100, faces folded in float / eq. 3.3, load
// 2.6-5; uniform terms in brackets): bunny00 0 % / 0.1840 (0 % / 0.1859), camel 0.49 % /
// 0.2425 (0.01 % / 0.2739), armadillo 0 % / 0.2872 (0.002 % / 0.2966), homer 0 % /
// 0.1955 (0 % / 0.2073), blobby 0 % / 0.1433 (0 % / 0.1436); the unconstrained Dense
// map folds 20-49 % of the faces of the first four at 0.151-0.196. Time: 15.3 s for bunny00's 37,706 vertices at
// that load, linear in N per round (targets, sweeps) plus the crushed sweeps.
// The result is a local optimum that the options hardly move (bunny00, seed 1, eq. 3.3
// against 100 partners; 0.1838 with the defaults, Dense 0.1780, SquareInterpolated n = 5000
// 0.1798): 60 / 120 rounds 0.1830 / 0.1821; BarrierEnd 1e-5, TermStride 1, 100 partners,
// SmoothingPasses 1 or 10, BarrierStart 0.03 or 3: 0.1836-0.1849; twelve other outer
// triangles for the start 0.1818-0.1838 (the lowest stress had the lowest error). A start
// shaped like the folded Dense map was worse: Floater's embedding of its stereographic
// image (pole on a well-shaped triangle covered once; mean-value weights, uniform ones on
// the folded faces and two rings around them) is fold-free but has an error of 0.91,
// against about 0.28 for the uniform start: the mirrored patches are turned against the
// rest, so no fold-free map lies near the Dense one.
#include "mapping/SphericalStress.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace surfelkit
{
struct BijectiveProblem
{
  std::size_t N = 0, n = 0;                  // vertices, references
  const std::uint32_t* References = nullptr; // n vertex ids
  const float* ToReferences = nullptr;       // N x n geodesic lengths, vertex-major
  double Scale = 1;                          // the length that maps to normalised arc 1
  // The eq. 3.3 weights of the Dense fits (SphericalMapping.h, CellWeights/ErrorWeights),
  // null for uniform terms: the term of vertex j and reference k weighs
  // Cell[k] (W[j] + W[r_k]), that of j and a partner q W[j] + W[q] (uniform: Cell 1,
  // W 1/2, every term 1).
  const double* ReferenceCell = nullptr;     // n
  const double* VertexWeight = nullptr;      // N
  // Mesh faces (polygons split by surfaces/Polygons.h: fans when convex, concave ones
  // ear-clipped in the plane of Points), consistently oriented, closed, genus 0 (the
  // caller checks).
  const float* Points = nullptr;             // 3 * N, the mesh's vertices
  const std::int64_t* FaceOffsets = nullptr; // FaceCount + 1
  const std::int64_t* FaceIndices = nullptr;
  std::size_t FaceCount = 0;
};

struct BijectiveOptions
{
  int Rounds = 30;          // target updates
  int SweepsPerRound = 3;   // Gauss-Seidel sweeps toward one set of targets
  bool CoherentMoves = true; // all vertices toward their targets at once, guarded, before the sweeps
  int CrushedSweeps = 20;   // extra sweeps per round over the vertices of crushed triangles ...
  double CrushedFraction = 1e-3; // ... those smaller than this fraction of the mean triangle
  int TermStride = 2;       // non-references use every TermStride-th term per round (rotating)
  int PartnerCount = 50;    // estimated-distance partners per non-reference vertex
  int SmoothingPasses = 3;  // averaging of the moves over mesh neighbours
  double BarrierStart = 0.3;  // mu factor of the first round ...
  double BarrierEnd = 1e-3;   // ... and of the last (geometric in between)
  double MinimumArea = 2e-6;  // det floor per unit longest edge (float rounding moves a point by 6e-8)
  std::uint64_t Seed = 0;     // partners
};

struct BijectiveResult
{
  std::vector<SpherePoint> X;       // N unit vectors, fold-free
  std::size_t Triangles = 0;
  std::size_t FoldedAtStart = 0;    // triangles not turned the majority way by the start (0 expected)
  std::size_t BelowFloorAtStart = 0; // triangles of the start under the det floor (crushed)
  int Colours = 0;
  double StartSeconds = 0;
  // Where the rounds' time goes (summed over the rounds), and the work behind it.
  double TargetSeconds = 0, JointSeconds = 0, SweepSeconds = 0, CrushedSeconds = 0;
  std::size_t JointAttempts = 0; // guarded joint-move attempts (at most 40 per round)
  std::size_t CrushedVisits = 0; // vertices given the crushed sweeps, summed over the rounds
};

// Throws surfelkit::Error when the faces are missing or not triangulable, or the start's
// linear solve fails. progress gets fractions in [0, 1].
BijectiveResult bijectiveSphericalMap(const BijectiveProblem& problem, const BijectiveOptions& options,
  const std::function<void(double)>& progress = {});

// Triangles whose image on the sphere is turned against the majority, or degenerate,
// computed in double from the given (e.g. float-rounded) coordinates.
std::size_t countInvertedTriangles(const BijectiveProblem& problem, const std::vector<SpherePoint>& x);
} // namespace surfelkit
