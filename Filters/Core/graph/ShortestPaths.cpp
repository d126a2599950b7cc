// SPDX-License-Identifier: BSD-3-Clause
#include "graph/ShortestPaths.h"

#include "common/Error.h"
#include "common/Parallel.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>
#include <array>
#include <cstring>
#include <cmath>
#include <functional>
#include <string>
#include <system_error>

namespace surfelkit
{
namespace
{
using Index = SurfelGraph::Index;
constexpr double Infinity = std::numeric_limits<double>::infinity();

double euclid(const float* p, const float* q)
{
  const double dx = double(p[0]) - q[0], dy = double(p[1]) - q[1], dz = double(p[2]) - q[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}
} // namespace

void requireVertexId(const SurfelGraph& graph, std::int64_t id, const char* role)
{
  if (id < 0 || static_cast<std::uint64_t>(id) >= graph.vertexCount())
  {
    throw Error(std::string("the ") + role + " id " + std::to_string(id) + " is out of range [0, " +
      std::to_string(graph.vertexCount()) + ").");
  }
}

namespace
{
// Threads of one distance field meet here between the phases of each bucket. A thread
// that fails cancels the barrier, so that the others leave at their next wait instead of
// waiting for it forever.
class SpinBarrier
{
public:
  explicit SpinBarrier(unsigned count)
    : Count(count)
  {
  }
  // False once cancelled: the caller stops.
  bool wait()
  {
    const unsigned generation = Generation.load(std::memory_order_acquire);
    if (Arrived.fetch_add(1, std::memory_order_acq_rel) + 1 == Count)
    {
      Arrived.store(0, std::memory_order_relaxed);
      Generation.fetch_add(1, std::memory_order_acq_rel);
      return !Cancelled.load(std::memory_order_acquire);
    }
    while (Generation.load(std::memory_order_acquire) == generation)
    {
      if (Cancelled.load(std::memory_order_acquire))
      {
        return false;
      }
      std::this_thread::yield();
    }
    return !Cancelled.load(std::memory_order_acquire);
  }
  void cancel() { Cancelled.store(true, std::memory_order_release); }

private:
  const unsigned Count;
  std::atomic<unsigned> Arrived{ 0 };
  std::atomic<unsigned> Generation{ 0 };
  std::atomic<bool> Cancelled{ false };
};

// Delta-stepping with cyclic buckets of width delta. With delta no longer than the
// shortest edge, no relaxation lands in the bucket being processed, so each vertex is
// scanned once and buckets need no ordering inside: pushes and pops are plain vector
// appends, 2-3x faster than a binary heap here. Graphs with very uneven edges get a
// wider delta (at most 4096 buckets); shorter edges then re-enter the current bucket
// and are scanned again until it settles, which keeps the result exact.
//
// Large graphs split each bucket between the threads by vertex blocks: thread t owns
// vertices with (v / 64) % T == t and scans the entries of its vertices, while
// distances are lowered with compare-and-swap. Entries go to one list per (pusher,
// owner, bucket), so no list ever has two writers, and the phases (pick the bucket,
// take the lists, scan) are separated by barriers. The first exception of any thread
// (a list that cannot grow, a thread that cannot start) cancels the barrier and is
// rethrown here once every thread has stopped: one escaping a thread would end the
// process.
template <bool Concurrent>
void deltaStepping(const SurfelGraph& g, const std::vector<Index>& sources, std::atomic<double>* dist, unsigned threads)
{
  struct Entry
  {
    Index Vertex;
    double Distance;
  };
  const double longest = g.longestEdge();
  const double delta = std::max<double>(g.shortestEdge(), longest / 4096.0) * (1.0 - 1e-9);
  const std::size_t bucketCount = delta > 0 ? static_cast<std::size_t>(longest / delta) + 2 : 1;
  auto bucketOf = [&](double d) { return (delta > 0 ? static_cast<std::size_t>(d / delta) : 0) % bucketCount; };
  auto ownerOf = [&](Index v) { return Concurrent ? (v >> 6) % threads : 0u; };
  // lists[(pusher * threads + owner) * bucketCount + bucket]
  std::vector<std::vector<Entry>> lists(std::size_t(threads) * threads * bucketCount);
  auto list = [&](unsigned pusher, unsigned owner, std::size_t bucket) -> std::vector<Entry>& {
    return lists[(std::size_t(pusher) * threads + owner) * bucketCount + bucket];
  };
  std::atomic<std::int64_t> pending{ 0 };
  for (Index s : sources)
  {
    dist[s].store(0.0, std::memory_order_relaxed);
    list(0, ownerOf(s), 0).push_back({ s, 0.0 });
    ++pending;
  }
  SpinBarrier barrier(threads);
  std::size_t current = 0; // bucket index, advanced by thread 0 between barriers
  bool done = false;

  std::exception_ptr failure;
  std::atomic<bool> failed{ false };
  auto fail = [&] {
    if (!failed.exchange(true))
    {
      failure = std::current_exception();
    }
    barrier.cancel();
  };
  auto worker = [&](unsigned me) {
    try
    {
      std::vector<Entry> work;
      for (;;)
      {
        if (!barrier.wait()) // every push of the previous round is in
        {
          return;
        }
        if (me == 0)
        {
          done = pending.load() == 0;
          while (!done)
          {
            bool empty = true;
            for (std::size_t l = 0; l < std::size_t(threads) * threads && empty; ++l)
            {
              empty = lists[l * bucketCount + current].empty();
            }
            if (!empty)
            {
              break;
            }
            current = (current + 1) % bucketCount;
          }
        }
        if (!barrier.wait() || done) // the bucket is chosen
        {
          return;
        }
        work.clear();
        for (unsigned pusher = 0; pusher < threads; ++pusher)
        {
          auto& mine = list(pusher, me, current);
          work.insert(work.end(), mine.begin(), mine.end());
          mine.clear();
        }
        if (Concurrent && !barrier.wait()) // every thread took its entries: pushing may start
        {
          return;
        }
        std::int64_t pushed = 0;
        for (const Entry& e : work)
        {
          if (e.Distance != dist[e.Vertex].load(std::memory_order_relaxed))
          {
            continue; // stale: the vertex was reached more cheaply since
          }
          const float* p = g.internalPoint(e.Vertex);
          for (const Index* w = g.neighborsBegin(e.Vertex); w != g.neighborsEnd(e.Vertex); ++w)
          {
            double known = dist[*w].load(std::memory_order_relaxed);
            if (known <= e.Distance)
            {
              continue; // no edge length can improve it
            }
            const double candidate = e.Distance + euclid(p, g.internalPoint(*w));
            bool lowered = false;
            if (Concurrent)
            {
              while (candidate < known &&
                !(lowered = dist[*w].compare_exchange_weak(known, candidate, std::memory_order_relaxed)))
              {
              }
            }
            else if (candidate < known)
            {
              dist[*w].store(candidate, std::memory_order_relaxed);
              lowered = true;
            }
            if (lowered)
            {
              list(me, ownerOf(*w), bucketOf(candidate)).push_back({ *w, candidate });
              ++pushed;
            }
          }
        }
        pending.fetch_add(pushed - static_cast<std::int64_t>(work.size()));
      }
    }
    catch (...)
    {
      fail();
    }
  };
  std::vector<std::thread> helpers;
  try
  {
    for (unsigned t = 1; t < threads; ++t)
    {
      helpers.emplace_back(worker, t);
    }
  }
  catch (...)
  {
    fail(); // the started helpers leave at their first wait
  }
  worker(0);
  for (auto& h : helpers)
  {
    h.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}
} // namespace

std::vector<double> distanceField(const SurfelGraph& g, const std::vector<Index>& sources, unsigned threads)
{
  if (sources.empty())
  {
    throw Error("no source ids were given.");
  }
  std::vector<Index> internal;
  for (Index s : sources)
  {
    requireVertexId(g, s, "source");
    internal.push_back(g.internalId(s));
  }
  const std::size_t n = g.vertexCount();
  std::unique_ptr<std::atomic<double>[]> dist(new std::atomic<double>[n]);
  for (std::size_t v = 0; v < n; ++v)
  {
    dist[v].store(Infinity, std::memory_order_relaxed);
  }
  // Threads pay off from a few hundred thousand vertices (measured on 2 cores: 20-25 %
  // faster on 1 M vertices).
  if (threads == 0)
  {
    threads = workerCount(n, 200000);
  }
  bool serial = threads <= 1;
  if (!serial)
  {
    try
    {
      deltaStepping<true>(g, internal, dist.get(), threads);
    }
    catch (const std::system_error&)
    {
      serial = true; // a thread could not start: one thread does it all instead
      for (std::size_t v = 0; v < n; ++v)
      {
        dist[v].store(Infinity, std::memory_order_relaxed);
      }
    }
  }
  if (serial)
  {
    deltaStepping<false>(g, internal, dist.get(), 1);
  }
  std::vector<double> byInput(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    byInput[g.inputId(static_cast<Index>(v))] = dist[v].load(std::memory_order_relaxed);
  }
  return byInput;
}

PointToPointSearch::PointToPointSearch(const SurfelGraph& graph)
  : Graph(graph)
{
  for (Side* side : { &Forward, &Backward })
  {
    side->Distance.assign(graph.vertexCount(), Infinity);
    side->Parent.assign(graph.vertexCount(), 0);
    side->Settled.assign(graph.vertexCount(), 0);
  }
}

void PointToPointSearch::reset()
{
  Forward.Heap.clear();
  Backward.Heap.clear();
  for (Index v : Touched)
  {
    Forward.Distance[v] = Backward.Distance[v] = Infinity;
    Forward.Settled[v] = Backward.Settled[v] = 0;
  }
  Touched.clear();
}

GraphPath PointToPointSearch::find(const std::vector<Index>& sourceIds, Index target)
{
  if (sourceIds.empty())
  {
    throw Error("no source ids were given.");
  }
  for (Index s : sourceIds)
  {
    requireVertexId(Graph, s, "source");
  }
  requireVertexId(Graph, target, "target");
  GraphPath path;
  const Index t = Graph.internalId(target);
  std::vector<Index> sources;
  for (Index s : sourceIds)
  {
    if (Graph.componentOfInternal(Graph.internalId(s)) == Graph.componentOfInternal(t))
    {
      sources.push_back(Graph.internalId(s));
    }
  }
  if (sources.empty())
  {
    return path;
  }
  path.Reachable = true;
  if (std::find(sources.begin(), sources.end(), t) != sources.end())
  {
    path.Vertices = { target };
    return path;
  }
  reset();

  // Average potential pi(v) = (|v - t| - h_S(v)) / 2 with h_S the Euclidean distance to
  // the nearest source: keys g_f + pi forward and g_b - pi backward are both consistent,
  // and the searches may stop once the two top keys add up to the best meeting length
  // found. Past a few sources h_S costs more than it saves and is dropped (0 is a
  // consistent bound too).
  const float* pt = Graph.internalPoint(t);
  const bool boundSources = sources.size() <= 8;
  auto potential = [&](Index v) {
    const float* p = Graph.internalPoint(v);
    double hs = 0;
    if (boundSources)
    {
      hs = Infinity;
      for (Index s : sources)
      {
        hs = std::min(hs, euclid(p, Graph.internalPoint(s)));
      }
    }
    return 0.5 * (euclid(p, pt) - hs);
  };

  Side* sides[2] = { &Forward, &Backward };
  const double sign[2] = { 1.0, -1.0 };
  auto push = [](Side& side, double key, Index v) {
    side.Heap.push_back({ key, v });
    std::push_heap(side.Heap.begin(), side.Heap.end(), std::greater<HeapEntry>());
  };
  auto popTop = [](Side& side) {
    std::pop_heap(side.Heap.begin(), side.Heap.end(), std::greater<HeapEntry>());
    side.Heap.pop_back();
  };
  for (Index s : sources)
  {
    Forward.Distance[s] = 0;
    Forward.Parent[s] = s; // a source is its own parent: the path walk stops there
    Touched.push_back(s);
    push(Forward, potential(s), s);
  }
  Backward.Distance[t] = 0;
  Touched.push_back(t);
  push(Backward, -potential(t), t);

  double best = Infinity;
  Index meetFrom = sources[0], meetTo = t; // best path: source ~> meetFrom -> meetTo ~> t
  auto dropStale = [&](Side& side) {
    while (!side.Heap.empty() && side.Settled[side.Heap.front().Vertex])
    {
      popTop(side);
    }
  };
  for (;;)
  {
    dropStale(Forward);
    dropStale(Backward);
    if (Forward.Heap.empty() || Backward.Heap.empty() ||
      Forward.Heap.front().Key + Backward.Heap.front().Key >= best)
    {
      break;
    }
    // Advance the side with the smaller frontier key.
    const int d = Forward.Heap.front().Key <= Backward.Heap.front().Key ? 0 : 1;
    Side& me = *sides[d];
    Side& other = *sides[1 - d];
    const Index v = me.Heap.front().Vertex;
    popTop(me);
    me.Settled[v] = 1;
    ++path.Settled;
    const double gv = me.Distance[v];
    const float* pv = Graph.internalPoint(v);
    for (const Index* w = Graph.neighborsBegin(v); w != Graph.neighborsEnd(v); ++w)
    {
      const double gw = gv + euclid(pv, Graph.internalPoint(*w));
      if (gw < me.Distance[*w])
      {
        if (me.Distance[*w] == Infinity && other.Distance[*w] == Infinity)
        {
          Touched.push_back(*w);
        }
        me.Distance[*w] = gw;
        me.Parent[*w] = v;
        push(me, gw + sign[d] * potential(*w), *w);
      }
      if (other.Distance[*w] < Infinity && gw + other.Distance[*w] < best)
      {
        best = gw + other.Distance[*w];
        meetFrom = d == 0 ? v : *w;
        meetTo = d == 0 ? *w : v;
      }
    }
  }

  // source ~> meetFrom via forward parents, meetTo ~> t via backward parents.
  Chain.clear();
  for (Index v = meetFrom;; v = Forward.Parent[v])
  {
    Chain.push_back(v);
    if (Forward.Parent[v] == v)
    {
      break;
    }
  }
  std::reverse(Chain.begin(), Chain.end());
  for (Index v = meetTo;; v = Backward.Parent[v])
  {
    Chain.push_back(v);
    if (v == t)
    {
      break;
    }
  }
  path.Vertices.reserve(Chain.size());
  for (std::size_t i = 0; i < Chain.size(); ++i)
  {
    path.Vertices.push_back(Graph.inputId(Chain[i]));
    if (i > 0)
    {
      path.Length += Graph.length(Chain[i - 1], Chain[i]);
    }
  }
  return path;
}
} // namespace surfelkit
