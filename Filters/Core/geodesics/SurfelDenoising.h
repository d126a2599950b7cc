// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Noise of a surfel set, measured from the set itself, and the bandwidth of the MLS
// surface that averages it, for the energy-minimising geodesics on noisy surfels.
//
// Why: on noisy input the nearest-disk distance makes the minimised path follow the
// individual disks. Where they scatter above and below the surface the path comes out
// long (it climbs over the noise); where the surface curves, the disks shifted to the
// concave side offer a shortcut and the path comes out short. Both errors scale with
// the noise amplitude, not with the sampling, so more control points do not help.
// Moving every disk onto an MLS surface whose bandwidth covers enough neighbours to
// average the noise removes the cause (DiskDistance does it disk by disk); on clean
// input the measured level is ~0 and the disks are used as they are.
#include "common/SurfelSet.h"

#include <Eigen/Core>

namespace surfelkit
{
class MlsSurface;

// Median distance of the surfel centres to the default MLS surface (APSS sphere fit,
// h = 2 mean radii: exact on planes and spheres, close on smooth surfaces) over the mean
// surfel radius, from an even subsample of at most `samples` surfels. Uniform offsets in
// [-a r, a r] along the normal give about a / 2 minus what the MLS itself follows; the
// median ignores outliers and the few surfels at sharp features.
double estimateNoiseLevel(const SurfelView& surfels, std::size_t samples = 2000);

// MLS bandwidth factor (times the mean radius) that averages noise of the given level.
// Averaging over the ~(h / r)^2 surfels in the bandwidth leaves bumps of height
// ~ level r (r / h) and width ~ h, so a path over them is too long by ~ level^2 (r / h)^4:
// h grows as sqrt(level). The constant 9 was measured on the noisy spheres, planes and
// cylinders of BenchEnergyGeodesics (the same for all): smaller bandwidths leave noise
// in the planes, larger ones let the sphere fit's error on the cylinder (it is no
// sphere; the error grows as h^2) take over. Never below the default 2.
double noiseAveragingBandwidth(double level);

// The farthest the noise-averaging surface may move a surfel (see averagedSurfel), from
// the shifts of an even subsample of at most `samples` surfels (an unsupported one counts
// as 0), in units of level times the mean radius. Where the input is noisy and nothing else, the median shift is about
// one level (the noise the averaging removes; measured 1.02-1.07 on the uniform noise of
// BenchEnergyGeodesics' rows, 1.01 on libcgal-demo's sphere_20k.xyz), and the limit is 8
// levels: Gaussian noise has tails (sphere_20k.xyz: 5.8 % of the surfels beyond 3
// levels, the largest 7.2), which a tighter limit leaves where they are, off the surface
// (a path that ends on one is too long by its offset: EG 2.2 % against 0.10 % there).
// Where the median is over 1.5 levels the averaging also moves the surface itself: on
// coarse clean models whose relief reads as noise (libcgal-demo's bull, camel and
// elephant vertices with estimated normals: 2.2-3.6) it bridges parts, and the limit is
// 3 levels (bull with the plane-fit normals: EG 3.8 %, against 5.0 % at 5 levels).
double averagingShiftLimit(const SurfelView& surfels, const MlsSurface& averaging, double level,
  std::size_t samples = 2000);

// Surfel centre c moved onto the noise-averaging surface: its projection there and the
// surface normal (moved and normal may be c itself: c is read before they are written).
// False, with nothing moved, where the surface has no support near c or would move it
// farther than maxShift (then the MLS surface bridges parts of a coarse model rather
// than averaging noise: see GeodesicSolver.cpp). The MLS surface model on noisy input
// fits the surfels this moves, moved, and leaves the others out: they are outliers, or
// lie on a second layer of a scan (libcgal-demo's blobby.xyz: its eSIG path crosses 4
// of them, 3 radii off the averaged surface, and a fit that kept them followed them:
// 3.8x the eSIG path). An outlier out of reach of every other surfel supports a fit of
// its own and is kept; it is then too far from the rest to enter a projection near the
// surface.
bool averagedSurfel(const MlsSurface& averaging, const Eigen::Vector3d& c, double maxShift, Eigen::Vector3d& moved,
  Eigen::Vector3d& normal);
} // namespace surfelkit
