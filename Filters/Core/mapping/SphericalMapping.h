// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Dense spherical mapping of a closed genus-0 surfel set (thesis 3.2).
//
// n reference surfels are picked by farthest point sampling on the eSIG; one shortest-
// path run per reference gives the n x N geodesic distances, divided by the scale D
// (the length that maps to antipodal points, normalised arc 1): twice the mean geodesic
// distance (over the fields of the error samples below), so that the mean maps to a
// quarter great circle as on a sphere (there D is the diameter; see
// SphericalMapping.cpp for why not the diameter elsewhere).
//   Step 1: the references go onto the sphere minimising the square stress (eq. 3.1)
//           on normalised arc lengths (Elad & Kimmel), started from spherical classical
//           scaling and run by conjugate gradients; Dense starts coarse to fine (the
//           first 10 references by classical scaling, the others interpolated, then
//           all), which keeps limbs from starting mirrored (see SphericalMapping.cpp).
//   Step 2: every other surfel starts at the Franke-Nielson (modified Shepard)
//           interpolation of its geodesically nearest references.
//   Dense runs steps 1-2 twice, with 10 and with 30 references placed first, and goes
//   on from the start of lower S_D (eq. 3.2): which one escapes a mirrored basin
//   depends on the references (bunny00 at seed 4: 0.2086 -> 0.1916).
//   Step 3: the non-reference surfels minimise the rectangular stress (eq. 3.2).
//   Step 4: relaxation: the references move against all N surfels, then the others
//           follow again.
//   Step 5: the solution is turned by 90 degrees about the x axis and relaxed once
//           more with the surfels near the new poles held (the thesis' cure for its
//           pole instability; see SphericalMapping.cpp).
//   Step 6 (ours, Dense): PartnerRounds rounds in which every non-reference surfel is
//           fitted against its references and PartnerCount random surfels too, with
//           the distances estimated through the references (triangle-inequality bounds
//           from the matrix, so memory stays O(nN)); after steps 3-5, none when
//           Iterations is 0; see SphericalMapping.cpp.
// Mesh start (ours, Dense on a mesh, MeshStartRounds > 0): after steps 3-6, x is
// replaced by MeshStartRounds rounds of the Bijective mode's fold-free map (below, from
// its own Tutte start) and goes through step 3 again; if that alone ends below the S_D
// of the first result, steps 4-6 follow, and the new result is kept when its S_D is
// lower and its error on V not higher (a mesh the fold-free map cannot start from keeps
// the first result). Every start of steps 1-2 can lie in
// a mirrored basin that the fold-free map does not share: bunny00 at the default seed 0
// ends at .1972 from both first levels (SquareInterpolated n = 5000 .1961), and at .1735
// from the mesh start. Measured, n = 100, eq. 3.3 against 100 partners, seeds 0-5
// (BenchSphericalMapping --mesh-start-rounds 0 / 1): bunny00 seed 0 as above, seeds 1-5
// unchanged (.1780 .1963 .1815 .1916 .1697); camel, armadillo and homer unchanged at all
// six; blobby unchanged (at seed 3 the S_D alone would keep .1409 against .1405; V
// does not). It costs the start, a round and a step 3 where it is not kept (camel
// 0.15 s, bunny00 about 1 s, a 134,000-vertex ellipsoid mesh 12 s of 35 s), steps 4-6
// again where it is (bunny00 seed 0: 9.5 s against 5.0 s).
// Weights in steps 3-6 (ours, Dense; CellWeights, ErrorWeights): the fits minimise the
// expectation of eq. 3.3 over its random partners, the sum over pairs (i, j) of
// (W_i + W_j) (d_ij - delta_ij)^2 with W_i = 1 / mean_j delta_ij^2 (eq. 3.3 divides each
// surfel's sum by its sum of delta^2, and a pair counts in both surfels' sums), not the
// uniform stress. The references stand for all surfels in those sums: farthest point
// sampling spreads them by geodesic length, not by surfel count, so the terms of
// reference k carry the number of surfels nearest it (its cell, times n / N), and W_i
// is estimated from the matrix row with those cell weights. After step 3 each reference
// moves by the mean move of its eSIG neighbours (see carryReferences). Measured, Dense
// n = 100, eq. 3.3 against 1000 partners (against 100 the differences are within the
// sampling noise), uniform -> weighted: bunny00 0.1776 -> 0.1766, camel 0.1742 -> 0.1726,
// armadillo 0.1997 -> 0.1947, homer 0.1453 -> 0.1442, blobby 0.1398 -> 0.1387, 3:2:1
// ellipsoid level 5 0.12376 -> 0.12362, level 6 0.12426 -> 0.12413; the cell weights
// alone give most of it.
// Steps 4-5 (then 3) repeat up to Iterations times, while the stress and the error of
// eq. 3.3 against ValidationSampleCount held-out random surfels V (not in S_r; their
// fields cost |V| more shortest-path runs) drop by more than Tolerance; a round that
// raised that error is undone (relaxing the references can lower S_D and still worsen
// the mapping, see SphericalMapping.cpp).
// Memory is O(nN): the distances are stored as n floats per surfel, never N x N.
//
// Bijective (Dense, meshes only; off by default): steps 3-6 are replaced by
// bijectiveSphericalMap (mapping/BijectiveRefinement.h), which starts from a fold-free
// Tutte embedding and fits the same distances without ever turning a triangle over, so
// ears and limbs are not mirrored; the error is higher on limbed models (Dense n = 100,
// seed 1, BenchSphericalMapping --bijective on / off: bunny00 0.184 against 0.178,
// homer 0.194 against 0.150, camel 0.268 against 0.173, bull 0.248 against 0.159, with
// 0-0.7 % folded faces against 19-49 %; bull's 86 of 12,396 are the most). A point set
// is refused (the start and the guard need triangles); FoldRepair is skipped.
// The folds are the stress's own optimum on elongated parts, not a failure to find a
// fold-free one. A fold-free map covers the sphere once, so the girth loop whose image
// halves the sphere's area maps onto a curve at least 2 pi long (the isoperimetric
// inequality), 2 in normalised arc, however short the girth; a map that folds the part
// in two along its length lays each girth loop onto a doubled arc and spares that
// stretch. Measured on spheroids (BenchSphericalMapping --models
// ellipsoid_A_2_2_level6, A = 3, 4, 6, 12; 16,386 vertices, Dense n = 100, seeds 1 / 2 / 3,
// RMS, faces folded):
//   axes 1.5:1:1  default .0734 / .0719 / .0717, 0 %;      Bijective .0738 / .0722 / .0721
//        2:1:1            .1308 / .1281 / .1275, <0.01 %;             .1310 / .1284 / .1279
//        3:1:1            .1913 / .1795 / .1774, 41-49 %;             .2163 / .2094 / .2100
//        6:1:1            .1575 / .1460 / .1534, 49-50 %;             .2196 / .2003 / .2168
// (Bijective 0 % folded throughout; the baseline SquareInterpolated n = 5000 on the
// 3:1:1 spheroid, seed 1: .1912 with 48.5 % folded). Where the optimum is fold-free,
// the bijective map reaches it (within 0.6 %); from axis ratio 3 on, a smooth convex
// surface folds half its faces under eq. 3.2, the baseline's as much as Dense's, and a
// fold-free map costs 13-41 %. Bunny00's ears and the limbs of camel, armadillo and
// homer are elongated parts of this kind.
//
// Method SquareInterpolated is the baseline of Elad & Kimmel: step 1 on the n
// references only (square n x n matrix), then step 2 as the final answer.
//
// The mapping error of surfel i (eq. 3.3) is
//   eps_i = sqrt(sum_j (d_ij - delta_ij)^2 / sum_j delta_ij^2)
// over ErrorSampleCount random surfels j (d the normalised arc, delta the normalised
// geodesic distance), the same set for both methods under one Seed.
// RMSMappingError is sqrt(mean_i eps_i^2) over all N surfels. The thesis prints eq. 3.3
// with one sum sign and delta_ij^2 under the fraction bar; read literally (each term
// divided by its own delta_ij^2) it is undefined for j = i, grows with sqrt(|S_r|), and
// could not give the published 0.13-0.15 (100 terms of relative error ~0.15 sum to
// ~1.5), so the sum is read as covering the denominator too, which is also the form of
// eqs. 3.1 and 3.2. Both methods use the same S_r and the same scale D.
//
// Input checks (the mapping is only defined for a closed genus-0 surface):
// - with faces (a mesh): Euler characteristic V - E + F must be 2, with no boundary and
//   no non-manifold edges (this finds handles);
// - always: the eSIG must be one connected component;
// - without faces (a point set): at most max(8, N / 500) surfels may lie on the rim of a
//   hole (rimSurfelCount: boundary surfels, around which an angular gap wider than
//   BoundaryGapDegrees opens both to their eSIG neighbours and to the disks that reach
//   theirs (boundarySurfels), in groups of at least RimGroup), which finds holes and open
//   surfaces. Sharp corners look like boundaries to the gap test in part (of a triangular
//   prism's, total angle 240 degrees, 1-2 surfels each; of a cube's, 270, none), as do
//   the tips of spikes and thin pleats, but in small groups, and so do holes narrower
//   than a few disks: more boundary surfels than allowed, all in small groups, get a
//   warning (GapWarning), not an error. Handles of a point set get a warning too
//   (HandleWarning, findLevelSetHandle: the distance front of one of the first
//   HandleSources references meets one piece of the rest in two loops). Measured on
//   libcgal-demo's one-piece manifold meshes surfelized to 20,000 and taken as point sets
//   (BenchPointSetTopology, seed 0; 124 with a one-piece eSIG): of 39 open ones 38 are
//   refused (ChineseDragon-10kv's hole of 6 edges is covered by its disks); of 60 of
//   genus 0 none is refused, 49 are mapped without a warning, 9 with the gap warning
//   (cactus, cow, hand, homer, icosahedron, oblong, oblong-shuffled, triceratops, u,
//   which counting every boundary surfel refused) and 2 with the handle warning (camel,
//   man: their eSIG bridges parts that nearly touch); of 25 with handles 1 is refused, 20
//   get a warning (boeing the gap warning alone) and 4 none (anchor, anchor_dense,
//   couplingdown, femur). One handle source warned on 15 of the 25. At 80,000 surfels
//   the rule refuses bull and cow (groups of 41 and 97 surfels, where the sets with holes
//   have at least 158), against bull, cow and man. On the level-6 sphere 20 holes of 2
//   mean disk radii give the warning, 60 of 2.5 are refused. (The Euler characteristic
//   of the eSIG's clique complex would be exact, but the eSIG is too dense for counting
//   its cliques: over 300 per surfel on most real models.)
// - a point set surfelized from a mesh whose topology is given (SourceMesh.Known): that
//   mesh must be one closed piece of Euler characteristic 2, and the boundary and handle
//   tests are skipped, which is exact.
#include "common/SurfelSet.h"
#include "graph/SurfelGraph.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace surfelkit
{
enum class SphericalMappingMethod
{
  Dense,             // this thesis: rectangular n x N stress
  SquareInterpolated // Elad & Kimmel on n references, the rest interpolated
};

// The topology of the mesh a point set was surfelized from (SurfelizeResult, or the
// field data of Surfelize Mesh's output), which the point-set tests only guess at.
struct SourceMeshTopology
{
  bool Known = false;
  std::int64_t EulerCharacteristic = 0;
  std::size_t Components = 0, BoundaryEdges = 0, NonManifoldEdges = 0;
};

struct SphericalMappingOptions
{
  SphericalMappingMethod Method = SphericalMappingMethod::Dense;
  int ReferenceCount = 100;        // n (clamped to N); at least 4
  std::uint64_t Seed = 0;          // farthest point sampling start and error sample
  int Iterations = 3;              // outer iterations of steps 3-5 (Dense)
  double Tolerance = 1e-4;         // stop steps 3-5 when the stress drops by less (relative)
  int MaxConjugateGradientIterations = 1000; // step 1
  double ConjugateGradientTolerance = 1e-7;   // step 1: stop when the stress changes by less (relative)
  int ErrorSampleCount = 100;      // |S_r| of eq. 3.3
  int ValidationSampleCount = 16;  // Dense: |V|, the held-out check of the relaxation (0: none)
  int PartnerCount = 100;          // Dense step 6: random partners per surfel (0: no step 6)
  int PartnerRounds = 1;           // Dense step 6: rounds, each checked on V (one: 3.7 s on 134,345 surfels at load 4)
  bool CellWeights = true;         // Dense steps 3-6: a reference's terms weigh the surfels nearest it (see the top)
  bool ErrorWeights = true;        // Dense steps 3-6: a pair (i, j) weighs W_i + W_j (see the top)
  bool FoldRepair = false;         // after the last step, both methods; see repairFolds (off: it does not reach 1 %)
  int FoldRepairRounds = 3;        // guarded passes of the repair
  bool Bijective = false;          // Dense, meshes only: a fold-free map instead of steps 3-6 (BijectiveRefinement.h)
  int BijectiveRounds = 30;        // its target updates (each one damped Gauss-Newton step, then 3 guarded sweeps)
  int MeshStartRounds = 1;         // Dense on a mesh: the mesh start's bijective rounds (see the top; 0: no mesh start)
  double PoleAngle = 10.0;         // degrees: step 5 holds surfels this close to a pole
  double BoundaryGapDegrees = 150; // see the input checks above
  int HandleSources = 6;           // point sets: the handle test sweeps this many first references (at most n; 0: none)
  SourceMeshTopology SourceMesh;   // point sets: Known replaces the boundary and handle tests (see above)
  SurfelGraphOptions Graph;
};

// Faces of a mesh input (the layout of SurfelSet::faceOffsets / faceIndices).
struct MeshFaces
{
  const std::int64_t* Offsets = nullptr; // faceCount + 1 entries
  const std::int64_t* Indices = nullptr;
  std::size_t FaceCount = 0;
};

struct MeshTopology
{
  std::int64_t EulerCharacteristic = 0; // V - E + F, V = all surfels
  std::size_t BoundaryEdges = 0;         // edges of one face
  std::size_t NonManifoldEdges = 0;      // edges of more than two faces
  std::size_t MisorientedEdges = 0;      // edges two faces run the same way (faces not consistently oriented)
};
MeshTopology meshTopology(std::size_t vertexCount, const MeshFaces& faces);

// Surfels around which both their eSIG neighbours and the disks reaching theirs
// (|p_i - p_j| <= r_i + r_j, the widest 1 % of the disks left out) leave an angular gap
// wider than gapDegrees (fewer than 3 directions count as a gap). Directions are taken in the surfel's tangent plane after
// removing the chord's component along the pair's mean normal, so that a crease that
// bends by more than 90 degrees does not fold the far face onto the near side.
std::vector<std::size_t> boundarySurfels(const SurfelGraph& graph, const SurfelView& surfels, double gapDegrees);

// How many of the boundary surfels (boundarySurfels) lie in groups of at least minGroup,
// two surfels grouped when |p_i - p_j| <= 2 (r_i + r_j): the rim of a hole is one long
// group, while the tips of spikes and thin pleats, which show gaps too, make small ones.
constexpr std::size_t RimGroup = 8;
std::size_t rimSurfelCount(
  const SurfelView& surfels, const std::vector<std::size_t>& boundary, std::size_t minGroup = RimGroup);

struct SphericalMappingResult
{
  // 3 * N, unit vectors, input order. Double: a fold-free map can hold triangles too
  // small for float (rounding to float turned 116 more of camel's Bijective faces over).
  std::vector<double> SphereCoordinates;
  std::vector<float> MappingError;      // N, eps_i of eq. 3.3
  double RMSMappingError = 0;
  std::vector<std::uint32_t> References;     // input ids, in sampling order
  std::vector<std::uint32_t> ErrorSamples;   // S_r of eq. 3.3
  double DistanceScale = 0;                  // D, the normalisation (see the top)
  double Stress = 0;          // Dense: S_D of eq. 3.2; SquareInterpolated: S_C (eq. 3.1) of the references
  int OuterIterations = 0;    // relaxation rounds (steps 4-5) kept
  bool RelaxationRejected = false; // Dense: a round raised the validation error and was undone
  int PartnerRoundsKept = 0;  // Dense: rounds of step 6 kept
  bool PartnerRejected = false; // Dense: a round of step 6 raised the validation error and was undone
  double ValidationError = 0; // Dense: eq. 3.3 against V (RMS) of the final mapping
  bool MeshStartKept = false; // Dense on a mesh: the result came from the mesh start (lower S_D)
  int ConjugateGradientIterations = 0; // step 1
  // N: 1 where the mapping folds: with faces, on a face turned over on the sphere
  // (foldedFaces, exact); without, where the local orientation flips (foldedSurfels).
  std::vector<std::uint8_t> Folded;
  double FoldedFraction = 0;
  bool FoldRepaired = false;         // the repair ran
  double FoldedFractionBeforeRepair = 0; // folded surfels before it (= FoldedFraction without it)
  std::size_t PatchesReflected = 0;  // mirrored patches it turned back
  bool Bijective = false;            // the bijective mode ran
  // Bijective mode: triangles turned the wrong way (crushed ones; camel 6 of 19,536, bull 86 of 12,396).
  std::size_t InvertedTriangles = 0;
  std::string NormalOrientationWarning; // normalOrientationWarning of the eSIG (empty: none)
  std::string HandleWarning;            // point sets: findLevelSetHandle found one (empty: none)
  std::string GapWarning;               // point sets: many boundary surfels, all in small groups (empty: none)
  std::size_t BijectiveJointAttempts = 0; // bijective mode: guarded joint-move attempts, all rounds
  std::size_t BijectiveCrushedVisits = 0; // bijective mode: vertices given crushed sweeps, summed over the rounds
  // Wall-clock seconds per stage, in order ("graph", "distances", "steps1and2", ...).
  std::vector<std::pair<std::string, double>> Seconds;
};

// Throws surfelkit::Error (one message that says why) on bad input or options.
// progress, when given, is called from the calling thread with fractions in [0, 1].
// faces may be null (a point set).
SphericalMappingResult sphericalMapping(const SurfelView& surfels, const SphericalMappingOptions& options = {},
  const std::function<void(double)>& progress = {}, const MeshFaces* faces = nullptr);

// The fold check of Folded for point sets (and of the fold repair; meshes report
// foldedFaces): for surfel i, M = sum_k v_k u_k^T over its eSIG
// neighbours k, u_k the offset p_k - p_i in the surfel's tangent plane (basis oriented by
// its normal) and v_k the offset x_k - x_i in the sphere's tangent plane at x_i (oriented
// by x_i). det M > 0 where the mapping keeps the orientation; a surfel is folded when
// its sign differs from that of most surfels (a mirrored mapping is as good) or is 0
// (surfels mapped onto one spot).
std::vector<std::uint8_t> foldedSurfels(
  const SurfelGraph& graph, const SurfelView& surfels, const std::vector<double>& sphereCoordinates);

// The fold repair (not in the thesis; FoldRepair, off by default). The stress sees only
// distances, so a patch (an ear, a limb) can come out as its mirror image, folded over
// its rim, at about the same stress: the map is then not bijective.
//   1. Every eSIG-connected patch of folded surfels (foldedSurfels) is reflected across
//      the great circle fitted to the images of its rim (the plane through the centre
//      nearest them); kept only where it leaves fewer misoriented fan triangles in the
//      patch and its rim (fan: the nearest neighbour in each of 8 tangent-plane sectors,
//      in angular order).
//   2. FoldRepairRounds guarded passes: the surfels of misoriented fans move to the
//      mean of their neighbours (untangling); all move at once, and the surfels around
//      any fan that got more misoriented triangles halve their steps (6 times, then
//      drop them). So no pass folds a fan triangle that was not folded. (Stress moves,
//      step 4's fits, under the same guard gained nothing in eq. 3.3 and left more
//      folds: the stress prefers the mirrored patch.)
// A map with no surfel folded by that test is left as it is (a mesh's FoldedFraction,
// from its faces, can differ). Measured (Dense n = 100, faces folded,
// eq. 3.3): bunny00 20.5 % -> 2.4 %, 0.180 -> 0.226; camel 48.5 -> 13.2 %, 0.170 -> 0.331;
// armadillo 41.5 -> 4.9 %, 0.196 -> 0.379; homer 43.0 -> 6.7 %, 0.151 -> 0.290: short of
// 1 % and at a high cost in error, hence off by default.
// This function is that repair for a given map (both methods use it); it returns the
// patches reflected.
// sphereCoordinates is 3N unit vectors in input order, changed in place (points not
// moved keep their values).
std::size_t repairFolds(
  const SurfelGraph& graph, const SurfelView& surfels, std::vector<double>& sphereCoordinates, int rounds = 3);

// The mesh check of that measure (for inputs with faces, e.g. surfels at mesh vertices):
// each face's image on the sphere (the triangles of the fan from its first vertex) is
// oriented by the sign of ((x_b - x_a) x (x_c - x_a)) . (x_a + x_b + x_c), i.e. as seen
// from outside the sphere. With consistently oriented faces (MisorientedEdges == 0) a
// fold-free mapping turns them all one way; a face is folded when its sign differs from
// that of most faces (a mirrored mapping is as good) or is 0. Surfels on a folded face
// are marked in OnFoldedFace. Throws surfelkit::Error for an index out of range.
struct FaceFolds
{
  std::size_t Faces = 0, Positive = 0, Negative = 0, Folded = 0;
  std::vector<std::uint8_t> OnFoldedFace; // per surfel (sphereCoordinates.size() / 3)
};
FaceFolds foldedFaces(const MeshFaces& faces, const std::vector<double>& sphereCoordinates);
} // namespace surfelkit
