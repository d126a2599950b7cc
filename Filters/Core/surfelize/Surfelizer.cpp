// SPDX-License-Identifier: BSD-3-Clause
#include "Surfelizer.h"

#include "common/Error.h"
#include "common/Parallel.h"
#include "surfaces/CoveringRadius.h"
#include "surfaces/Polygons.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <iomanip>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <thread>

namespace surfelkit
{
namespace
{
using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

Vec3 pointAt(const float* points, std::uint32_t i)
{
  return Vec3(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
}

Vec3 toVec(const std::array<double, 3>& a)
{
  return Vec3(a[0], a[1], a[2]);
}

// floor(x) and ceil(x) as int, for x within int range (pixel indices): the values of
// static_cast<int>(std::floor(x)) and of ceil, in a few instructions (without SSE4.1's
// rounding instruction std::floor is a long sequence, and these run per row and disk).
inline int floorInt(double x)
{
  const int i = static_cast<int>(x);
  return i - (x < i);
}

inline int ceilInt(double x)
{
  const int i = static_cast<int>(x);
  return i + (x > i);
}

// Distance from p to the segment ab (2-D and 3-D alike).
template <class V>
double segmentDistance(const V& p, const V& a, const V& b)
{
  const V ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Calls body(chunk, begin, end) for the chunks of [0, n), chunk c being [n c / chunks,
// n (c + 1) / chunks), on up to one thread per core that take the chunks in turn: a
// thread held up on a shared machine leaves its share to the others, and passes that
// count per chunk, then write at the counted offsets, agree on the chunks.
template <class Body>
void forChunks(std::size_t chunks, std::size_t n, Body&& body)
{
  parallelItems(chunks, [&](std::size_t c) { body(c, n * c / chunks, n * (c + 1) / chunks); });
}

// Items (faces, vertices, triangles, edges; slots: 3 times as many) from which a pass of
// the mesh cleaning splits into chunks: below, a thread costs about what it saves.
constexpr std::size_t PrepareGrain = 32768;

// Chunks of about grain items (at least one).
std::size_t chunksOf(std::size_t n, std::size_t grain)
{
  return std::max<std::size_t>(1, (n + grain - 1) / grain);
}

// The chunks of a mesh cleaning pass: one below grain items, else about 8 per grain
// (threads take them in turn: with two or three large chunks one thread would do the
// last alone, or all of them while the other waits for a core on a shared machine).
std::size_t prepareChunks(std::size_t n, std::size_t grain)
{
  return n <= grain ? 1 : chunksOf(n, grain / 8);
}

// A triangle listed twice (same three welded vertices, either way round: a face given
// twice, or two coincident sheets) would be rasterised twice, its surfels on the same
// points (a cube with each face twice: 1,800 of 9,564 surfels repeated, which the eSIG
// then refuses). Flags the later ones among the first T triangles of a mesh of V points
// (empty: none). Repeats share their lowest vertex: the triangles are bucketed by it (a
// counting sort) and compared within each bucket, a handful.
std::vector<std::uint8_t> repeatedTriangles(const PreparedMesh& mesh, std::size_t T, std::size_t V)
{
  const auto sorted = [&](std::size_t t) {
    std::array<std::uint32_t, 3> v = mesh.triangles[t];
    std::sort(v.begin(), v.end());
    return v;
  };
  const auto lowest = [&](std::size_t t) {
    const auto& v = mesh.triangles[t];
    return std::min({ v[0], v[1], v[2] });
  };
  std::vector<std::uint32_t> start(V + 1, 0), order(T);
  for (std::size_t t = 0; t < T; ++t)
  {
    ++start[lowest(t) + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < T; ++t)
    {
      order[fill[lowest(t)]++] = static_cast<std::uint32_t>(t); // ascending t in each bucket
    }
  }
  std::vector<std::uint8_t> repeated;
  for (std::size_t v = 0; v < V; ++v)
  {
    for (std::uint32_t i = start[v] + 1; i < start[v + 1]; ++i)
    {
      for (std::uint32_t j = start[v]; j < i; ++j)
      {
        if ((repeated.empty() || !repeated[order[j]]) && sorted(order[i]) == sorted(order[j]))
        {
          repeated.resize(T, 0);
          repeated[order[i]] = 1; // the later one
          break;
        }
      }
    }
  }
  return repeated;
}

// The prepared mesh's vertex -> incident triangles rows.
struct Incidence
{
  const std::vector<std::uint32_t>& offsets;
  const std::vector<std::uint32_t>& triangles;
  std::size_t count(std::uint32_t v) const { return offsets[v + 1] - offsets[v]; }
};

Incidence incidence(const PreparedMesh& mesh)
{
  return Incidence{ mesh.vertexTriangleOffsets, mesh.vertexTriangles };
}
} // namespace

MeshView meshView(const SurfelSet& mesh)
{
  MeshView view;
  view.points = mesh.points.data();
  view.pointCount = mesh.size();
  view.faceOffsets = mesh.faceOffsets.empty() ? nullptr : mesh.faceOffsets.data();
  view.faceIndices = mesh.faceIndices.data();
  view.faceCount = mesh.faceCount();
  view.pointColors = mesh.hasColors() ? mesh.colors.data() : nullptr;
  return view;
}

namespace
{
// prepareMesh, dropping repeated triangles (see repeatedTriangles) when asked.
PreparedMesh prepare(const MeshView& m, double creaseAngleDegrees, bool dropRepeats)
{
  if (!m.points || m.pointCount == 0)
  {
    throw Error("surfelize: the mesh has no points");
  }
  if (!m.faceOffsets || m.faceCount == 0)
  {
    throw Error("surfelize: the input has no faces (a point set?); it needs a triangle mesh");
  }
  if (m.pointCount >= std::numeric_limits<std::uint32_t>::max())
  {
    throw Error("surfelize: more than 4 billion points are not supported");
  }
  if (!(creaseAngleDegrees >= 0.0 && creaseAngleDegrees <= 180.0))
  {
    throw Error("surfelize: the crease angle must be in [0, 180] degrees, got " + std::to_string(creaseAngleDegrees));
  }
  PreparedMesh mesh;
  mesh.points = m.points;
  mesh.pointCount = m.pointCount;
  const float* P = m.points;
  const std::size_t F = m.faceCount;

  // Weld points at exactly the same position (float ==, so -0 = +0) onto the lowest id:
  // a hash table of the first point at each position, filled in id order. It reads only
  // the points: one more task beside the chunks of the face check below.
  std::vector<std::uint32_t> weld(m.pointCount);
  const auto weldPoints = [&] {
    std::size_t capacity = 1024;
    while (capacity < 2 * m.pointCount)
    {
      capacity *= 2;
    }
    constexpr std::uint32_t Empty = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> table(capacity, Empty);
    for (std::uint32_t i = 0; i < m.pointCount; ++i)
    {
      const float* p = P + 3 * std::size_t(i);
      if (std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2]))
      {
        weld[i] = i; // equal to nothing (an unused point, or the face check fails)
        continue;
      }
      std::uint64_t hash = 0x9E3779B97F4A7C15ull;
      for (int k = 0; k < 3; ++k)
      {
        const float x = p[k] == 0.0f ? 0.0f : p[k];
        std::uint32_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        hash = (hash ^ bits) * 0xFF51AFD7ED558CCDull;
        hash ^= hash >> 29;
      }
      std::size_t slot = hash & (capacity - 1);
      while (table[slot] != Empty && !std::equal(p, p + 3, P + 3 * std::size_t(table[slot])))
      {
        slot = (slot + 1) & (capacity - 1);
      }
      if (table[slot] == Empty)
      {
        table[slot] = i;
      }
      weld[i] = table[slot];
      mesh.weldedPoints += weld[i] != i;
    }
  };

  // Faces first: ids in range, at least 3 corners, and the used points' bounding box;
  // in chunks, the first bad face (in order) named.
  {
    const std::size_t chunks = prepareChunks(F, PrepareGrain);
    std::vector<Vec3> lo(chunks, Vec3::Constant(std::numeric_limits<double>::infinity())), hi(chunks, -lo[0]);
    std::vector<std::string> problem(chunks);
    // On large meshes task 0 welds and task c + 1 checks chunk c; else the weld goes first.
    const std::size_t beside = F > PrepareGrain ? 1 : 0;
    if (!beside)
    {
      weldPoints();
    }
    forChunks(chunks + beside, chunks + beside, [&](std::size_t task, std::size_t, std::size_t) {
      if (task < beside)
      {
        weldPoints();
        return;
      }
      const std::size_t c = task - beside, begin = F * c / chunks, end = F * (c + 1) / chunks;
      // Locals, written once: neighbouring chunks' entries share a cache line.
      Vec3 low = lo[c], high = hi[c];
      for (std::size_t f = begin; f < end && problem[c].empty(); ++f)
      {
        const std::int64_t b = m.faceOffsets[f], e = m.faceOffsets[f + 1];
        if (e - b < 3)
        {
          problem[c] = "surfelize: face " + std::to_string(f) + " has " + std::to_string(e - b) +
            " vertices, a face needs at least 3";
          break;
        }
        for (std::int64_t k = b; k < e; ++k)
        {
          const std::int64_t id = m.faceIndices[k];
          if (id < 0 || static_cast<std::size_t>(id) >= m.pointCount)
          {
            problem[c] = "surfelize: face " + std::to_string(f) + " uses vertex " + std::to_string(id) +
              ", but the mesh has " + std::to_string(m.pointCount) + " points";
            break;
          }
          const Vec3 p = pointAt(P, static_cast<std::uint32_t>(id));
          if (!p.allFinite())
          {
            problem[c] = "surfelize: point " + std::to_string(id) + " has a NaN or infinite coordinate";
            break;
          }
          low = low.cwiseMin(p);
          high = high.cwiseMax(p);
        }
      }
      lo[c] = low;
      hi[c] = high;
    });
    for (unsigned c = 0; c < chunks; ++c)
    {
      if (!problem[c].empty())
      {
        throw Error(problem[c]);
      }
      lo[0] = lo[0].cwiseMin(lo[c]);
      hi[0] = hi[0].cwiseMax(hi[c]);
    }
    mesh.diagonal = (hi[0] - lo[0]).norm();
  }
  if (!(mesh.diagonal > 0.0))
  {
    throw Error("surfelize: all vertices of the mesh are at one position");
  }

  // Triangulation (polygonTriangles: n - 2 triangles a polygon); drop triangles with a
  // repeated (welded) vertex or zero area. One pass over chunks of faces, each writing its
  // kept triangles from where its triangles start (known from the face sizes), then the
  // chunks closed up in order (nothing to move unless something was dropped).
  const double minDoubleArea = 1e-14 * mesh.diagonal * mesh.diagonal;
  {
    const std::size_t chunks = prepareChunks(F, PrepareGrain);
    const auto firstFace = [&](std::size_t c) { return F * c / chunks; };
    const auto fanBefore = [&](std::size_t f) {
      return static_cast<std::size_t>(m.faceOffsets[f] - m.faceOffsets[0]) - 2 * f;
    };
    const std::size_t fans = fanBefore(F);
    mesh.triangles.resize(fans);
    mesh.colorCorners.resize(fans);
    mesh.triangleFace.resize(fans);
    mesh.areas.resize(fans);
    mesh.normals.resize(fans);
    std::vector<std::size_t> kept(chunks, 0);
    forChunks(chunks, F, [&](std::size_t c, std::size_t begin, std::size_t end) {
      std::size_t t = fanBefore(begin);
      std::vector<std::array<int, 3>> local;
      for (std::size_t f = begin; f < end; ++f)
      {
        const std::int64_t* ids = m.faceIndices + m.faceOffsets[f];
        polygonTriangles(m.points, ids, static_cast<int>(m.faceOffsets[f + 1] - m.faceOffsets[f]), local);
        for (const std::array<int, 3>& l : local)
        {
          const std::array<std::uint32_t, 3> corners = { static_cast<std::uint32_t>(ids[l[0]]),
            static_cast<std::uint32_t>(ids[l[1]]), static_cast<std::uint32_t>(ids[l[2]]) };
          const std::array<std::uint32_t, 3> tri = { weld[corners[0]], weld[corners[1]], weld[corners[2]] };
          const Vec3 a = pointAt(P, tri[0]);
          const Vec3 cross = (pointAt(P, tri[1]) - a).cross(pointAt(P, tri[2]) - a);
          if (tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2] && cross.norm() > minDoubleArea)
          {
            mesh.triangles[t] = tri;
            mesh.colorCorners[t] = corners;
            mesh.triangleFace[t] = static_cast<std::uint32_t>(f);
            mesh.areas[t] = 0.5 * cross.norm();
            const Vec3 n = cross.normalized();
            mesh.normals[t] = { n.x(), n.y(), n.z() };
            ++t;
          }
        }
      }
      kept[c] = t - fanBefore(begin);
    });
    std::size_t T = 0;
    for (std::size_t c = 0; c < chunks; ++c)
    {
      const std::size_t from = fanBefore(firstFace(c));
      if (from != T) // T < from: moving down, in order
      {
        const auto close = [&](auto& v) { std::copy(v.begin() + from, v.begin() + from + kept[c], v.begin() + T); };
        close(mesh.triangles);
        close(mesh.colorCorners);
        close(mesh.triangleFace);
        close(mesh.areas);
        close(mesh.normals);
      }
      T += kept[c];
    }
    if (dropRepeats)
    {
      const std::vector<std::uint8_t> repeated = repeatedTriangles(mesh, T, m.pointCount);
      std::size_t kept = 0;
      for (std::size_t t = 0; t < T; ++t)
      {
        if (repeated.empty() || !repeated[t])
        {
          mesh.triangles[kept] = mesh.triangles[t];
          mesh.colorCorners[kept] = mesh.colorCorners[t];
          mesh.triangleFace[kept] = mesh.triangleFace[t];
          mesh.areas[kept] = mesh.areas[t];
          mesh.normals[kept] = mesh.normals[t];
          ++kept;
        }
      }
      T = kept;
    }
    mesh.droppedTriangles = fans - T;
    mesh.triangles.resize(T);
    mesh.colorCorners.resize(T);
    mesh.triangleFace.resize(T);
    mesh.areas.resize(T);
    mesh.normals.resize(T);
  }
  const std::size_t T = mesh.triangles.size();
  if (T == 0)
  {
    throw Error("surfelize: the mesh has no triangle of non-zero area");
  }
  if (3 * T >= std::numeric_limits<std::uint32_t>::max())
  {
    throw Error("surfelize: more than 1.4 billion triangles are not supported");
  }

  // Edges: slot 3 t + k is the edge from corner k to corner k + 1 of triangle t (input
  // orientation). Sorting the slots by vertex pair groups each edge's triangles: a
  // counting sort by the lower id (per chunk of triangles, so in parallel), then the few
  // slots of each vertex by the higher id.
  const std::size_t S = 3 * T;
  // The keys of a triangle's three slots (no division by 3 per slot).
  const auto keys = [&](std::size_t t, std::uint64_t* out) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const std::uint64_t a = tri[k], b = tri[(k + 1) % 3];
      out[k] = (std::min(a, b) << 32) | std::max(a, b);
    }
  };
  // A slot in vertex-pair order; up: it runs from the lower to the higher id (kept here
  // so that the edge pass below need not look up the triangles again).
  struct SortedSlot
  {
    std::uint64_t key;
    std::uint32_t slot;
    bool up;
  };
  std::vector<SortedSlot> slots(S);
  std::vector<std::uint32_t> start(m.pointCount + 1, 0); // each vertex's first slot in slots
  // Chunks of whole triangles (contiguous slots).
  const unsigned slotChunks = workerCount(S, 3 * PrepareGrain);
  {
    const std::size_t V = m.pointCount;
    std::vector<std::uint32_t> bucket(std::size_t(slotChunks) * V + 1, 0); // [chunk][vertex], then offsets
    forChunks(slotChunks, T, [&](std::size_t c, std::size_t begin, std::size_t end) {
      std::uint32_t* count = bucket.data() + std::size_t(c) * V;
      std::uint64_t k[3];
      for (std::size_t t = begin; t < end; ++t)
      {
        keys(t, k);
        ++count[k[0] >> 32];
        ++count[k[1] >> 32];
        ++count[k[2] >> 32];
      }
    });
    // Offsets in the order vertex, then chunk (each vertex's slots stay in slot order).
    std::uint32_t running = 0;
    for (std::size_t v = 0; v < V; ++v)
    {
      start[v] = running;
      for (unsigned c = 0; c < slotChunks; ++c)
      {
        const std::uint32_t n = bucket[std::size_t(c) * V + v];
        bucket[std::size_t(c) * V + v] = running;
        running += n;
      }
    }
    start[V] = running;
    forChunks(slotChunks, T, [&](std::size_t c, std::size_t begin, std::size_t end) {
      std::uint32_t* fill = bucket.data() + std::size_t(c) * V;
      std::uint64_t k[3];
      for (std::size_t t = begin; t < end; ++t)
      {
        keys(t, k);
        for (int j = 0; j < 3; ++j)
        {
          const bool up = mesh.triangles[t][j] < mesh.triangles[t][(j + 1) % 3];
          slots[fill[k[j] >> 32]++] = { k[j], static_cast<std::uint32_t>(3 * t + j), up };
        }
      }
    });
    // (The slots of each vertex are sorted by the higher id in the pass below.)
  }
  // Groups of equal keys are the edges: a manifold edge (two slots) gets its mates and
  // is a crease when its dihedral angle exceeds theta_t; boundary (one slot) and
  // non-manifold edges (three or more) are preserved. The angle is measured between
  // consistently oriented normals, which needs no orientation yet: flipping either
  // triangle changes the sign of both their normals' dot product and of the "slots
  // run the same way" test, so the input orientation decides the same (a non-orientable
  // pair counts the other way round). One pass over chunks of vertices (a group lies in the
  // slots of its lower vertex), each sorting its vertices' slots by the higher id first;
  // the edges come out in vertex-pair order.
  constexpr std::uint32_t None = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> mate(S, None);
  const double cosCrease = std::cos(creaseAngleDegrees * M_PI / 180.0);
  std::vector<std::uint8_t> preservedSlot(S, 0);
  // Per slot of a manifold edge: its mate runs the same way (lower to higher id or both
  // the other way), which the orientation pass needs without reading the triangles.
  std::vector<std::uint8_t> sameWay(S, 0);
  {
    struct Found
    {
      std::vector<std::array<std::uint32_t, 2>> edges;
      std::size_t crease = 0, boundary = 0, nonManifold = 0, all = 0;
    };
    const std::size_t V = m.pointCount;
    std::vector<Found> found(prepareChunks(V, PrepareGrain));
    forChunks(found.size(), V, [&](std::size_t c, std::size_t begin, std::size_t end) {
      // A vertex's slots arrive in slot order (the counting sort is stable): sorting them
      // stably by key alone orders them by (key, slot). Mostly a handful: insertion sort.
      const auto byKey = [](const SortedSlot& x, const SortedSlot& y) { return x.key < y.key; };
      for (std::size_t v = begin; v < end; ++v)
      {
        auto* first = slots.data() + start[v];
        const std::size_t n = start[v + 1] - start[v];
        if (n > 16)
        {
          std::stable_sort(first, first + n, byKey);
          continue;
        }
        for (std::size_t i = 1; i < n; ++i)
        {
          const auto x = first[i];
          std::size_t j = i;
          for (; j > 0 && x.key < first[j - 1].key; --j)
          {
            first[j] = first[j - 1];
          }
          first[j] = x;
        }
      }
      Found out; // moved in at the end: neighbouring chunks' entries share a cache line
      const std::size_t last = start[end];
      for (std::size_t g = start[begin], next; g < last; g = next)
      {
        next = g + 1;
        while (next < last && slots[next].key == slots[g].key)
        {
          ++next;
        }
        const std::uint32_t first = slots[g].slot; // the lowest slot of the edge
        ++out.all;
        if (next - g == 2)
        {
          const std::uint32_t second = slots[g + 1].slot;
          mate[first] = second;
          mate[second] = first;
          sameWay[first] = sameWay[second] = slots[g].up == slots[g + 1].up;
          double cosine = toVec(mesh.normals[first / 3]).dot(toVec(mesh.normals[second / 3]));
          if (sameWay[first])
          {
            cosine = -cosine;
          }
          if (!(cosine < cosCrease))
          {
            continue;
          }
          ++out.crease;
          preservedSlot[first] = preservedSlot[second] = 1;
        }
        else
        {
          ++(next - g == 1 ? out.boundary : out.nonManifold);
          for (std::size_t i = g; i < next; ++i)
          {
            preservedSlot[slots[i].slot] = 1;
          }
        }
        const std::uint32_t t = first / 3, k = first % 3;
        out.edges.push_back({ mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3] });
      }
      found[c] = std::move(out);
    });
    for (const Found& f : found)
    {
      mesh.featureEdges.insert(mesh.featureEdges.end(), f.edges.begin(), f.edges.end());
      mesh.creaseEdges += f.crease;
      mesh.boundaryEdges += f.boundary;
      mesh.nonManifoldEdges += f.nonManifold;
      mesh.edgeCount += f.all;
    }
  }
  std::vector<std::uint8_t> flip(T, 0);


  // Vertex -> incident triangles (for the vertex disks) and the total area do not depend
  // on the orientation: on a second thread, beside the serial orientation pass below.
  const auto incidenceAndArea = [&mesh, T] {
    auto& offsets = mesh.vertexTriangleOffsets;
    offsets.assign(mesh.pointCount + 1, 0);
    for (const auto& tri : mesh.triangles)
    {
      for (std::uint32_t v : tri)
      {
        ++offsets[v + 1];
      }
    }
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    mesh.vertexTriangles.resize(offsets.back());
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::uint32_t t = 0; t < T; ++t)
    {
      for (std::uint32_t v : mesh.triangles[t])
      {
        mesh.vertexTriangles[fill[v]++] = t;
      }
    }
    for (std::size_t t = 0; t < T; ++t)
    {
      mesh.totalArea += mesh.areas[t]; // in order: the same sum however many threads
    }
  };
  std::exception_ptr helperFailure;
  std::thread helper;
  if (T > PrepareGrain && workerCount(2, 1) > 1)
  {
    helper = std::thread([&] {
      try
      {
        incidenceAndArea();
      }
      catch (...)
      {
        helperFailure = std::current_exception();
      }
    });
  }
  else
  {
    incidenceAndArea();
  }
  // (Joined before the next parallel pass, and before an exception leaves.)
  struct Join
  {
    std::thread& thread;
    ~Join()
    {
      if (thread.joinable())
      {
        thread.join();
      }
    }
  } join{ helper };

  // Consistent orientation: breadth-first over manifold edges, each new triangle
  // oriented opposite to its neighbour along the shared edge.
  std::vector<std::int32_t> component(T, -1);
  std::vector<std::uint32_t> queue;
  queue.reserve(T);
  std::vector<std::uint8_t> closed;
  for (std::uint32_t seed = 0; seed < T; ++seed)
  {
    if (component[seed] >= 0)
    {
      continue;
    }
    const std::int32_t c = static_cast<std::int32_t>(closed.size());
    closed.push_back(1);
    component[seed] = c;
    queue.assign(1, seed);
    for (std::size_t q = 0; q < queue.size(); ++q)
    {
      const std::uint32_t t = queue[q];
      for (std::uint32_t k = 0; k < 3; ++k)
      {
        const std::uint32_t other = mate[3 * t + k];
        if (other == None)
        {
          closed[c] = 0;
          continue;
        }
        const std::uint32_t u = other / 3;
        if (component[u] < 0)
        {
          component[u] = c;
          // u is to run the edge opposite to t: it is flipped when, as input, it runs
          // the edge the same way as t does with t's flip.
          if (sameWay[3 * t + k] != flip[t])
          {
            flip[u] = 1;
          }
          queue.push_back(u);
        }
      }
    }
  }
  mesh.components = closed.size();
  {
    // V counts each vertex once per fan of its triangles (corners joined across manifold
    // edges), so that a vertex where the surface touches itself, as welding two vertices
    // of a closed mesh at one spot makes (cow.off has one), is counted as the two it
    // stands for: the characteristic is that of the surface pulled apart there.
    std::vector<std::uint32_t> root(3 * T);
    std::iota(root.begin(), root.end(), 0u);
    const auto rootOf = [&root](std::uint32_t c) {
      while (root[c] != c)
      {
        c = root[c] = root[root[c]];
      }
      return c;
    };
    for (std::uint32_t t = 0; t < T; ++t)
    {
      for (std::uint32_t k = 0; k < 3; ++k)
      {
        const std::uint32_t other = mate[3 * t + k];
        if (other == None)
        {
          continue;
        }
        const std::uint32_t u = other / 3;
        for (const std::uint32_t corner : { k, (k + 1) % 3 })
        {
          for (std::uint32_t j = 0; j < 3; ++j)
          {
            if (mesh.triangles[u][j] == mesh.triangles[t][corner])
            {
              root[rootOf(3 * t + corner)] = rootOf(3 * u + j);
            }
          }
        }
      }
    }
    std::size_t fans = 0;
    for (std::uint32_t c = 0; c < 3 * T; ++c)
    {
      fans += rootOf(c) == c;
    }
    mesh.eulerCharacteristic = std::int64_t(fans) - std::int64_t(mesh.edgeCount) + std::int64_t(T);
  }
  // Whole components: outward when closed (signed volume > 0), else as most of the input.
  std::vector<double> volume(closed.size(), 0.0), flippedArea(closed.size(), 0.0), area(closed.size(), 0.0);
  std::vector<Vec3> origin(closed.size(), Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
  for (std::uint32_t t = 0; t < T; ++t)
  {
    const std::int32_t c = component[t];
    Vec3 a = pointAt(P, mesh.triangles[t][0]), b = pointAt(P, mesh.triangles[t][1]), d = pointAt(P, mesh.triangles[t][2]);
    if (std::isnan(origin[c].x()))
    {
      origin[c] = a; // volumes about a point of the component: less cancellation
    }
    const double v = (a - origin[c]).dot((b - origin[c]).cross(d - origin[c]));
    volume[c] += flip[t] ? -v : v;
    area[c] += mesh.areas[t];
    flippedArea[c] += flip[t] ? mesh.areas[t] : 0.0;
  }
  std::vector<std::uint8_t> flipComponent(closed.size());
  for (std::size_t c = 0; c < closed.size(); ++c)
  {
    flipComponent[c] = closed[c] ? volume[c] < 0.0 : flippedArea[c] > 0.5 * area[c];
  }
  if (helper.joinable())
  {
    helper.join();
  }
  if (helperFailure)
  {
    std::rethrow_exception(helperFailure);
  }

  // Apply the flips (the triangle's and its component's): swapping corners 1 and 2 turns
  // edge k into edge 2 - k.
  mesh.preserved.resize(T);
  forChunks(prepareChunks(T, PrepareGrain), T, [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t)
    {
      const std::uint8_t* bit = preservedSlot.data() + 3 * t;
      if (flip[t] != flipComponent[component[t]])
      {
        std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
        std::swap(mesh.colorCorners[t][1], mesh.colorCorners[t][2]);
        for (double& x : mesh.normals[t])
        {
          x = -x;
        }
        mesh.preserved[t] = std::uint8_t(bit[2] | (bit[1] << 1) | (bit[0] << 2));
      }
      else
      {
        mesh.preserved[t] = std::uint8_t(bit[0] | (bit[1] << 1) | (bit[2] << 2));
      }
    }
  });
  return mesh;
}
} // namespace

PreparedMesh prepareMesh(const MeshView& m, double creaseAngleDegrees)
{
  PreparedMesh mesh = prepare(m, creaseAngleDegrees, false);
  // Repeats of a triangle make its edges non-manifold (but for a lone triangle given
  // twice): only then are they looked for, at no cost to clean meshes (looking on every
  // mesh cost bunny00 a quarter of its cleaning), and the mesh is prepared again without.
  if (mesh.nonManifoldEdges > 0 && !repeatedTriangles(mesh, mesh.triangles.size(), m.pointCount).empty())
  {
    mesh = prepare(m, creaseAngleDegrees, true);
  }
  return mesh;
}

namespace
{
// Surfels of one chunk (or only their number, when counting for a target count); a cache
// line of its own, since neighbouring chunks are filled at once by different threads.
// A chunk's surfels are kept interleaved (one growth check a surfel, not seven) and
// spread into the output's arrays when the chunks are joined (points .. colors: the
// joined output only).
struct alignas(64) Sink
{
  struct Surfel
  {
    float point[3], normal[3], radius;
  };
  bool countOnly = false;
  std::size_t feature = 0, vertex = 0, lattice = 0;
  std::vector<Surfel> surfels;
  std::vector<float> points, normals, radii;
  std::vector<std::uint8_t> colors;
  std::vector<std::uint32_t> featureAt; // which of them are feature surfels (rows, corners)

  void add(const Vec3& p, const Vec3& n, double r, const std::uint8_t* rgb)
  {
    if (countOnly)
    {
      return;
    }
    surfels.push_back(Surfel{ { float(p[0]), float(p[1]), float(p[2]) }, { float(n[0]), float(n[1]), float(n[2]) },
      float(r) });
    if (rgb)
    {
      colors.insert(colors.end(), rgb, rgb + 3);
    }
  }
  std::size_t total() const { return feature + vertex + lattice; }
};

// Absolute lengths of the options, and the per-vertex disks that do not depend on h.
struct Setup
{
  const PreparedMesh& mesh;
  const MeshView& source;
  double flatness, overEdge, minRadius, maxRadius;
  // Radius (0: no disk: not flat, on a feature, unused) and normal of each vertex's
  // disk, side by side: one cache line a vertex.
  struct VertexDisk
  {
    double radius;
    Vec3 normal;
    double longestEdge; // of the vertex's triangles at it
    bool coversRing;    // all its triangles lie inside it within d_t of its plane
  };
  std::vector<VertexDisk> disks;
  std::vector<std::uint32_t> diskTriangle; // a triangle at the vertex (its face colour)
  bool colored() const { return source.pointColors || source.faceColors; }
  // The disk of vertex v on a lattice of pixel radius rPixel, 0 for none: none larger
  // than 4 pixels', so that the lattice spacing sets the resolution everywhere (and a
  // target count can be met), and none smaller than a pixel's where the lattice covers
  // its triangles with as few surfels and no tilt. Where they are all smaller than a
  // pixel and inside it, the disk stays: the lattice would give each of them a surfel of
  // its own (so coarser lattices gave more surfels: bunny00 75,468 at spacing 0.05,
  // 69,668 at 0.01).
  double vertexRadius(std::uint32_t v, double rPixel) const
  {
    const VertexDisk& d = disks[v];
    if (d.radius > rPixel)
    {
      return std::min(d.radius, 4.0 * rPixel);
    }
    return d.longestEdge <= rPixel && d.coversRing ? d.radius : 0.0;
  }
};

void vertexDisks(Setup& s)
{
  const PreparedMesh& mesh = s.mesh;
  const Incidence inc = incidence(mesh);
  std::vector<std::uint8_t> featureVertex(mesh.pointCount, 0);
  for (const auto& e : mesh.featureEdges)
  {
    featureVertex[e[0]] = featureVertex[e[1]] = 1;
  }
  s.disks.assign(mesh.pointCount, Setup::VertexDisk{ 0.0, Vec3::Zero(), 0.0, false });
  s.diskTriangle.assign(mesh.pointCount, 0);
  const auto cornerPoint = [&](std::uint32_t t, int k) { return pointAt(mesh.points, mesh.triangles[t][k]); };
  // e_max over every preserved edge of triangle t: the disk may reach that far.
  const auto featureBound = [&](const Vec3& p, std::uint32_t t, double bound) {
    for (int k = 0; k < 3; ++k)
    {
      if (mesh.preserved[t] & (1u << k))
      {
        bound = std::min(bound, segmentDistance(p, cornerPoint(t, k), cornerPoint(t, (k + 1) % 3)) + s.overEdge);
      }
    }
    return bound;
  };
  forChunks(chunksOf(mesh.pointCount, 1024), mesh.pointCount, [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::uint32_t v = static_cast<std::uint32_t>(begin); v < end; ++v)
    {
      if (featureVertex[v] || inc.count(v) == 0)
      {
        continue;
      }
      // Eq. 4.5: the area-weighted average plane of the incident triangles.
      const Vec3 p = pointAt(mesh.points, v);
      Vec3 n = Vec3::Zero(), centre = Vec3::Zero(); // centre: 3 times the weighted centroid
      double area = 0.0, minEdge2 = std::numeric_limits<double>::infinity(), maxEdge2 = 0.0;
      bool nextToFeature = false, featureNeighbour = false;
      for (std::uint32_t i = inc.offsets[v]; i < inc.offsets[v + 1]; ++i)
      {
        const std::uint32_t t = inc.triangles[i];
        const auto& tri = mesh.triangles[t];
        const Vec3 corner[3] = { pointAt(mesh.points, tri[0]), pointAt(mesh.points, tri[1]),
          pointAt(mesh.points, tri[2]) };
        const double A = mesh.areas[t];
        n += A * toVec(mesh.normals[t]);
        centre += A * (corner[0] + corner[1] + corner[2]);
        area += A;
        for (int k = 0; k < 3; ++k)
        {
          if (tri[k] != v)
          {
            const double len2 = (corner[k] - p).squaredNorm();
            minEdge2 = std::min(minEdge2, len2);
            maxEdge2 = std::max(maxEdge2, len2);
            featureNeighbour = featureNeighbour || featureVertex[tri[k]];
          }
        }
        nextToFeature = nextToFeature || mesh.preserved[t] != 0;
      }
      if (!(n.norm() > 1e-12 * area))
      {
        continue; // the triangles cancel out (a fold): no plane
      }
      const Vec3 N = n.normalized();
      if (std::abs(N.dot(p - centre / (3.0 * area))) > s.flatness)
      {
        continue;
      }
      // Both ends of a preserved edge are feature vertices (v is none): without one in
      // the one-ring no preserved edge bounds the disk.
      double bound = std::numeric_limits<double>::infinity();
      for (std::uint32_t i = inc.offsets[v]; featureNeighbour && i < inc.offsets[v + 1]; ++i)
      {
        const std::uint32_t t = inc.triangles[i];
        bound = featureBound(p, t, bound);
        // A disk can reach past the one-ring (the far edges of a triangle may be nearer
        // than its shortest edge at v): preserved edges at the neighbours bound it too.
        for (int k = 0; k < 3; ++k)
        {
          const std::uint32_t w = mesh.triangles[t][k];
          if (w != v && featureVertex[w])
          {
            for (std::uint32_t j = inc.offsets[w]; j < inc.offsets[w + 1]; ++j)
            {
              bound = featureBound(p, inc.triangles[j], bound);
            }
          }
        }
      }
      const double edge = std::sqrt(nextToFeature ? minEdge2 : maxEdge2);
      const double r = std::min(std::clamp(edge, s.minRadius, s.maxRadius), bound);
      if (r >= s.minRadius)
      {
        bool covers = r * r >= maxEdge2;
        for (std::uint32_t i = inc.offsets[v]; covers && i < inc.offsets[v + 1]; ++i)
        {
          const auto& tri = mesh.triangles[inc.triangles[i]];
          for (int k = 0; k < 3 && covers; ++k)
          {
            covers = std::abs(N.dot(pointAt(mesh.points, tri[k]) - p)) <= s.flatness;
          }
        }
        s.disks[v] = { r, N, std::sqrt(maxEdge2), covers };
        s.diskTriangle[v] = inc.triangles[inc.offsets[v]];
      }
    }
  });
}

// One triangle in the 2-D frame of its longest edge: corner 0 at the origin, corner 1 at
// (L, 0), corner 2 above the x axis (the frame follows the oriented normal).
class TriangleRaster
{
public:
  TriangleRaster(const Setup& s, std::uint32_t t, double h, Sink& sink)
    : S(s)
    , Sink_(sink)
    , H(h)
    , InvH(1.0 / h)
  {
    const PreparedMesh& mesh = s.mesh;
    Vec3 p[3];
    int longest = 0;
    double best = -1.0;
    for (int k = 0; k < 3; ++k)
    {
      p[k] = pointAt(mesh.points, mesh.triangles[t][k]);
    }
    for (int k = 0; k < 3; ++k)
    {
      const double len = (p[(k + 1) % 3] - p[k]).squaredNorm();
      if (len > best)
      {
        best = len;
        longest = k;
      }
    }
    N = toVec(mesh.normals[t]);
    for (int i = 0; i < 3; ++i)
    {
      const int k = (longest + i) % 3;
      Corner[i] = k;
      Q[i] = p[k];
      Preserved[i] = (mesh.preserved[t] >> k) & 1u;
    }
    AnyPreserved = mesh.preserved[t] != 0;
    U = (Q[1] - Q[0]).normalized();
    W = N.cross(U);
    for (int i = 0; i < 3; ++i)
    {
      P2[i] = Vec2((Q[i] - Q[0]).dot(U), (Q[i] - Q[0]).dot(W));
    }
    // A needle thinner than rounding (the cleaning kept it by area) has no inside to rasterise.
    Valid = P2[2].y() > 1e-12 * std::sqrt(best);
    for (int i = 0; i < 3; ++i)
    {
      const Vec2 d = P2[(i + 1) % 3] - P2[i];
      Length[i] = d.norm();
      Dir[i] = d / Length[i];
      Inward[i] = Vec2(-Dir[i].y(), Dir[i].x());
    }
    for (int i = 0; i < 3 && AnyPreserved; ++i)
    {
      const Vec2 a = Dir[i], b = -Dir[(i + 2) % 3];
      Angle[i] = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
    }
    // Colours: barycentric interpolation of the point colours, else the face's colour.
    Triangle = t;
    const double det = P2[1].x() * P2[2].y();
    InvDet = det != 0.0 ? 1.0 / det : 0.0;
    Disks = 0;
    // The pixels' bounding box (a pixel wider each way, against rounding): a disk whose
    // flatness slab holds at its corners holds it on every pixel, no bound per row needed.
    const double x0 = (std::floor(std::min(0.0, P2[2].x()) * InvH) - 1.0) * H;
    const double x1 = (std::ceil(std::max(P2[1].x(), P2[2].x()) * InvH) + 1.0) * H;
    const double y1 = (std::ceil(P2[2].y() * InvH) + 1.0) * H;
    for (int i = 0; i < 3; ++i)
    {
      const std::uint32_t v = mesh.triangles[t][Corner[i]];
      const double r = s.vertexRadius(v, H / std::sqrt(2.0));
      if (r > 0.0)
      {
        Disk& d = Disk_[Disks++];
        d.Centre = P2[i];
        d.Radius2 = r * r;
        const Vec3& n = s.disks[v].normal;
        d.Offset = n.dot(Q[0] - Q[i]);
        d.Slope = Vec2(n.dot(U), n.dot(W));
        double off = 0.0;
        for (const Vec2& c : { Vec2(x0, 0.0), Vec2(x1, 0.0), Vec2(x0, y1), Vec2(x1, y1) })
        {
          off = std::max(off, std::abs(d.Offset + d.Slope.dot(c)));
        }
        d.Flat = off <= (1.0 - 1e-9) * s.flatness;
      }
    }
  }

  bool valid() const { return Valid; }

  void featureRows()
  {
    const double rPixel = H / std::sqrt(2.0), e = S.overEdge;
    const double rWanted = std::clamp(rPixel + e, S.minRadius, S.maxRadius);
    Rows = 0;
    if (!AnyPreserved)
    {
      return;
    }
    const double doubleArea = P2[1].x() * P2[2].y();
    const double infinity = std::numeric_limits<double>::infinity();
    // Near a corner the centres (t, depth) must stay inside the triangle (other edge not
    // preserved: depth < t tan(angle), strictly, or the triangle across that edge may put
    // a disk at the very same place, which the eSIG cannot take) or at their depth from
    // the other edge too (preserved: depth <= t tan(angle / 2)); slope k of that bound.
    const auto slope = [](double angle, bool otherPreserved) {
      if (otherPreserved)
      {
        return std::tan(0.5 * angle);
      }
      return angle < 0.5 * M_PI ? (1.0 - InsideMargin) * std::tan(angle) : std::numeric_limits<double>::infinity();
    };
    double k0[3], k1[3], depth[3];
    for (int i = 0; i < 3; ++i)
    {
      depth[i] = 0.0;
      if (!Preserved[i])
      {
        continue;
      }
      k0[i] = slope(Angle[i], Preserved[(i + 2) % 3]);
      k1[i] = slope(Angle[(i + 1) % 3], Preserved[(i + 1) % 3]);
      // A row deeper than the triangle is high would leave no room beside the corners:
      // small triangles get rows of smaller disks, at 0.3 of their height at most.
      const double d = std::min(rWanted - e, 0.3 * doubleArea / Length[i]);
      depth[i] = std::min(d,
        0.999 * Length[i] / ((k0[i] < infinity ? 1.0 / k0[i] : 0.0) + (k1[i] < infinity ? 1.0 / k1[i] : 0.0) + 1e-300));
    }
    for (int i = 0; i < 3; ++i)
    {
      const double d = depth[i];
      if (!Preserved[i] || !(d > 0.0))
      {
        continue;
      }
      const double t0 = k0[i] < infinity ? d / k0[i] : 0.0, t1 = Length[i] - (k1[i] < infinity ? d / k1[i] : 0.0);
      // The constant part: spacing such that consecutive disks (radius d + e) still meet
      // at depth 0 and 2 d; the strip [t0, t1] x [0, 2 d] is covered.
      const double halfWidth = std::sqrt(2.0 * d * e + e * e);
      const int n = static_cast<int>(std::ceil((t1 - t0) / (2.0 * halfWidth))) + 1;
      const double step = n > 1 ? (t1 - t0) / (n - 1) : 0.0;
      // Where the next edge is preserved too, both rows meet on the corner's bisector: the
      // next row's first disk is this row's last when their depths agree, and its run
      // from the corner has the same slope, hence the same disks up to that row's start.
      // Those are emitted once, by the next edge (claimed by both). Depths that differ by
      // rounding alone (an isosceles triangle's two legs) still give one float position.
      // (Depths a few 1e-6 apart can too, on small nearly isosceles triangles: the pair
      // goes in dropRepeatedFeatureCentres.)
      const int next = (i + 1) % 3;
      const bool meets = Preserved[next] && depth[next] > 0.0;
      const int last = meets && std::abs(depth[next] - d) <= 1e-9 * d ? n - 1 : n;
      for (int k = 0; k < last; ++k)
      {
        rowSurfel(i, t0 + k * step, d);
      }
      claim(i, t0, t1, d);
      cornerRun(i, k0[i], d, t0, false, 0.0);
      cornerRun(i, k1[i], d, Length[i] - t1, true, meets ? depth[next] / k0[next] : 0.0);
    }
  }

  void lattice()
  {
    const double y2 = P2[2].y(), x2 = P2[2].x(), L = P2[1].x();
    const int rows = ceilInt(y2 * InvH);
    if (rows == 1 && L <= H && !AnyPreserved)
    {
      smallTriangle();
      return;
    }
    const double leftSlope = x2 / y2, rightSlope = (x2 - L) / y2;
    const auto left = [&](double y) { return leftSlope * y; };
    const auto right = [&](double y) { return L + rightSlope * y; };
    for (int j = 0; j < rows; ++j)
    {
      const double ylo = j * H, yhi = (j + 1) * H, ytop = std::min(yhi, y2);
      const int first = floorInt(std::min(left(ylo), left(ytop)) * InvH);
      const int last = std::max(first, ceilInt(std::max(right(ylo), right(ytop)) * InvH) - 1);
      // Pixels whose square lies wholly inside the triangle need no clipping, and runs of
      // squares inside a feature strip or a vertex disk (convex: their part of the
      // triangle too) are skipped whole, border pixels included.
      int innerFirst = 1, innerLast = 0;
      if (yhi <= y2)
      {
        innerFirst = ceilInt(std::max(left(ylo), left(yhi)) * InvH);
        innerLast = floorInt(std::min(right(ylo), right(yhi)) * InvH) - 1;
      }
      int skips = 0;
      Run skip[MaxRows + 3]; // not initialised: only the first skips are written and read
      // Rows of border pixels only: the vertex disks' runs (the feature strips' many
      // claims cost more than clipping those few pixels).
      coveredRuns(ylo, yhi, innerFirst <= innerLast, skip, skips);
      for (int i = first; i <= last; ++i)
      {
        bool isCovered = false;
        for (int k = 0; k < skips && !isCovered; ++k)
        {
          isCovered = i >= skip[k].Lo && i <= skip[k].Hi;
        }
        if (isCovered)
        {
          continue;
        }
        if (i >= innerFirst && i <= innerLast)
        {
          fullPixel(Vec2(i * H, j * H));
        }
        else
        {
          pixel(Vec2(i * H, j * H), H, 0);
        }
      }
    }
  }

private:
  void rowSurfel(int edge, double t, double depth)
  {
    emit(P2[edge] + t * Dir[edge] + depth * Inward[edge], depth + S.overEdge);
    ++Sink_.feature;
    if (!Sink_.countOnly)
    {
      Sink_.featureAt.push_back(static_cast<std::uint32_t>(Sink_.surfels.size() - 1));
    }
  }

  // [t0, t1] x [0, 2 depth] along edge is covered; kept while there is room (a
  // region left unclaimed is only rasterised, never left uncovered).
  void claim(int edge, double t0, double t1, double depth)
  {
    if (Rows < MaxRows)
    {
      Row_[Rows++] = Row{ edge, t0, t1, 2.0 * depth * (1.0 - 1e-6) };
    }
  }

  // The row's corner: disks of depth k t (radius depth + e) from the corner up to
  // where the row reaches full depth at distance end from the corner. Two neighbours
  // whose depth-0 half-widths add up to their distance cover [0, 2 * smaller depth]
  // between them; the first one covers the corner itself. mirrored: the corner at the
  // edge's far end.
  // shared: disks nearer the corner than this are another run's, claimed but not emitted.
  void cornerRun(int edge, double k, double depth, double end, bool mirrored, double shared)
  {
    if (!(k < std::numeric_limits<double>::infinity()))
    {
      return;
    }
    const double e = S.overEdge, L = Length[edge];
    const auto at = [&](double t) { return mirrored ? L - t : t; };
    const auto claimBetween = [&](double a, double b, double dep) {
      claim(edge, std::min(at(a), at(b)), std::max(at(a), at(b)), dep);
    };
    double t = 0.999 * e * (k + std::sqrt(k * k + 1.0)), previous = 0.0, previousDepth = -1.0;
    // A disk this close to end is the row's end disk, to float precision
    // (measured: libcgal-demo's man.off put two surfels on one point).
    const double stop = end * (1.0 - 1e-5);
    while (t < stop)
    {
      const double dep = k * t;
      if (t >= shared)
      {
        rowSurfel(edge, at(t), dep);
      }
      claimBetween(previous, t, previousDepth < 0.0 ? dep : std::min(dep, previousDepth));
      previous = t;
      previousDepth = dep;
      t += 2.0 * std::sqrt(2.0 * dep * e + e * e);
    }
    if (previousDepth >= 0.0)
    {
      claimBetween(previous, end, std::min(previousDepth, depth));
    }
    else
    {
      // No room for a corner disk: the row's first disk, at end, reaches over the
      // corner already (end <= e (k + sqrt(k^2 + 1)) makes end^2 <= 2 d e + e^2).
      claimBetween(0.0, end, depth);
    }
  }

  struct Run
  {
    int Lo, Hi; // pixel columns
  };
  struct Row
  {
    int Edge;
    double T0, T1, Depth;
  };
  struct Disk
  {
    Vec2 Centre;
    double Radius2, Offset;
    Vec2 Slope; // off-plane distance = Offset + Slope . p
    bool Flat;  // within d_t of the disk's plane on every pixel of the triangle
  };
  static constexpr int MaxSplits = 6;
  // Fraction of the room a disk centre keeps from a triangle edge it would otherwise sit
  // on: centres strictly inside their triangle, so no two triangles emit one position.
  static constexpr double InsideMargin = 1e-3;
  static constexpr int Wide = std::numeric_limits<int>::max() / 4; // no bound on a run
  static constexpr int MaxRows = 48;

  double depth(int edge, const Vec2& p) const { return Inward[edge].dot(p - P2[edge]); }

  // The part of the square [corner, corner + size]^2 inside the triangle.
  int clip(const Vec2& corner, double size, Vec2* out, bool& full) const
  {
    // Clipped back and forth between out and tmp (at most 7 corners), no copies per edge.
    Vec2 tmp[8];
    Vec2 *a = out, *b = tmp;
    int n = 4;
    a[0] = corner;
    a[1] = corner + Vec2(size, 0);
    a[2] = corner + Vec2(size, size);
    a[3] = corner + Vec2(0, size);
    full = true;
    for (int e = 0; e < 3 && n > 0; ++e)
    {
      double dist[8];
      bool allIn = true;
      for (int k = 0; k < n; ++k)
      {
        dist[k] = depth(e, a[k]);
        allIn = allIn && dist[k] >= 0.0;
      }
      if (allIn)
      {
        continue;
      }
      full = false;
      int m = 0;
      for (int k = 0; k < n; ++k)
      {
        const int next = k + 1 < n ? k + 1 : 0; // (no integer division per vertex)
        if (dist[k] >= 0.0)
        {
          b[m++] = a[k];
        }
        if ((dist[k] >= 0.0) != (dist[next] >= 0.0))
        {
          b[m++] = a[k] + (dist[k] / (dist[k] - dist[next])) * (a[next] - a[k]);
        }
      }
      n = m;
      std::swap(a, b);
    }
    if (a != out)
    {
      std::copy(a, a + n, out);
    }
    return n;
  }

  // The depth from edge up to which the feature rows cover every t in [a, b] (the
  // claims of that edge in a row without gaps), or -1 when they do not reach over it.
  double claimedDepth(int edge, double a, double b) const
  {
    int ids[MaxRows], m = 0;
    for (int r = 0; r < Rows; ++r)
    {
      if (Row_[r].Edge == edge && Row_[r].T1 >= a && Row_[r].T0 <= b)
      {
        int k = m++;
        for (; k > 0 && Row_[ids[k - 1]].T0 > Row_[r].T0; --k)
        {
          ids[k] = ids[k - 1];
        }
        ids[k] = r;
      }
    }
    const double eps = 1e-9 * Length[edge];
    double reach = a, depth = std::numeric_limits<double>::infinity();
    for (int k = 0; k < m; ++k)
    {
      if (Row_[ids[k]].T0 > reach + eps)
      {
        return -1.0;
      }
      reach = std::max(reach, Row_[ids[k]].T1);
      depth = std::min(depth, Row_[ids[k]].Depth);
    }
    return m > 0 && reach >= b - eps ? depth : -1.0;
  }

  // Keeps the part of poly at depth >= limit from edge (Sutherland-Hodgman, one plane).
  int clipBelow(Vec2* poly, int n, int edge, double limit) const
  {
    Vec2 out[12];
    double dist[12];
    for (int k = 0; k < n; ++k)
    {
      dist[k] = depth(edge, poly[k]) - limit;
    }
    int m = 0;
    for (int k = 0; k < n && m < 11; ++k)
    {
      const int next = k + 1 < n ? k + 1 : 0;
      if (dist[k] >= 0.0)
      {
        out[m++] = poly[k];
      }
      if ((dist[k] >= 0.0) != (dist[next] >= 0.0))
      {
        out[m++] = poly[k] + (dist[k] / (dist[k] - dist[next])) * (poly[next] - poly[k]);
      }
    }
    std::copy(out, out + m, poly);
    return m;
  }

  bool covered(const Vec2* poly, int n) const
  {
    for (int r = 0; r < Rows; ++r)
    {
      const Row& row = Row_[r];
      bool inside = true;
      for (int k = 0; k < n && inside; ++k)
      {
        const Vec2 q = poly[k] - P2[row.Edge];
        const double t = q.dot(Dir[row.Edge]);
        inside = t >= row.T0 && t <= row.T1 && q.dot(Inward[row.Edge]) <= row.Depth;
      }
      if (inside)
      {
        return true;
      }
    }
    for (int i = 0; i < Disks; ++i)
    {
      const Disk& d = Disk_[i];
      bool inside = true;
      for (int k = 0; k < n && inside; ++k)
      {
        const double off = d.Offset + d.Slope.dot(poly[k]);
        inside = std::abs(off) <= S.flatness && (poly[k] - d.Centre).squaredNorm() - off * off <= d.Radius2;
      }
      if (inside)
      {
        return true;
      }
    }
    return false;
  }

  // Pixel columns i (squares [i H, (i + 1) H] x [ylo, yhi]) all four corners of which
  // satisfy alpha x + beta y + gamma <= 0: an interval, intersected into [lo, hi].
  void linearRun(double alpha, double beta, double gamma, double ylo, double yhi, int& lo, int& hi) const
  {
    const double rest = -gamma - std::max(beta * ylo, beta * yhi) - std::max(0.0, alpha * H);
    // Bounds beyond +-2 Wide (or NaN) leave an interval of real columns as it is.
    constexpr double Far = 2.0 * Wide;
    if (alpha > 1e-12)
    {
      const double q = rest / (alpha * H);
      if (q < hi)
      {
        hi = floorInt(std::max(q, -Far));
      }
    }
    else if (alpha < -1e-12)
    {
      const double q = rest / (alpha * H);
      if (q > lo)
      {
        lo = ceilInt(std::min(q, Far));
      }
    }
    else if (rest < 0.0)
    {
      hi = lo - 1;
    }
  }

  // The runs of pixels (whole squares) of one row lying in a feature strip (when strips)
  // or a vertex disk (the test of covered(), as linear and circular bounds per row).
  void coveredRuns(double ylo, double yhi, bool strips, Run* runs, int& count) const
  {
    for (int r = 0; r < Rows && strips; ++r)
    {
      const Row& row = Row_[r];
      const Vec2 &o = P2[row.Edge], &d = Dir[row.Edge], &n = Inward[row.Edge];
      int lo = -Wide, hi = Wide;
      linearRun(-d.x(), -d.y(), d.dot(o) + row.T0, ylo, yhi, lo, hi); // t >= T0
      linearRun(d.x(), d.y(), -d.dot(o) - row.T1, ylo, yhi, lo, hi);  // t <= T1
      linearRun(n.x(), n.y(), -n.dot(o) - row.Depth, ylo, yhi, lo, hi); // depth <= 2 d
      if (lo <= hi)
      {
        runs[count++] = { lo, hi };
      }
    }
    for (int k = 0; k < Disks; ++k)
    {
      // Inside the circle of the disk's radius (off-plane distance only helps) and
      // within the flatness slab.
      const Disk& d = Disk_[k];
      const double dy = std::max(std::abs(ylo - d.Centre.y()), std::abs(yhi - d.Centre.y()));
      const double w2 = d.Radius2 - dy * dy;
      if (w2 <= 0.0)
      {
        continue;
      }
      const double w = std::sqrt(w2);
      int lo = ceilInt((d.Centre.x() - w) * InvH);
      int hi = floorInt((d.Centre.x() + w) * InvH) - 1;
      if (!d.Flat && lo <= hi) // (the slab bounds only narrow the run)
      {
        linearRun(d.Slope.x(), d.Slope.y(), d.Offset - S.flatness, ylo, yhi, lo, hi);
        linearRun(-d.Slope.x(), -d.Slope.y(), -d.Offset - S.flatness, ylo, yhi, lo, hi);
      }
      if (lo <= hi)
      {
        runs[count++] = { lo, hi };
      }
    }
  }

  // A triangle inside one pixel: that pixel's part of it is the whole triangle, covered
  // most tightly by its smallest enclosing circle (circumcircle, or the longest edge's
  // midpoint circle when the triangle is right or obtuse; the longest edge is P0 P1).
  void smallTriangle()
  {
    if (covered(P2, 3))
    {
      return;
    }
    const double L = P2[1].x(), x2 = P2[2].x(), y2 = P2[2].y();
    // The circumcentre, but never nearer the longest edge than InsideMargin y2: an obtuse
    // triangle's lies beyond that edge, and a right triangle's on it, where the triangle
    // across it (the other half of a split quad) would put its disk at the same place,
    // which the eSIG refuses (measured: right triangles rounded to "not obtuse" put 4 to
    // 2,075 pairs on one point in triceratops, fandisk, bear and blade at 20,000 surfels).
    // The radius grows by about (InsideMargin y2)^2 / L.
    const Vec2 centre(0.5 * L, std::max((x2 * x2 - L * x2 + y2 * y2) / (2.0 * y2), InsideMargin * y2));
    double radius = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      radius = std::max(radius, (P2[k] - centre).norm());
    }
    emit(centre, radius);
    ++Sink_.lattice;
  }

  // A square wholly inside the triangle and in no covered run.
  void fullPixel(const Vec2& corner)
  {
    const Vec2 centre = corner + Vec2(0.5 * H, 0.5 * H);
    const double radius = H / std::sqrt(2.0);
    for (int e = 0; e < 3 && AnyPreserved; ++e)
    {
      if (Preserved[e] && radius - segmentDistance(centre, P2[e], P2[(e + 1) % 3]) > S.overEdge)
      {
        pixel(corner, H, 0); // splits (and finds covered quarters)
        return;
      }
    }
    emit(centre, radius);
    ++Sink_.lattice;
  }

  void pixel(const Vec2& corner, double size, int splits)
  {
    // (Whole squares in a feature strip or vertex disk were skipped by lattice().)
    Vec2 poly[12];
    bool full;
    int n = clip(corner, size, poly, full);
    if (n < 3)
    {
      return;
    }
    if (!full)
    {
      double area2 = 0.0;
      for (int k = 0; k < n; ++k)
      {
        const Vec2& a = poly[k];
        const Vec2& b = poly[k + 1 < n ? k + 1 : 0];
        area2 += a.x() * b.y() - a.y() * b.x();
      }
      if (area2 < 2e-4 * size * size)
      {
        return; // a sliver of the pixel: the neighbours' disks reach over it
      }
    }
    if (covered(poly, n))
    {
      return;
    }
    // Along a preserved edge the feature rows cover a strip: only the part of the piece
    // beyond it needs this disk, and that part rarely sticks out over the edge.
    for (int e = 0; e < 3 && Rows > 0; ++e)
    {
      if (!Preserved[e])
      {
        continue;
      }
      double a = std::numeric_limits<double>::infinity(), b = -a;
      for (int k = 0; k < n; ++k)
      {
        const double t = (poly[k] - P2[e]).dot(Dir[e]);
        a = std::min(a, t);
        b = std::max(b, t);
      }
      const double claimed = claimedDepth(e, a, b);
      if (claimed > 0.0)
      {
        n = clipBelow(poly, n, e, claimed);
        full = false;
        if (n < 3)
        {
          return;
        }
      }
    }
    Vec2 centre;
    double radius;
    if (full)
    {
      centre = corner + Vec2(0.5 * size, 0.5 * size);
      radius = size / std::sqrt(2.0);
    }
    else
    {
      centre = Vec2::Zero();
      for (int k = 0; k < n; ++k)
      {
        centre += poly[k];
      }
      centre /= n;
      radius = 0.0;
      for (int k = 0; k < n; ++k)
      {
        radius = std::max(radius, (poly[k] - centre).norm());
      }
    }
    if (splits < MaxSplits)
    {
      for (int e = 0; e < 3; ++e)
      {
        if (Preserved[e] && radius - segmentDistance(centre, P2[e], P2[(e + 1) % 3]) > S.overEdge)
        {
          const double half = 0.5 * size;
          pixel(corner, half, splits + 1);
          pixel(corner + Vec2(half, 0), half, splits + 1);
          pixel(corner + Vec2(0, half), half, splits + 1);
          pixel(corner + Vec2(half, half), half, splits + 1);
          return;
        }
      }
    }
    emit(centre, radius);
    ++Sink_.lattice;
  }

  void emit(const Vec2& p, double radius)
  {
    if (Sink_.countOnly)
    {
      return;
    }
    const std::uint8_t* rgb = nullptr;
    std::uint8_t mixed[3];
    if (S.source.pointColors)
    {
      // Barycentric coordinates in the 2-D frame (corner 0 at the origin).
      const double l1 = (p.x() * P2[2].y() - p.y() * P2[2].x()) * InvDet;
      const double l2 = p.y() * P2[1].x() * InvDet;
      const double l[3] = { 1.0 - l1 - l2, l1, l2 };
      for (int c = 0; c < 3; ++c)
      {
        double value = 0.0;
        for (int i = 0; i < 3; ++i)
        {
          value += std::clamp(l[i], 0.0, 1.0) * S.source.pointColors[3 * S.mesh.colorCorners[Triangle][Corner[i]] + c];
        }
        const double sum = std::clamp(l[0], 0.0, 1.0) + std::clamp(l[1], 0.0, 1.0) + std::clamp(l[2], 0.0, 1.0);
        mixed[c] = static_cast<std::uint8_t>(std::clamp(value / sum + 0.5, 0.0, 255.0));
      }
      rgb = mixed;
    }
    else if (S.source.faceColors)
    {
      rgb = S.source.faceColors + 3 * S.mesh.triangleFace[Triangle];
    }
    Sink_.add(Q[0] + p.x() * U + p.y() * W, N, radius, rgb);
  }

  const Setup& S;
  Sink& Sink_;
  double H, InvH;
  bool Valid = false;
  std::uint32_t Triangle = 0;
  int Corner[3];
  Vec3 Q[3], N, U, W;
  Vec2 P2[3], Dir[3], Inward[3];
  double Length[3], Angle[3], InvDet = 0.0;
  bool Preserved[3];
  bool AnyPreserved = false;
  Row Row_[MaxRows];
  int Rows = 0;
  Disk Disk_[3];
  int Disks = 0;
};

// Whether one of the triangle's vertex disks covers it all (within d_t of its plane):
// the common case on meshes finer than the lattice, worth deciding before rasterising.
bool insideVertexDisk(const Setup& s, std::uint32_t t, double rPixel)
{
  const auto& tri = s.mesh.triangles[t];
  for (int k = 0; k < 3; ++k)
  {
    const double r = s.vertexRadius(tri[k], rPixel);
    if (r <= 0.0)
    {
      continue;
    }
    const Vec3 centre = pointAt(s.mesh.points, tri[k]);
    const Vec3& n = s.disks[tri[k]].normal;
    bool inside = true;
    for (int j = 1; j < 3 && inside; ++j)
    {
      const Vec3 d = pointAt(s.mesh.points, tri[(k + j) % 3]) - centre;
      const double off = n.dot(d);
      inside = std::abs(off) <= s.flatness && d.squaredNorm() - off * off <= r * r;
    }
    if (inside)
    {
      return true;
    }
  }
  return false;
}

// Calls emit(i, sink) for i in [begin, end) in chunks of grain that the threads take in
// turn, each chunk with its own sink, and appends the sinks to out in order: the output
// does not depend on the threads. local: the sinks, kept between calls for their capacity. reserve:
// surfels a chunk is expected to hold.
template <class Emit>
void emitInOrder(std::size_t begin, std::size_t end, std::size_t grain, std::size_t reserve, Sink& out,
  std::vector<Sink>& local, Emit&& emit)
{
  const std::size_t chunks = chunksOf(end - begin, grain);
  if (local.size() < chunks)
  {
    local.resize(chunks);
  }
  for (std::size_t c = 0; c < chunks; ++c)
  {
    Sink& l = local[c];
    l.countOnly = out.countOnly;
    l.feature = l.vertex = l.lattice = 0;
    l.surfels.clear(); // the capacity stays for the next call
    l.colors.clear();
    l.featureAt.clear();
    if (!l.countOnly)
    {
      l.surfels.reserve(reserve); // the expected count: few growths
    }
  }
  forChunks(chunks, end - begin, [&](std::size_t c, std::size_t b0, std::size_t e0) {
    for (std::size_t i = begin + b0; i < begin + e0; ++i)
    {
      emit(i, local[c]);
    }
  });
  for (std::size_t c = 0; c < chunks; ++c)
  {
    const Sink& l = local[c];
    out.feature += l.feature;
    out.vertex += l.vertex;
    out.lattice += l.lattice;
    const std::size_t at = out.radii.size(), n = l.surfels.size();
    out.points.resize(3 * (at + n));
    out.normals.resize(3 * (at + n));
    out.radii.resize(at + n);
    float *points = out.points.data() + 3 * at, *normals = out.normals.data() + 3 * at, *radii = out.radii.data() + at;
    for (std::size_t i = 0; i < n; ++i)
    {
      const Sink::Surfel& x = l.surfels[i];
      std::copy(x.point, x.point + 3, points + 3 * i);
      std::copy(x.normal, x.normal + 3, normals + 3 * i);
      radii[i] = x.radius;
    }
    out.colors.insert(out.colors.end(), l.colors.begin(), l.colors.end());
    for (const std::uint32_t k : l.featureAt)
    {
      out.featureAt.push_back(static_cast<std::uint32_t>(at + k));
    }
  }
}

// Feature surfels (rows, corner runs) can land on the float position of another, from
// the triangle across an edge (each inside its own triangle by less than the float
// spacing there) or from an overlapping face: at the default options 22 of
// libcgal-demo's 137 meshes had such pairs, 420 in all (cube-meshed 168, boeing 69, mpi
// 67; man.off's two rows 1e-8 from the shared edge of two 1e-4 long triangles; mpi's are
// not all near an edge). The eSIG refuses two surfels at one point, so of each pair the
// larger disk stays. Only feature surfels are compared (the lattice keeps its centres a
// pixel fraction inside), in an open-addressing table on their coordinates' bits, and the
// dropped ones are replaced by the last surfels: a sort of them and a compaction of the
// arrays cost 15-40 % of the conversion (cheese, man, cube-meshed), this no more than the
// timing noise. Returns how many went.
std::size_t dropRepeatedFeatureCentres(Sink& out, bool colored)
{
  const std::vector<std::uint32_t>& features = out.featureAt;
  std::size_t capacity = 16;
  while (capacity < 2 * features.size())
  {
    capacity *= 2;
  }
  std::vector<std::uint32_t> slots(capacity, 0); // surfel index + 1; 0: empty
  const float* p = out.points.data();
  const auto same = [&](std::uint32_t a, std::uint32_t b) {
    return p[3 * a] == p[3 * b] && p[3 * a + 1] == p[3 * b + 1] && p[3 * a + 2] == p[3 * b + 2];
  };
  std::vector<std::uint32_t> dropped;
  for (const std::uint32_t i : features)
  {
    std::uint32_t bits[3];
    std::memcpy(bits, p + 3 * std::size_t(i), sizeof bits);
    for (std::uint32_t& b : bits)
    {
      b = b == 0x80000000u ? 0u : b; // -0 is +0's position
    }
    std::uint64_t hash = (bits[0] * 0x9E3779B97F4A7C15ull) ^ (bits[1] * 0xC2B2AE3D27D4EB4Full) ^
      (bits[2] * 0x165667B19E3779F9ull);
    hash ^= hash >> 29;
    for (std::size_t slot = hash & (capacity - 1);; slot = (slot + 1) & (capacity - 1))
    {
      if (slots[slot] == 0)
      {
        slots[slot] = i + 1;
        break;
      }
      const std::uint32_t other = slots[slot] - 1;
      if (same(i, other))
      {
        // The larger disk stays in the table (ties: the earlier one).
        const bool keepNew = out.radii[i] > out.radii[other];
        dropped.push_back(keepNew ? other : i);
        if (keepNew)
        {
          slots[slot] = i + 1;
        }
        break;
      }
    }
  }
  if (dropped.empty())
  {
    return 0;
  }
  // Each goes by moving the last surfel into its place (from the highest index down, so
  // that the last one is never one still to go): no pass over all of them.
  std::sort(dropped.begin(), dropped.end(), std::greater<>());
  for (const std::uint32_t i : dropped)
  {
    const std::size_t last = out.radii.size() - 1;
    std::copy_n(&out.points[3 * last], 3, &out.points[3 * std::size_t(i)]);
    std::copy_n(&out.normals[3 * last], 3, &out.normals[3 * std::size_t(i)]);
    out.radii[i] = out.radii[last];
    out.points.resize(3 * last);
    out.normals.resize(3 * last);
    out.radii.resize(last);
    if (colored)
    {
      std::copy_n(&out.colors[3 * last], 3, &out.colors[3 * std::size_t(i)]);
      out.colors.resize(3 * last);
    }
  }
  out.feature -= dropped.size();
  return dropped.size();
}

// Vertex disks larger than a lattice pixel, then every triangle; in batches so that
// progress is reported from the calling thread.
void run(const Setup& s, double h, Sink& out, const std::function<void(double)>& progress, double from, double to)
{
  const PreparedMesh& mesh = s.mesh;
  const double rPixel = h / std::sqrt(2.0);
  std::vector<Sink> local;
  const std::size_t T = mesh.triangles.size();
  // About one surfel per vertex and per pixel of area at most: the output rarely grows
  // (each growth copies all of it on the calling thread).
  const double latticeExpected = 1.1 * mesh.totalArea / (h * h);
  if (!out.countOnly)
  {
    const std::size_t expected = mesh.pointCount + static_cast<std::size_t>(latticeExpected) + 1024;
    out.points.reserve(3 * expected);
    out.normals.reserve(3 * expected);
    out.radii.reserve(expected);
    if (s.colored())
    {
      out.colors.reserve(3 * expected);
    }
  }
  constexpr std::size_t VertexGrain = 4096, TriangleGrain = 256;
  emitInOrder(0, mesh.pointCount, VertexGrain, VertexGrain, out, local, [&](std::size_t i, Sink& sink) {
    const std::uint32_t v = static_cast<std::uint32_t>(i);
    const double radius = s.vertexRadius(v, rPixel);
    if (radius > 0.0)
    {
      ++sink.vertex;
      if (!sink.countOnly)
      {
        const std::uint8_t* rgb = s.source.pointColors ? s.source.pointColors + 3 * v : nullptr;
        if (!rgb && s.source.faceColors)
        {
          // Faces meet at a vertex: the colour of one of them.
          rgb = s.source.faceColors + 3 * mesh.triangleFace[s.diskTriangle[v]];
        }
        sink.add(pointAt(mesh.points, v), s.disks[v].normal, radius, rgb);
      }
    }
  });
  // Batches for progress, and so that the sinks hold one batch at a time: of about 64 K
  // expected surfels (the join then reads them from cache) or 256 K triangles, at most
  // 16. Each batch waits for its last chunk, so no more than that.
  const std::size_t batches = std::min<std::size_t>(
    16, std::max<std::size_t>({ 1, T / 262144, static_cast<std::size_t>(latticeExpected / 65536.0) }));
  // A chunk holds at most a grain of its batch's triangles: on a mesh of fewer triangles
  // than a grain, the whole expected count (cube.off's 12 at 1e8 surfels asked 21 times
  // that of every chunk, 66 GB, and failed).
  const std::size_t chunkTriangles = std::min(TriangleGrain, std::max<std::size_t>(1, (T + batches - 1) / batches));
  const std::size_t perChunk = static_cast<std::size_t>(latticeExpected * double(chunkTriangles) / double(T)) + 16;
  for (std::size_t b = 0; b < batches; ++b)
  {
    emitInOrder(T * b / batches, T * (b + 1) / batches, TriangleGrain, perChunk, out, local, [&](std::size_t t,
                                                                                               Sink& sink) {
      if (!mesh.preserved[t] && insideVertexDisk(s, static_cast<std::uint32_t>(t), rPixel))
      {
        return;
      }
      TriangleRaster raster(s, static_cast<std::uint32_t>(t), h, sink);
      if (raster.valid())
      {
        raster.featureRows();
        raster.lattice();
      }
    });
    if (progress)
    {
      progress(from + (to - from) * double(b + 1) / double(batches));
    }
  }
}

constexpr double MaxSurfels = 2.0e8;

// The x in [lo, hi] whose count(x) (falling with x) is nearest target, found within 1 %
// if it can be: each round corrects x as if count went with x^-slope (from the last
// two rounds, guess at first), by at most the factor step, within a bracket that
// shrinks. floorReached: count(hi) is still above target.
struct TargetSearch
{
  double best = 0.0, count = 0.0, error = std::numeric_limits<double>::infinity();
  bool floorReached = false;
};

TargetSearch searchTarget(double target, double lo, double hi, double start, double slope, double step, int rounds,
  const std::function<double(double)>& count)
{
  TargetSearch result;
  double x = std::clamp(start, lo, hi), previousX = 0.0, previousCount = 0.0;
  bool hiMeasured = false;
  for (int round = 0; round < rounds; ++round)
  {
    const double c = count(x);
    const double error = std::abs(c - target) / target;
    if (error < result.error)
    {
      result = TargetSearch{ x, c, error, false };
    }
    if (error < 0.01)
    {
      break;
    }
    if (c > target && x >= hi)
    {
      result.floorReached = true;
      break;
    }
    hiMeasured = hiMeasured || x >= hi || c < target;
    if (previousX > 0.0 && previousX != x && previousCount != c)
    {
      slope = std::clamp(std::log(previousCount / c) / std::log(x / previousX), 0.25, 4.0);
    }
    previousX = x;
    previousCount = c;
    (c > target ? lo : hi) = x;
    double next = x * std::clamp(std::pow(c / target, 1.0 / slope), 1.0 / step, step);
    if (c > target && next >= hi && !hiMeasured)
    {
      next = hi; // the end of the range itself: is the target reachable at all?
    }
    else if (!(next > lo && next < hi))
    {
      next = std::sqrt(lo * hi);
    }
    x = next;
  }
  return result;
}


void requireFraction(double value, const char* name, bool zeroAllowed)
{
  if (!(value >= 0.0) || (!zeroAllowed && value == 0.0) || !std::isfinite(value))
  {
    throw Error(std::string("surfelize: ") + name + " must be " + (zeroAllowed ? ">= 0" : "> 0") +
      " (a fraction of the bounding-box diagonal), got " + std::to_string(value));
  }
}
} // namespace

SurfelizeResult surfelize(const MeshView& mesh, const SurfelizeOptions& options,
  const std::function<void(double)>& progress)
{
  const PreparedMesh prepared = prepareMesh(mesh, options.CreaseAngle);
  if (progress)
  {
    progress(0.1);
  }
  return surfelize(prepared, mesh, options, progress);
}

SurfelizeResult surfelize(const PreparedMesh& mesh, const MeshView& source, const SurfelizeOptions& o,
  const std::function<void(double)>& progress)
{
  requireFraction(o.FlatnessThreshold, "the flatness threshold d_t", true);
  requireFraction(o.OverEdgeError, "the over-edge error e_max", false);
  requireFraction(o.MinRadius, "the minimum radius r_min", true);
  requireFraction(o.MaxRadius, "the maximum radius r_max", false);
  if (o.MinRadius > o.MaxRadius)
  {
    throw Error("surfelize: the radius range is empty (r_min " + std::to_string(o.MinRadius) + " > r_max " +
      std::to_string(o.MaxRadius) + ")");
  }
  if (o.UseTargetCount && (o.TargetCount == 0 || double(o.TargetCount) > MaxSurfels))
  {
    throw Error("surfelize: the target surfel count must be in [1, " +
      std::to_string(static_cast<long long>(MaxSurfels)) + "], got " + std::to_string(o.TargetCount));
  }
  if (!o.UseTargetCount)
  {
    requireFraction(o.LatticeSpacing, "the lattice spacing h", false);
  }
  const double D = mesh.diagonal;
  // The absolute lengths with the feature budget (e_max, r_max) scaled by relax.
  const auto makeSetup = [&](double relax) {
    auto s = std::make_unique<Setup>(Setup{ mesh, source, o.FlatnessThreshold * D, relax * o.OverEdgeError * D,
      o.MinRadius * D, relax * o.MaxRadius * D, {}, {} });
    vertexDisks(*s);
    return s;
  };
  std::unique_ptr<Setup> s = makeSetup(1.0);

  double h = o.LatticeSpacing * D, relax = 1.0;
  if (o.UseTargetCount)
  {
    const double target = static_cast<double>(o.TargetCount);
    const double hCap = std::sqrt(2.0) * s->maxRadius;
    int rounds = 0;
    const auto count = [&](const Setup& setup, double spacing) {
      Sink counter;
      counter.countOnly = true;
      run(setup, spacing, counter, {}, 0.0, 0.0);
      if (progress)
      {
        progress(0.1 + 0.5 * std::min(1.0, ++rounds / 24.0));
      }
      return static_cast<double>(std::max<std::size_t>(1, counter.total()));
    };
    // Phase 1, the lattice: h in [sqrt 2 r_min, sqrt 2 r_max] (the lattice radius
    // h / sqrt 2 within [r_min, r_max]), the count going about with 1 / h^2.
    const TargetSearch lattice = searchTarget(target, std::max(std::sqrt(2.0) * s->minRadius, 1e-6 * D), hCap,
      std::sqrt(mesh.totalArea / target), 2.0, 2.0, 16, [&](double x) { return count(*s, x); });
    h = lattice.best;
    if (lattice.floorReached && lattice.error >= 0.01)
    {
      // Phase 2: even the coarsest lattice gives too many, the feature rows (spaced by
      // 2 sqrt(2 r e_max)) and the one surfel of each small triangle no vertex disk holds
      // setting the floor.
      // The user asked for a count: the feature budget grows with the spacing, e_max
      // and r_max by relax and h = sqrt 2 r_max relax (relax <= 100, r_max <= 1).
      const double most = std::max(1.0, std::min({ 100.0, 1.0 / o.MaxRadius, 1.0 / o.OverEdgeError }));
      std::unique_ptr<Setup> relaxed;
      const TargetSearch features = searchTarget(target, 1.0, most,
        std::pow(lattice.count / target, 2.0), 0.5, 4.0, 12, [&](double k) {
          relaxed = makeSetup(k);
          return count(*relaxed, hCap * k);
        });
      if (features.error < lattice.error)
      {
        relax = features.best;
        h = hCap * relax;
        s = makeSetup(relax);
      }
    }
  }
  // One surfel per pixel of area at least: refuse what would not fit in memory (28 bytes a
  // surfel in Core, as much again in the VTK output) instead of failing half way.
  const double pixels = mesh.totalArea / (h * h);
  if (!(pixels <= MaxSurfels))
  {
    throw Error("surfelize: the lattice spacing " + std::to_string(h / D) + " would make about " +
      std::to_string(static_cast<long long>(pixels)) + " surfels, more than the " +
      std::to_string(static_cast<long long>(MaxSurfels)) + " allowed: use a larger spacing");
  }

  Sink out;
  run(*s, h, out, progress, o.UseTargetCount ? 0.6 : 0.1, 1.0);
  const std::size_t repeated = dropRepeatedFeatureCentres(out, s->colored());
  if (out.points.empty())
  {
    // Measured: a lone triangle 1e-9 high on a base of 1 (area 5e-10 of the diagonal
    // squared) takes no surfel; an empty output would pass for a result.
    std::ostringstream area;
    area << std::setprecision(3) << mesh.totalArea / (D * D);
    throw Error("surfelize: no surfel could be placed: the mesh's " + std::to_string(mesh.triangles.size()) +
      " triangles have an area of " + area.str() +
      " times the bounding-box diagonal squared, too thin to cover (a degenerate or near-degenerate mesh?)");
  }
  SurfelizeResult result;
  result.diagonal = D;
  result.latticeSpacing = h;
  result.overEdgeError = s->overEdge;
  result.maxRadius = s->maxRadius;
  result.featureRelaxation = relax;
  result.featureSurfels = out.feature;
  result.vertexSurfels = out.vertex;
  result.latticeSurfels = out.lattice;
  result.repeatedCentresDropped = repeated;
  result.creaseEdges = mesh.creaseEdges;
  result.boundaryEdges = mesh.boundaryEdges;
  result.nonManifoldEdges = mesh.nonManifoldEdges;
  result.eulerCharacteristic = mesh.eulerCharacteristic;
  result.components = mesh.components;
  result.surfels.points = std::move(out.points);
  result.surfels.normals = std::move(out.normals);
  result.surfels.radii = std::move(out.radii);
  if (s->colored())
  {
    result.surfels.colors = std::move(out.colors);
  }
  return result;
}

SurfelSet perVertexSurfels(const PreparedMesh& mesh)
{
  const Incidence inc = incidence(mesh);
  SurfelSet out;
  for (std::uint32_t v = 0; v < mesh.pointCount; ++v)
  {
    if (inc.count(v) == 0)
    {
      continue;
    }
    const Vec3 p = pointAt(mesh.points, v);
    Vec3 n = Vec3::Zero();
    double radius = 0.0;
    for (std::uint32_t i = inc.offsets[v]; i < inc.offsets[v + 1]; ++i)
    {
      const std::uint32_t t = inc.triangles[i];
      const auto& tri = mesh.triangles[t];
      n += mesh.areas[t] * toVec(mesh.normals[t]);
      radius = std::max(radius, triangleCoveringRadius(pointAt(mesh.points, tri[0]), pointAt(mesh.points, tri[1]),
                                  pointAt(mesh.points, tri[2])));
    }
    if (n.norm() > 0.0)
    {
      n.normalize();
    }
    out.points.insert(out.points.end(), { float(p.x()), float(p.y()), float(p.z()) });
    out.normals.insert(out.normals.end(), { float(n.x()), float(n.y()), float(n.z()) });
    out.radii.push_back(float(radius));
  }
  return out;
}
} // namespace surfelkit
