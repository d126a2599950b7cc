// SPDX-License-Identifier: BSD-3-Clause
// The handle test of point sets (graph/LevelSetHandles.h): a torus has one, closed
// genus-0 surfaces of several shapes have none, and the spherical mapping warns.
#include "graph/LevelSetHandles.h"
#include "common/Error.h"
#include "graph/ShortestPaths.h"
#include "graph/SurfelGraph.h"
#include "mapping/SphericalMapping.h"
#include "surfaces/AnalyticSurfaces.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace surfelkit;

namespace
{
// A torus around the z axis (tube radius r around a circle of radius R), u x v surfels
// on its parameter grid with outward normals and radii that cover the grid cells.
SurfelSet makeTorus(int u, int v, double R, double r)
{
  SurfelSet torus;
  for (int i = 0; i < u; ++i)
  {
    const double a = 2 * M_PI * i / u;
    for (int j = 0; j < v; ++j)
    {
      const double b = 2 * M_PI * j / v;
      const double ring = R + r * std::cos(b);
      torus.points.insert(torus.points.end(), { float(ring * std::cos(a)), float(ring * std::sin(a)), float(r * std::sin(b)) });
      torus.normals.insert(torus.normals.end(),
        { float(std::cos(b) * std::cos(a)), float(std::cos(b) * std::sin(a)), float(std::sin(b)) });
      const double cellU = 2 * M_PI * ring / u, cellV = 2 * M_PI * r / v;
      torus.radii.push_back(float(0.75 * std::hypot(cellU, cellV)));
    }
  }
  return torus;
}

LevelSetHandle handleOf(const SurfelSet& s)
{
  const SurfelGraph graph = SurfelGraph::build(s.view());
  EXPECT_EQ(graph.componentCount(), 1u);
  return findLevelSetHandle(graph, distanceField(graph, { 0 }));
}
} // namespace

TEST(LevelSetHandles, FindsTheTorusHandle)
{
  const SurfelSet torus = makeTorus(160, 48, 1.0, 0.35);
  const LevelSetHandle h = handleOf(torus);
  ASSERT_TRUE(h.Found);
  // From a point on the outer equator the front closes around the tube once it has
  // come half way round it (pi r = 1.1, against a largest distance of about pi (R + r)
  // = 4.2), and stays split in two until both halves meet on the far side of the ring.
  EXPECT_GT(h.Fraction, 0.15);
  EXPECT_LT(h.Fraction, 0.45);
  EXPECT_GE(h.ThresholdsShowing, 10);
  // The two fronts sit on either side of the source's tube section, about as far from
  // the z axis as the torus' centre circle.
  for (const auto& f : h.Fronts)
  {
    EXPECT_NEAR(std::hypot(f[0], f[1]), 1.0, 0.4);
  }
  EXPECT_GT(std::hypot(h.Fronts[0][0] - h.Fronts[1][0], h.Fronts[0][1] - h.Fronts[1][1]), 0.3);
}

TEST(LevelSetHandles, SeesNoneOnClosedGenusZeroSurfaces)
{
  const SurfelSet shapes[] = { makeSphere(6), makeEllipsoid(6, 3, 1, 1), makeRoundedCube(5, 6.0),
    makeEllipsoid(5, 1, 1, 0.15) };
  for (const SurfelSet& s : shapes)
  {
    const LevelSetHandle h = handleOf(s);
    EXPECT_FALSE(h.Found) << s.size() << " surfels: at " << h.Fraction;
  }
}

TEST(LevelSetHandles, SphericalMappingWarnsOnATorus)
{
  SphericalMappingOptions o;
  o.ReferenceCount = 20;
  o.PartnerCount = 0;
  const SphericalMappingResult torus = sphericalMapping(makeTorus(120, 36, 1.0, 0.35).view(), o);
  EXPECT_NE(torus.HandleWarning.find("a surface with a handle"), std::string::npos) << torus.HandleWarning;
  const SphericalMappingResult sphere = sphericalMapping(makeSphere(5).view(), o);
  EXPECT_EQ(sphere.HandleWarning, "");
  o.HandleSources = 0; // no test
  EXPECT_EQ(sphericalMapping(makeTorus(120, 36, 1.0, 0.35).view(), o).HandleWarning, "");
  o.HandleSources = -1;
  EXPECT_THROW(sphericalMapping(makeSphere(3).view(), o), Error);
}

TEST(LevelSetHandles, RefusesOptionsThatMakeNoTest)
{
  const SurfelSet sphere = makeSphere(3);
  const SurfelGraph graph = SurfelGraph::build(sphere.view());
  const std::vector<double> d = distanceField(graph, { 0 });
  LevelSetHandleOptions o;
  o.MinFrontSize = 0; // every surfel would be a front
  EXPECT_THROW(findLevelSetHandle(graph, d, o), Error);
  o = {};
  o.Thresholds = 1;
  EXPECT_THROW(findLevelSetHandle(graph, d, o), Error);
  EXPECT_THROW(findLevelSetHandle(graph, std::vector<double>(3, 0.0)), Error);
  EXPECT_FALSE(findLevelSetHandle(graph, d).Found);
}
