// SPDX-License-Identifier: BSD-3-Clause
#include "surfaces/AnalyticSurfaces.h"

#include "common/Error.h"
#include "common/Validate.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

namespace surfelkit
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
using Vec3 = Eigen::Vector3d;

void requirePositive(double value, const char* who, const char* what)
{
  if (!(value > 0.0) || !std::isfinite(value))
  {
    throw Error(std::string(who) + ": " + what + " must be a positive finite number, got " +
      std::to_string(value) + ".");
  }
}

// Any unit vector orthogonal to the unit vector n (the axis least aligned with n is
// crossed with it, so the result never degenerates).
Vec3 anyOrthogonal(const Vec3& n)
{
  const Vec3 axis = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : (std::abs(n.y()) < 0.6 ? Vec3::UnitY() : Vec3::UnitZ());
  return n.cross(axis).normalized();
}

// Largest distance from each sample to the samples it shares a triangle with.
void radiiFromTriangles(SurfelSet& s, const std::vector<std::uint32_t>& triangles)
{
  s.radii.assign(s.size(), 0.f);
  const float* p = s.points.data();
  for (std::size_t t = 0; t < triangles.size(); t += 3)
  {
    for (int e = 0; e < 3; ++e)
    {
      const std::uint32_t u = triangles[t + e], v = triangles[t + (e + 1) % 3];
      const double dx = double(p[3 * u]) - p[3 * v], dy = double(p[3 * u + 1]) - p[3 * v + 1],
                   dz = double(p[3 * u + 2]) - p[3 * v + 2];
      const float len = static_cast<float>(std::sqrt(dx * dx + dy * dy + dz * dz));
      s.radii[u] = std::max(s.radii[u], len);
      s.radii[v] = std::max(s.radii[v], len);
    }
  }
}

void storeTriangles(SurfelSet& s, const std::vector<std::uint32_t>& triangles)
{
  const std::size_t faces = triangles.size() / 3;
  s.faceOffsets.resize(faces + 1);
  for (std::size_t f = 0; f <= faces; ++f)
  {
    s.faceOffsets[f] = static_cast<std::int64_t>(3 * f);
  }
  s.faceIndices.assign(triangles.begin(), triangles.end());
}

void checkPerturbation(const SurfacePerturbation& p, const char* who)
{
  if (!(p.NoiseLevel >= 0.0 && p.NoiseLevel <= 1000.0))
  {
    throw Error(
      std::string(who) + ": NoiseLevel must be between 0 and 1000 %, got " + shortNumber(p.NoiseLevel) + ".");
  }
  if (!(p.NormalJitter >= 0.0 && p.NormalJitter <= 180.0))
  {
    throw Error(
      std::string(who) + ": NormalJitter must be between 0 and 180 degrees, got " +
      std::to_string(p.NormalJitter) + ".");
  }
  if (!(p.OutlierFraction >= 0.0 && p.OutlierFraction <= 10.0))
  {
    throw Error(
      std::string(who) + ": OutlierFraction must be between 0 and 10 (outliers per sample), got " +
      std::to_string(p.OutlierFraction) + ".");
  }
}

// One independent stream per perturbation kind, so the streams do not shift each other.
std::mt19937_64 stream(std::uint64_t seed, std::uint32_t kind)
{
  std::seed_seq seq{ static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), kind };
  return std::mt19937_64(seq);
}

// Expects a noise-free set with radii: centres on the surface, exact unit normals.
void applyPerturbation(SurfelSet& s, const SurfacePerturbation& p)
{
  const std::size_t n = s.size();
  if (n == 0)
  {
    return;
  }
  const std::vector<float> cleanPoints = p.OutlierFraction > 0 ? s.points : std::vector<float>();
  const std::vector<float> cleanNormals = p.OutlierFraction > 0 ? s.normals : std::vector<float>();

  if (p.NoiseLevel > 0)
  {
    std::mt19937_64 rng = stream(p.Seed, 1);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const double scale = p.NoiseLevel / 100.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      const double t = unit(rng) * scale * s.radii[i];
      for (int c = 0; c < 3; ++c)
      {
        s.points[3 * i + c] = static_cast<float>(s.points[3 * i + c] + t * s.normals[3 * i + c]);
      }
    }
  }

  if (p.NormalJitter > 0)
  {
    std::mt19937_64 rng = stream(p.Seed, 2);
    std::uniform_real_distribution<double> azimuth(0.0, 2.0 * Pi), polar(0.0, p.NormalJitter * Pi / 180.0);
    for (std::size_t i = 0; i < n; ++i)
    {
      const Vec3 normal = Vec3(s.normals[3 * i], s.normals[3 * i + 1], s.normals[3 * i + 2]).normalized();
      const Vec3 u = anyOrthogonal(normal), v = normal.cross(u);
      const double phi = azimuth(rng), theta = polar(rng);
      const Vec3 tilted = std::cos(theta) * normal + std::sin(theta) * (std::cos(phi) * u + std::sin(phi) * v);
      for (int c = 0; c < 3; ++c)
      {
        s.normals[3 * i + c] = static_cast<float>(tilted[c]);
      }
    }
  }

  if (p.OutlierFraction > 0)
  {
    const std::size_t extra = static_cast<std::size_t>(std::llround(p.OutlierFraction * double(n)));
    std::mt19937_64 rng = stream(p.Seed, 3);
    std::uniform_int_distribution<std::size_t> pick(0, n - 1);
    std::uniform_real_distribution<double> shift(-2.0, 2.0);
    s.points.reserve(3 * (n + extra));
    s.normals.reserve(3 * (n + extra));
    s.radii.reserve(n + extra);
    for (std::size_t m = 0; m < extra; ++m)
    {
      const std::size_t j = pick(rng);
      const double t = shift(rng) * s.radii[j];
      for (int c = 0; c < 3; ++c)
      {
        s.points.push_back(static_cast<float>(cleanPoints[3 * j + c] + t * cleanNormals[3 * j + c]));
        s.normals.push_back(s.normals[3 * j + c]);
      }
      s.radii.push_back(s.radii[j]);
    }
  }
}

// Sizes are only checked to be positive and finite, so the set made from them must
// still be one every algorithm accepts (common/Validate.h): a size of 1e39 gave infinite
// single-precision coordinates, one of 1e-50 radii of 0, and both went out silently.
void requireRepresentable(const SurfelSet& s, const char* who)
{
  const std::string hint = "the size or NoiseLevel takes the surfels out of single precision's range";
  requirePoints(s.view(), who, hint);
  requireRadii(s.view(), who, hint);
}

// Surfel ids and the triangles' corners are 32-bit. The outliers come on top (after
// checkPerturbation, so OutlierFraction is at most 10).
void requireCount(std::uint64_t samples, const SurfacePerturbation& p, const char* who)
{
  const double surfels = double(samples) * (1.0 + p.OutlierFraction);
  if (surfels > double(std::numeric_limits<std::uint32_t>::max()))
  {
    throw Error(std::string(who) + ": the resolution and OutlierFraction ask for " + shortNumber(surfels) +
      " surfels, more than the 4,294,967,295 that 32-bit ids can name.");
  }
}

void finish(SurfelSet& s, const std::vector<std::uint32_t>& triangles, const SurfacePerturbation& p, const char* who)
{
  radiiFromTriangles(s, triangles);
  storeTriangles(s, triangles);
  applyPerturbation(s, p);
  requireRepresentable(s, who);
}

void checkSamples(int samples, const char* who)
{
  if (samples < 2)
  {
    throw Error(std::string(who) + ": a path needs at least 2 samples.");
  }
}
} // namespace

SurfelSet makeSphere(int level, double radius, const SurfacePerturbation& perturb)
{
  const char* who = "makeSphere";
  if (level < 0 || level > 9)
  {
    throw Error(std::string(who) + ": the subdivision level must be between 0 and 9, got " + std::to_string(level) + ".");
  }
  requirePositive(radius, who, "the radius");
  checkPerturbation(perturb, who);

  // The mesh is kept with explicit edges (endpoints) and, per face, the ids of its three
  // edges. Splitting then needs no edge lookup: the midpoint of edge e becomes vertex
  // V + e, its halves become edges 2e and 2e + 1, and each face adds three inner edges.
  // That makes every level a few linear passes (level 9 has 3 million edges).
  std::vector<Vec3> vertices = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  std::vector<std::uint32_t> faces = { 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5 };
  std::vector<std::array<std::uint32_t, 2>> edges;
  std::vector<std::uint32_t> faceEdges(faces.size());
  for (std::size_t f = 0; f < faces.size(); f += 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = faces[f + k], b = faces[f + (k + 1) % 3];
      auto found = std::find_if(edges.begin(), edges.end(),
        [&](const std::array<std::uint32_t, 2>& e) { return (e[0] == a && e[1] == b) || (e[0] == b && e[1] == a); });
      if (found == edges.end())
      {
        edges.push_back({ a, b });
        found = edges.end() - 1;
      }
      faceEdges[f + k] = static_cast<std::uint32_t>(found - edges.begin());
    }
  }

  for (int step = 0; step < level; ++step)
  {
    const std::size_t nv = vertices.size(), ne = edges.size(), nf = faces.size() / 3;

    // Loop's masks: edge point 3/8 (a + b) + 1/8 (c + d) with c, d opposite the edge;
    // vertex point (1 - n beta) v + beta * (sum of its n neighbours).
    std::vector<Vec3> opposite(ne, Vec3::Zero());
    for (std::size_t f = 0; f < nf; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        opposite[faceEdges[3 * f + k]] += vertices[faces[3 * f + (k + 2) % 3]];
      }
    }
    std::vector<Vec3> ring(nv, Vec3::Zero());
    std::vector<int> valence(nv, 0);
    for (const auto& e : edges)
    {
      ring[e[0]] += vertices[e[1]];
      ring[e[1]] += vertices[e[0]];
      ++valence[e[0]];
      ++valence[e[1]];
    }
    std::vector<Vec3> next(nv + ne);
    for (std::size_t v = 0; v < nv; ++v)
    {
      const double n = valence[v];
      const double c = 3.0 / 8.0 + 0.25 * std::cos(2.0 * Pi / n);
      const double beta = (5.0 / 8.0 - c * c) / n;
      next[v] = ((1.0 - n * beta) * vertices[v] + beta * ring[v]).normalized();
    }
    for (std::size_t e = 0; e < ne; ++e)
    {
      next[nv + e] = (0.375 * (vertices[edges[e][0]] + vertices[edges[e][1]]) + 0.125 * opposite[e]).normalized();
    }

    std::vector<std::array<std::uint32_t, 2>> nextEdges(2 * ne + 3 * nf);
    for (std::size_t e = 0; e < ne; ++e)
    {
      const std::uint32_t mid = static_cast<std::uint32_t>(nv + e);
      nextEdges[2 * e] = { edges[e][0], mid };
      nextEdges[2 * e + 1] = { mid, edges[e][1] };
    }
    // The half of edge e that touches vertex v.
    auto half = [&](std::uint32_t e, std::uint32_t v) { return edges[e][0] == v ? 2 * e : 2 * e + 1; };
    std::vector<std::uint32_t> nextFaces(12 * nf), nextFaceEdges(12 * nf);
    for (std::size_t f = 0; f < nf; ++f)
    {
      const std::uint32_t* v = &faces[3 * f];
      const std::uint32_t* e = &faceEdges[3 * f];
      // Midpoint m_k of edge k = (v_k, v_k+1); inner edges i_k = (m_k, m_k+1).
      const std::uint32_t m[3] = { static_cast<std::uint32_t>(nv + e[0]), static_cast<std::uint32_t>(nv + e[1]),
        static_cast<std::uint32_t>(nv + e[2]) };
      const std::uint32_t inner = static_cast<std::uint32_t>(2 * ne + 3 * f);
      for (int k = 0; k < 3; ++k)
      {
        nextEdges[inner + k] = { m[k], m[(k + 1) % 3] };
      }
      // Corner k: (v_k, m_k, m_k-1), edges: half of e_k at v_k, inner i_k-1, half of e_k-1 at v_k.
      for (int k = 0; k < 3; ++k)
      {
        const int prev = (k + 2) % 3;
        const std::size_t o = 12 * f + 3 * k;
        nextFaces[o] = v[k];
        nextFaces[o + 1] = m[k];
        nextFaces[o + 2] = m[prev];
        nextFaceEdges[o] = half(e[k], v[k]);
        nextFaceEdges[o + 1] = inner + prev;
        nextFaceEdges[o + 2] = half(e[prev], v[k]);
      }
      const std::size_t o = 12 * f + 9;
      for (int k = 0; k < 3; ++k)
      {
        nextFaces[o + k] = m[k];
        nextFaceEdges[o + k] = inner + k;
      }
    }
    vertices.swap(next);
    edges.swap(nextEdges);
    faces.swap(nextFaces);
    faceEdges.swap(nextFaceEdges);
  }

  SurfelSet s;
  s.points.resize(3 * vertices.size());
  s.normals.resize(3 * vertices.size());
  for (std::size_t v = 0; v < vertices.size(); ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      s.points[3 * v + c] = static_cast<float>(radius * vertices[v][c]);
      s.normals[3 * v + c] = static_cast<float>(vertices[v][c]);
    }
  }
  finish(s, faces, perturb, who);
  return s;
}

namespace
{
// The level-`level` sphere with each point p replaced by place(p) and its normal by the
// normalised normalAt(place(p)); radii follow the moved triangles.
template <class Place, class NormalAt>
SurfelSet deformSphere(int level, Place&& place, NormalAt&& normalAt)
{
  SurfelSet s = makeSphere(level);
  for (std::size_t v = 0; v < s.size(); ++v)
  {
    const Vec3 p(s.points[3 * v], s.points[3 * v + 1], s.points[3 * v + 2]);
    const Vec3 q = place(p.normalized());
    const Vec3 n = normalAt(q).normalized();
    for (int k = 0; k < 3; ++k)
    {
      s.points[3 * v + k] = static_cast<float>(q[k]);
      s.normals[3 * v + k] = static_cast<float>(n[k]);
    }
  }
  const std::vector<std::uint32_t> triangles(s.faceIndices.begin(), s.faceIndices.end());
  radiiFromTriangles(s, triangles);
  return s;
}
} // namespace

SurfelSet makeEllipsoid(int level, double a, double b, double c)
{
  for (double axis : { a, b, c })
  {
    requirePositive(axis, "makeEllipsoid", "each semi-axis");
  }
  const Vec3 axes(a, b, c);
  return deformSphere(
    level, [&](const Vec3& u) { return Vec3(u.cwiseProduct(axes)); },
    [&](const Vec3& q) { return Vec3(q.cwiseQuotient(axes.cwiseProduct(axes))); });
}

SurfelSet makeRoundedCube(int level, double exponent)
{
  if (!(exponent >= 2.0) || !std::isfinite(exponent))
  {
    throw Error("makeRoundedCube: the exponent must be a finite number >= 2, got " + std::to_string(exponent) + ".");
  }
  auto powAbs = [&](double x, double e) { return std::pow(std::abs(x), e); };
  return deformSphere(
    level,
    [&](const Vec3& u) {
      const double norm = std::pow(powAbs(u.x(), exponent) + powAbs(u.y(), exponent) + powAbs(u.z(), exponent),
        1.0 / exponent);
      return Vec3(u / norm);
    },
    [&](const Vec3& q) {
      Vec3 g;
      for (int k = 0; k < 3; ++k)
      {
        g[k] = std::copysign(powAbs(q[k], exponent - 1.0), q[k]);
      }
      return g;
    });
}

SurfelSet makePlane(int nx, int ny, double size, const SurfacePerturbation& perturb)
{
  const char* who = "makePlane";
  if (nx < 2 || ny < 2)
  {
    throw Error(std::string(who) + ": the resolution must be at least 2 x 2, got " + std::to_string(nx) + " x " +
      std::to_string(ny) + ".");
  }
  requirePositive(size, who, "the size");
  checkPerturbation(perturb, who);
  requireCount(static_cast<std::uint64_t>(nx) * std::uint64_t(ny), perturb, who);

  const double h = size / (std::max(nx, ny) - 1);
  const double x0 = -0.5 * h * (nx - 1), y0 = -0.5 * h * (ny - 1);
  SurfelSet s;
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  s.points.resize(3 * n);
  s.normals.resize(3 * n);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const std::size_t id = static_cast<std::size_t>(j) * nx + i;
      s.points[3 * id] = static_cast<float>(x0 + i * h);
      s.points[3 * id + 1] = static_cast<float>(y0 + j * h);
      s.points[3 * id + 2] = 0.f;
      s.normals[3 * id] = 0.f;
      s.normals[3 * id + 1] = 0.f;
      s.normals[3 * id + 2] = 1.f;
    }
  }
  std::vector<std::uint32_t> triangles;
  triangles.reserve(6 * static_cast<std::size_t>(nx - 1) * (ny - 1));
  for (int j = 0; j + 1 < ny; ++j)
  {
    for (int i = 0; i + 1 < nx; ++i)
    {
      const std::uint32_t a = static_cast<std::uint32_t>(std::size_t(j) * nx + i), b = a + 1, c = b + nx, d = a + nx;
      triangles.insert(triangles.end(), { a, b, c, a, c, d });
    }
  }
  finish(s, triangles, perturb, who);
  return s;
}

SurfelSet makeCylinder(int nAround, int nAlong, double diameter, double height, const SurfacePerturbation& perturb)
{
  const char* who = "makeCylinder";
  if (nAround < 3 || nAlong < 2)
  {
    throw Error(std::string(who) + ": needs at least 3 samples around and 2 along, got " + std::to_string(nAround) +
      " x " + std::to_string(nAlong) + ".");
  }
  requirePositive(diameter, who, "the diameter");
  requirePositive(height, who, "the height");
  checkPerturbation(perturb, who);
  requireCount(static_cast<std::uint64_t>(nAround) * std::uint64_t(nAlong), perturb, who);

  const double r = 0.5 * diameter;
  SurfelSet s;
  const std::size_t n = static_cast<std::size_t>(nAround) * nAlong;
  s.points.resize(3 * n);
  s.normals.resize(3 * n);
  for (int j = 0; j < nAlong; ++j)
  {
    const double z = -0.5 * height + height * j / (nAlong - 1);
    for (int i = 0; i < nAround; ++i)
    {
      const double angle = 2.0 * Pi * i / nAround;
      const std::size_t id = static_cast<std::size_t>(j) * nAround + i;
      s.points[3 * id] = static_cast<float>(r * std::cos(angle));
      s.points[3 * id + 1] = static_cast<float>(r * std::sin(angle));
      s.points[3 * id + 2] = static_cast<float>(z);
      s.normals[3 * id] = static_cast<float>(std::cos(angle));
      s.normals[3 * id + 1] = static_cast<float>(std::sin(angle));
      s.normals[3 * id + 2] = 0.f;
    }
  }
  std::vector<std::uint32_t> triangles;
  triangles.reserve(6 * static_cast<std::size_t>(nAround) * (nAlong - 1));
  for (int j = 0; j + 1 < nAlong; ++j)
  {
    for (int i = 0; i < nAround; ++i)
    {
      // Counter-clockwise seen from outside: (angle, z) is a right-handed frame with e_r.
      const std::uint32_t a = static_cast<std::uint32_t>(std::size_t(j) * nAround + i),
                          b = static_cast<std::uint32_t>(std::size_t(j) * nAround + (i + 1) % nAround), c = b + nAround,
                          d = a + nAround;
      triangles.insert(triangles.end(), { a, b, c, a, c, d });
    }
  }
  finish(s, triangles, perturb, who);
  return s;
}

double planeGeodesicDistance(const Vec3& a, const Vec3& b)
{
  return (b - a).norm();
}

ExactGeodesic planeGeodesic(const Vec3& a, const Vec3& b, int samples)
{
  checkSamples(samples, "planeGeodesic");
  ExactGeodesic g;
  g.length = planeGeodesicDistance(a, b);
  g.path.reserve(samples);
  for (int i = 0; i < samples; ++i)
  {
    const double t = double(i) / (samples - 1);
    g.path.push_back((1.0 - t) * a + t * b);
  }
  return g;
}

namespace
{
Vec3 onSphere(const Vec3& p, const char* who)
{
  const double len = p.norm();
  if (!(len > 1e-300) || !std::isfinite(len))
  {
    throw Error(std::string(who) + ": a point at the sphere's centre (or not finite) has no projection.");
  }
  return p / len;
}

// The great-circle frame: unit a, unit tangent w at a towards b, and the angle.
void greatCircle(const Vec3& a, const Vec3& b, const char* who, Vec3& ua, Vec3& w, double& angle)
{
  ua = onSphere(a, who);
  const Vec3 ub = onSphere(b, who);
  // atan2 stays accurate for nearly identical and nearly antipodal points, acos does not.
  angle = std::atan2(ua.cross(ub).norm(), ua.dot(ub));
  const Vec3 tangent = ub - ua.dot(ub) * ua;
  w = tangent.norm() > 1e-12 ? Vec3(tangent.normalized()) : anyOrthogonal(ua);
}
} // namespace

double sphereGeodesicDistance(const Vec3& a, const Vec3& b, double radius)
{
  requirePositive(radius, "sphereGeodesicDistance", "the radius");
  Vec3 ua, w;
  double angle;
  greatCircle(a, b, "sphereGeodesicDistance", ua, w, angle);
  return radius * angle;
}

ExactGeodesic sphereGeodesic(const Vec3& a, const Vec3& b, double radius, int samples)
{
  const char* who = "sphereGeodesic";
  requirePositive(radius, who, "the radius");
  checkSamples(samples, who);
  Vec3 ua, w;
  double angle;
  greatCircle(a, b, who, ua, w, angle);
  ExactGeodesic g;
  g.length = radius * angle;
  g.path.reserve(samples);
  for (int i = 0; i < samples; ++i)
  {
    const double t = angle * i / (samples - 1);
    g.path.push_back(radius * (std::cos(t) * ua + std::sin(t) * w));
  }
  return g;
}

namespace
{
// Unrolled coordinates of the shorter way from a to b: start angle, signed angle step, z.
void unroll(const Vec3& a, const Vec3& b, const char* who, double& angleA, double& turn)
{
  if (!(std::hypot(a.x(), a.y()) > 1e-300) || !(std::hypot(b.x(), b.y()) > 1e-300) || !a.allFinite() ||
    !b.allFinite())
  {
    throw Error(std::string(who) + ": a point on the cylinder's axis (or not finite) has no projection.");
  }
  angleA = std::atan2(a.y(), a.x());
  turn = std::remainder(std::atan2(b.y(), b.x()) - angleA, 2.0 * Pi);
}
} // namespace

double cylinderGeodesicDistance(const Vec3& a, const Vec3& b, double radius)
{
  const char* who = "cylinderGeodesicDistance";
  requirePositive(radius, who, "the radius");
  double angleA, turn;
  unroll(a, b, who, angleA, turn);
  return std::hypot(radius * turn, b.z() - a.z());
}

ExactGeodesic cylinderGeodesic(const Vec3& a, const Vec3& b, double radius, int samples)
{
  const char* who = "cylinderGeodesic";
  requirePositive(radius, who, "the radius");
  checkSamples(samples, who);
  double angleA, turn;
  unroll(a, b, who, angleA, turn);
  ExactGeodesic g;
  g.length = std::hypot(radius * turn, b.z() - a.z());
  g.path.reserve(samples);
  for (int i = 0; i < samples; ++i)
  {
    const double t = double(i) / (samples - 1);
    const double angle = angleA + t * turn;
    g.path.emplace_back(radius * std::cos(angle), radius * std::sin(angle), (1.0 - t) * a.z() + t * b.z());
  }
  return g;
}
} // namespace surfelkit
