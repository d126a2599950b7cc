// SPDX-License-Identifier: GPL-3.0-or-later
// (this benchmark program links CGAL, which is GPL; it is never part of the plugin)
// Ground truth for the real-mesh geodesic benchmark: exact polyhedral geodesic distances
// between seeded random vertex pairs of a triangle mesh, by CGAL's
// Surface_mesh_shortest_path (Xin-Wang / Chen-Han style exact algorithm on the mesh).
//
//   ExactMeshGeodesics MESH.off [--sources S] [--targets T] [--seed K] > exact.tsv
//   ExactMeshGeodesics MESH.off --pairs OTHER.tsv > exact.tsv
//   ExactMeshGeodesics MESH.off --points POINTS.tsv > exact.tsv
//
// Prints a TSV: '#' comment lines (mesh, counts, timing), then `source target distance`
// per pair (0-based vertex ids in file order, the order SurfelKit's OFF reader uses).
// S random sources (default 10), each with T random targets (default 10): one sequence
// tree per source answers all its targets, which is what makes exact geodesics on
// 40 K-vertex meshes affordable. Pairs CGAL cannot join (other component) are left out.
// --pairs: the source-target pairs of another TSV instead (e.g. a coarse mesh's pairs on
// its subdivision, whose first vertices are the coarse ones: CGAL's refined_elephant is
// elephant after two Loop rounds).
// --points: pairs of points on the mesh, each row `source target sx sy sz tx ty tz` (the
// ids are labels, e.g. surfel ids; BenchRealMeshGeodesics --surfelize writes such a file):
// each point is located on its nearest face (AABB tree) and the exact distance between
// the two face locations is printed as `source target distance` followed by the two
// points as given, so that the reader can check they are the ones it meant. --paths OUT
// also writes each exact geodesic's polyline to OUT (for looking at where a path errs).
//
// CGAL's Surface_mesh_shortest_path is GPL-3: this program is a separate benchmark tool,
// never linked into SurfelKit's libraries or plugin (those stay BSD-3-Clause).
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Traits = CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<Traits>;
using Vertex = Mesh::Vertex_index;
using FacePrimitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using FaceTreeTraits = CGAL::AABB_traits<Kernel, FacePrimitive>;
using FaceTree = CGAL::AABB_tree<FaceTreeTraits>;

namespace
{
// --points: exact distances between located point pairs, one sequence tree per source label.
int pointPairs(const Mesh& mesh, const std::string& pointsFile, const std::string& pathsFile)
{
  struct PointPair
  {
    unsigned Source, Target;
    std::array<double, 3> A, B;
  };
  std::ifstream in(pointsFile);
  if (!in)
  {
    std::fprintf(stderr, "error: cannot open %s\n", pointsFile.c_str());
    return 1;
  }
  std::vector<PointPair> pairs;
  std::string line;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#' || line.rfind("source", 0) == 0)
    {
      continue;
    }
    std::istringstream l(line);
    PointPair p;
    if (!(l >> p.Source >> p.Target >> p.A[0] >> p.A[1] >> p.A[2] >> p.B[0] >> p.B[1] >> p.B[2]))
    {
      std::fprintf(stderr, "error: %s: bad row '%s' (want source target sx sy sz tx ty tz)\n", pointsFile.c_str(),
        line.c_str());
      return 1;
    }
    pairs.push_back(p);
  }
  const auto t0 = std::chrono::steady_clock::now();
  FaceTree tree;
  {
    ShortestPath locator(mesh);
    locator.build_aabb_tree(tree);
  }
  auto locate = [&](const std::array<double, 3>& p) {
    return ShortestPath::locate(Kernel::Point_3(p[0], p[1], p[2]), tree, mesh, get(CGAL::vertex_point, mesh));
  };
  std::map<unsigned, std::vector<std::size_t>> bySource;
  for (std::size_t k = 0; k < pairs.size(); ++k)
  {
    bySource[pairs[k].Source].push_back(k);
  }
  std::vector<double> distance(pairs.size(), -1.0);
  std::vector<std::vector<Kernel::Point_3>> paths(pathsFile.empty() ? 0 : pairs.size());
  for (const auto& [source, rows] : bySource)
  {
    ShortestPath shortest(mesh);
    shortest.add_source_point(locate(pairs[rows.front()].A));
    shortest.build_sequence_tree();
    for (std::size_t k : rows)
    {
      const auto target = locate(pairs[k].B);
      distance[k] = shortest.shortest_distance_to_source_points(target.first, target.second).first;
      if (!pathsFile.empty())
      {
        shortest.shortest_path_points_to_source_points(target.first, target.second, std::back_inserter(paths[k]));
      }
    }
  }
  if (!pathsFile.empty())
  {
    // One line per pair, `source target x y z x y z ...` from the target to the source.
    std::FILE* out = std::fopen(pathsFile.c_str(), "w");
    if (!out)
    {
      std::fprintf(stderr, "error: cannot write %s\n", pathsFile.c_str());
      return 1;
    }
    for (std::size_t k = 0; k < pairs.size(); ++k)
    {
      std::fprintf(out, "%u\t%u", pairs[k].Source, pairs[k].Target);
      for (const Kernel::Point_3& q : paths[k])
      {
        std::fprintf(out, "\t%.9g\t%.9g\t%.9g", CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
      }
      std::fprintf(out, "\n");
    }
    std::fclose(out);
  }
  std::printf("source\ttarget\tdistance\tsx\tsy\tsz\ttx\tty\ttz\n");
  int written = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k)
  {
    const PointPair& p = pairs[k];
    if (distance[k] > 0 && std::isfinite(distance[k]))
    {
      std::printf("%u\t%u\t%.17g\t%.9g\t%.9g\t%.9g\t%.9g\t%.9g\t%.9g\n", p.Source, p.Target, distance[k], p.A[0], p.A[1],
        p.A[2], p.B[0], p.B[1], p.B[2]);
      ++written;
    }
  }
  std::printf("# pairs\t%d\n# seconds\t%.3f\n", written,
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  std::string file;
  int sources = 10, targets = 10;
  unsigned long long seed = 1;
  std::string pairsFile, pointsFile, pathsFile;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--sources" && i + 1 < argc)
    {
      sources = std::stoi(argv[++i]);
    }
    else if (a == "--targets" && i + 1 < argc)
    {
      targets = std::stoi(argv[++i]);
    }
    else if (a == "--seed" && i + 1 < argc)
    {
      seed = std::stoull(argv[++i]);
    }
    else if (a == "--pairs" && i + 1 < argc)
    {
      pairsFile = argv[++i];
    }
    else if (a == "--points" && i + 1 < argc)
    {
      pointsFile = argv[++i];
    }
    else if (a == "--paths" && i + 1 < argc)
    {
      pathsFile = argv[++i];
    }
    else if (file.empty() && a[0] != '-')
    {
      file = a;
    }
    else
    {
      std::fprintf(stderr, "usage: %s MESH.off [--sources S] [--targets T] [--seed K] [--pairs TSV | --points TSV [--paths OUT]]\n", argv[0]);
      return 2;
    }
  }
  if (file.empty())
  {
    std::fprintf(stderr, "usage: %s MESH.off [--sources S] [--targets T] [--seed K] [--pairs TSV | --points TSV [--paths OUT]]\n", argv[0]);
    return 2;
  }

  Mesh mesh;
  std::ifstream in(file);
  // read_OFF straight into the Surface_mesh (no soup repair) keeps the vertices in
  // file order, so the ids printed here are the ids of SurfelKit's OFF reader.
  if (!in || !CGAL::IO::read_OFF(in, mesh) || mesh.number_of_vertices() == 0)
  {
    std::fprintf(stderr, "error: cannot read %s as a polygon mesh\n", file.c_str());
    return 1;
  }
  if (!CGAL::is_triangle_mesh(mesh))
  {
    std::fprintf(stderr, "error: %s is not a pure triangle mesh\n", file.c_str());
    return 1;
  }

  if (!pointsFile.empty())
  {
    std::printf("# mesh\t%s\n# vertices\t%zu\n# faces\t%zu\n", file.c_str(), std::size_t(mesh.number_of_vertices()),
      std::size_t(mesh.number_of_faces()));
    return pointPairs(mesh, pointsFile, pathsFile);
  }
  const std::size_t n = mesh.number_of_vertices();
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  std::printf("# mesh\t%s\n# vertices\t%zu\n# faces\t%zu\n", file.c_str(), n, std::size_t(mesh.number_of_faces()));
  std::printf("source\ttarget\tdistance\n");
  const auto t0 = std::chrono::steady_clock::now();
  int written = 0;
  if (!pairsFile.empty())
  {
    std::ifstream pin(pairsFile);
    std::map<unsigned, std::vector<unsigned>> bySource; // keeps one sequence tree per source
    std::vector<std::pair<unsigned, unsigned>> order;
    std::string line;
    while (std::getline(pin, line))
    {
      std::istringstream l(line);
      unsigned a, b;
      if (line.empty() || line[0] == '#' || !(l >> a >> b))
      {
        continue;
      }
      if (a >= n || b >= n)
      {
        std::fprintf(stderr, "error: pair %u-%u of %s is beyond the %zu vertices\n", a, b, pairsFile.c_str(), n);
        return 1;
      }
      order.emplace_back(a, b);
    }
    std::map<std::pair<unsigned, unsigned>, double> distance;
    for (const auto& p : order)
    {
      bySource[p.first].push_back(p.second);
    }
    for (const auto& [source, targetList] : bySource)
    {
      ShortestPath shortest(mesh);
      shortest.add_source_point(Vertex(static_cast<Mesh::size_type>(source)));
      shortest.build_sequence_tree();
      for (unsigned target : targetList)
      {
        distance[{source, target}] =
          shortest.shortest_distance_to_source_points(Vertex(static_cast<Mesh::size_type>(target))).first;
      }
    }
    for (const auto& p : order)
    {
      const double d = distance[p];
      if (d > 0 && std::isfinite(d))
      {
        std::printf("%u\t%u\t%.17g\n", p.first, p.second, d);
        ++written;
      }
    }
    std::printf("# pairs\t%d\n# seconds\t%.3f\n", written,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return 0;
  }
  for (int s = 0; s < sources; ++s)
  {
    const Vertex source(static_cast<Mesh::size_type>(pick(rng)));
    ShortestPath shortest(mesh);
    shortest.add_source_point(source);
    shortest.build_sequence_tree();
    for (int t = 0; t < targets; ++t)
    {
      const Vertex target(static_cast<Mesh::size_type>(pick(rng)));
      if (target == source)
      {
        continue;
      }
      // A negative distance means no path (target in another component).
      const double d = shortest.shortest_distance_to_source_points(target).first;
      if (!(d > 0) || !std::isfinite(d))
      {
        continue;
      }
      std::printf("%u\t%u\t%.17g\n", unsigned(source), unsigned(target), d);
      ++written;
    }
    std::fprintf(stderr, "ExactMeshGeodesics: %s source %d/%d\n", file.c_str(), s + 1, sources);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("# pairs\t%d\n# seconds\t%.3f\n", written, seconds);
  return 0;
}
