// SPDX-License-Identifier: BSD-3-Clause
// Bending-invariant retrieval benchmark (issue 6, thesis 4.6.4): the GDM descriptor on the
// generated collection of bent shapes (6 classes x 4 poses, like the thesis' 24 models),
// plus rigid distractor classes from real meshes when a mesh folder is given.
//
//   BenchRetrieval [--meshes DIR] [--quick] [--bar-only] [--surfels N] [--images PREFIX]
//   BenchRetrieval --write-collection DIR [--meshes DIR] [--surfels N] [--poses K]
//
// Prints one JSON object: NN, RP (first tier), BEP (second tier), E, DCG, P50, P100 of
// GDM with ChiSquare and ScaleSearch at M = 256 / B = 16 and M = 1000 / B = 64, the
// descriptor time per model, the matching time per pair, the time of all queries over
// the collection, and the timing rows of the bar: the descriptor of a 100 K
// surfel model, one pair, one query against 1,000 stored descriptors. The distance-
// matrix images (classes grouped, thesis fig. 4.22) go to PREFIX-<config>.pgm.
// DIR for meshes: CGAL's data/meshes (scripts/fetch-cgal-data.sh). --write-collection
// writes the collection as surfel PLY files and classes.cla instead (for the Python
// collection workflow) and prints what it wrote. --quick: 2,000-surfel models, M = 256
// only, a 100-descriptor query. --bar-only: only the M = 256 descriptors and the timing
// rows. Timings are wall clock on this machine (2 cores); the descriptor rows also give
// the process' CPU time, which other load on the machine does not inflate.
#include "retrieval/BentShapes.h"
#include "retrieval/Classification.h"
#include "retrieval/DescriptorDatabase.h"
#include "retrieval/GdmDissimilarity.h"
#include "retrieval/GeodesicDistanceMatrix.h"
#include "retrieval/RetrievalScores.h"
#include "io/PlyIO.h"

#include "BenchTiming.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

using namespace surfelkit;
using benchtiming::median;
using benchtiming::seconds;

namespace
{
// CPU time of the whole process (all threads), in seconds.
double cpuSeconds()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

const char* distanceName(HistogramDistance d)
{
  return d == HistogramDistance::ChiSquare ? "ChiSquare" : "ScaleSearch";
}

std::string scoresJson(const RetrievalScores& s)
{
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
    "\"NN\": %.4f, \"RP\": %.4f, \"BEP\": %.4f, \"E\": %.4f, \"DCG\": %.4f, \"P50\": %.4f, \"P100\": %.4f, "
    "\"queries\": %zu",
    s.NearestNeighbor, s.FirstTier, s.SecondTier, s.EMeasure, s.DCG, s.P50, s.P100, s.Queries.size());
  return buffer;
}

// Scores of one descriptor set with one histogram distance on a collection (or a part).
std::string evaluate(const DescriptorDatabase& db, const std::vector<int>& classes, HistogramDistance distance,
  const std::string& label, const std::string& imagePrefix)
{
  std::vector<double> matrix;
  const double wall = seconds([&] { matrix = databaseDistanceMatrix(db, distance); });
  const std::size_t n = db.Names.size(), pairs = n * (n - 1) / 2;
  const RetrievalScores s = evaluateRetrieval(matrix, classes);
  // Bent shapes alone (the thesis' collection): the first classes, before the meshes.
  std::size_t bent = 0;
  while (bent < n && classes[bent] < BentShapeClassCount)
  {
    ++bent;
  }
  std::string bentOnly;
  if (bent < n)
  {
    std::vector<double> sub(bent * bent);
    for (std::size_t i = 0; i < bent; ++i)
    {
      for (std::size_t j = 0; j < bent; ++j)
      {
        sub[i * bent + j] = matrix[i * n + j];
      }
    }
    bentOnly = ", \"bent_shapes_only\": {" +
      scoresJson(evaluateRetrieval(sub, std::vector<int>(classes.begin(), classes.begin() + bent))) + "}";
  }
  std::string image;
  if (!imagePrefix.empty())
  {
    image = imagePrefix + "-" + label + ".pgm";
    writePgm(image, distanceMatrixImage(matrix, classes));
  }
  // The pairs run on all threads: the wall time per pair is throughput, not the latency
  // of one match (one_pair_M256_B16_ms below).
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
    "\"all_pairs_s\": %.3f, \"pairs\": %zu, \"all_pairs_wall_ms_per_pair\": %.3f, \"image\": \"%s\"", wall, pairs,
    1e3 * wall / double(pairs), image.c_str());
  return "{\"config\": \"" + label + "\", \"distance\": \"" + distanceName(distance) + "\", " + scoresJson(s) +
    bentOnly + ", " + buffer + "}";
}
} // namespace

int main(int argc, char* argv[])
{
  CollectionOptions collection;
  bool quick = false, barOnly = false;
  std::string imagePrefix, writeTo;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--meshes" && i + 1 < argc)
    {
      collection.MeshFolder = argv[++i];
    }
    else if (a == "--quick")
    {
      quick = true;
    }
    else if (a == "--bar-only")
    {
      barOnly = true;
    }
    else if (a == "--surfels" && i + 1 < argc)
    {
      collection.SurfelCount = std::stoul(argv[++i]);
    }
    else if (a == "--poses" && i + 1 < argc)
    {
      collection.PosesPerClass = std::stoi(argv[++i]);
    }
    else if (a == "--images" && i + 1 < argc)
    {
      imagePrefix = argv[++i];
    }
    else if (a == "--write-collection" && i + 1 < argc)
    {
      writeTo = argv[++i];
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--meshes DIR] [--quick] [--surfels N] [--poses K] [--images PREFIX] [--write-collection DIR]\n",
        argv[0]);
      return 2;
    }
  }
  if (quick)
  {
    collection.SurfelCount = std::min<std::size_t>(collection.SurfelCount, 2000);
  }
  try
  {
    Collection c;
    const double generate = seconds([&] { c = makeRetrievalCollection(collection); });
    if (!writeTo.empty())
    {
      std::filesystem::create_directories(writeTo);
      for (const CollectionModel& m : c.Models)
      {
        writePly(writeTo + "/" + m.Name + ".ply", m.Surfels);
      }
      writeCla(writeTo + "/classes.cla", c.Classes);
      std::printf("{\"wrote\": %zu, \"folder\": \"%s\", \"classification\": \"%s/classes.cla\"}\n", c.Models.size(),
        writeTo.c_str(), writeTo.c_str());
      return 0;
    }
    std::size_t surfels = 0;
    for (const CollectionModel& m : c.Models)
    {
      surfels += m.Surfels.size();
    }

    struct Config
    {
      std::string Label;
      int M, B;
    };
    std::vector<Config> configs = { { "M256_B16", 256, 16 } };
    if (!quick && !barOnly)
    {
      configs.push_back({ "M1000_B64", 1000, 64 });
    }
    std::vector<std::string> results, descriptorTimes;
    DescriptorDatabase db256;
    for (const Config& config : configs)
    {
      GdmOptions o;
      o.ReferenceCount = config.M;
      o.BinCount = config.B;
      // The CGAL cow's resamplings keep a stray surfel apart from the body; the bent
      // shapes are connected, so this only affects real meshes.
      o.LargestComponentOnly = true;
      DescriptorDatabase db;
      std::vector<double> perModel;
      for (const CollectionModel& m : c.Models)
      {
        perModel.push_back(seconds([&] {
          db.Descriptors.push_back(computeGeodesicDistanceMatrix(m.Surfels.view(), o).Descriptor);
        }));
        db.Names.push_back(m.Name);
      }
      char buffer[256];
      std::snprintf(buffer, sizeof buffer, "{\"config\": \"%s\", \"median_s\": %.3f, \"max_s\": %.3f}",
        config.Label.c_str(), median(perModel), *std::max_element(perModel.begin(), perModel.end()));
      descriptorTimes.push_back(buffer);
      if (barOnly)
      {
        db256 = db;
        continue;
      }
      results.push_back(evaluate(db, c.Classes.ClassOfModel, HistogramDistance::ChiSquare, config.Label + "_ChiSquare", imagePrefix));
      if (config.M <= 256)
      {
        results.push_back(
          evaluate(db, c.Classes.ClassOfModel, HistogramDistance::ScaleSearch, config.Label + "_ScaleSearch", imagePrefix));
        db256 = db;
      }
      else
      {
        // 100 scales x 2B samples per histogram pair: about 6 s per pair at M = 1000, too
        // slow for all pairs here; one pair is timed instead.
        const double once = seconds([&] { matchGdmDescriptors(db.Descriptors[0], db.Descriptors[1], HistogramDistance::ScaleSearch); });
        std::snprintf(buffer, sizeof buffer,
          "{\"config\": \"%s_ScaleSearch\", \"skipped\": \"all pairs too slow\", \"one_pair_s\": %.2f}",
          config.Label.c_str(), once);
        results.push_back(buffer);
      }
    }

    // The bar's timing rows.
    BentShapeOptions big;
    big.SurfelCount = quick ? 20000 : 100000;
    const SurfelSet large = makeBentShape(BentShapeClass::Humanoid, big);
    GdmOptions o256;
    std::vector<double> descriptorRuns, descriptorCpu;
    GdmDescriptor query;
    std::size_t graphSurfels = 0, fullGraphSurfels = 0;
    for (int r = 0; r < 3; ++r)
    {
      const double cpu0 = cpuSeconds();
      descriptorRuns.push_back(seconds([&] {
        GdmResult d = computeGeodesicDistanceMatrix(large.view(), o256);
        query = std::move(d.Descriptor);
        graphSurfels = d.SurfelsUsed;
      }));
      descriptorCpu.push_back(cpuSeconds() - cpu0);
    }
    GdmOptions fullGraph = o256;
    fullGraph.GraphSurfelLimit = 0;
    const double fullGraphRun =
      seconds([&] { fullGraphSurfels = computeGeodesicDistanceMatrix(large.view(), fullGraph).SurfelsUsed; });

    std::vector<double> pairChi, pairScale;
    for (int r = 0; r < 21; ++r)
    {
      const GdmDescriptor& a = db256.Descriptors[r % db256.Descriptors.size()];
      const GdmDescriptor& b = db256.Descriptors[(r * 7 + 3) % db256.Descriptors.size()];
      pairChi.push_back(seconds([&] { matchGdmDescriptors(a, b, HistogramDistance::ChiSquare); }));
      if (r < 5)
      {
        pairScale.push_back(seconds([&] { matchGdmDescriptors(a, b, HistogramDistance::ScaleSearch); }));
      }
    }

    // 1,000 stored descriptors, written as a database folder and queried with the large
    // model: the collection's, repeated (stored_distinct in the JSON), so the ranking
    // matches the same cost matrices many times over.
    const std::size_t stored = quick ? 100 : 1000;
    const std::string folder =
      (std::filesystem::temp_directory_path() / ("surfelkit-bench-db-" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(folder);
    for (std::size_t k = 0; k < stored; ++k)
    {
      char name[64];
      std::snprintf(name, sizeof name, "/model%04zu.gdm", k);
      writeGdmDescriptor(folder + name, db256.Descriptors[k % db256.Descriptors.size()]);
    }
    DescriptorDatabase thousand;
    const double load = seconds([&] { thousand = loadDescriptorDatabase(folder); });
    const double rank = seconds([&] { rankDatabase(query, thousand, HistogramDistance::ChiSquare); });
    std::filesystem::remove_all(folder);

    // Every model of the collection as a query against the collection (ranking only).
    const double allQueries = seconds([&] {
      for (const GdmDescriptor& q : db256.Descriptors)
      {
        rankDatabase(q, db256, HistogramDistance::ChiSquare);
      }
    });

    std::printf("{\n  \"benchmark\": \"retrieval\",\n  \"threads\": %u,\n  \"quick\": %s,\n",
      std::thread::hardware_concurrency(), quick ? "true" : "false");
    std::printf("  \"collection\": {\"models\": %zu, \"classes\": %zu, \"bent_classes\": %d, \"poses_per_class\": %d, "
                "\"mesh_classes\": %zu, \"mean_surfels\": %zu, \"generate_s\": %.2f},\n",
      c.Models.size(), c.Classes.ClassNames.size(), BentShapeClassCount, collection.PosesPerClass,
      c.Classes.ClassNames.size() - BentShapeClassCount, surfels / c.Models.size(), generate);
    std::printf("  \"thesis\": {\"RP_bent_24_models\": 0.972},\n  \"scores\": [\n");
    for (std::size_t k = 0; k < results.size(); ++k)
    {
      std::printf("    %s%s\n", results[k].c_str(), k + 1 < results.size() ? "," : "");
    }
    std::printf("  ],\n  \"descriptor_time_per_model\": [\n");
    for (std::size_t k = 0; k < descriptorTimes.size(); ++k)
    {
      std::printf("    %s%s\n", descriptorTimes[k].c_str(), k + 1 < descriptorTimes.size() ? "," : "");
    }
    std::printf("  ],\n  \"bar\": {\n");
    // The default thins the graph (GraphSurfelLimit): the median is for that graph, the
    // one full-graph run for every surfel.
    std::printf("    \"descriptor_M256_large_model\": {\"surfels\": %zu, \"graph_surfels\": %zu, \"median_s\": %.3f, "
                "\"median_cpu_s\": %.3f, \"full_graph_surfels\": %zu, \"full_graph_s\": %.3f},\n",
      large.size(), graphSurfels, median(descriptorRuns), median(descriptorCpu), fullGraphSurfels, fullGraphRun);
    std::printf("    \"one_pair_M256_B16_ms\": {\"ChiSquare\": %.3f, \"ScaleSearch\": %.3f},\n", 1e3 * median(pairChi),
      1e3 * median(pairScale));
    std::printf("    \"query_against_stored\": {\"stored\": %zu, \"stored_distinct\": %zu, \"load_s\": %.3f, "
                "\"rank_s\": %.3f, \"describe_query_s\": %.3f, \"total_s\": %.3f},\n",
      stored, std::min(stored, db256.Descriptors.size()), load, rank, median(descriptorRuns),
      load + rank + median(descriptorRuns));
    std::printf("    \"all_queries_over_collection_s\": %.3f\n  }\n}\n", allQueries);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "BenchRetrieval: %s\n", e.what());
    return 1;
  }
  return 0;
}
