// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The project's one kd-tree: nanoflann over a borrowed xyz float array.
#include <nanoflann.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <cstdint>
#include <memory>

namespace surfelkit
{
class KdTree
{
public:
  // points: 3 * count floats, must outlive the tree.
  KdTree(const float* points, std::size_t count, std::size_t leafSize = 12)
    : Cloud{ points, count }
    , Index(std::make_unique<IndexType>(3, Cloud, nanoflann::KDTreeSingleIndexAdaptorParams(leafSize)))
  {
    Index->buildIndex();
  }

  // The index refers to Cloud, a member: a moved or copied tree would refer to the old one.
  KdTree(const KdTree&) = delete;
  KdTree& operator=(const KdTree&) = delete;

  std::size_t size() const { return Cloud.Count; }
  const float* point(std::size_t i) const { return Cloud.Points + 3 * i; }

  // The k nearest points to query (the query itself included when it is in the set),
  // sorted by distance. Returns how many were found (< k only if the set is smaller).
  std::size_t knn(const float* query, std::size_t k, std::uint32_t* indices, float* squaredDistances) const
  {
    return Index->knnSearch(query, k, indices, squaredDistances);
  }

  // Calls visit(index, squaredDistance) for every point within radius of query (the
  // boundary included); no allocation, in tree order.
  template <class Visit>
  void forEachWithin(const float* query, float radius, Visit&& visit) const
  {
    Callback<Visit> cb(radius * radius, visit);
    Index->findNeighbors(cb, query, nanoflann::SearchParams(32, 0.f, false));
  }

private:
  struct CloudAdaptor
  {
    const float* Points;
    std::size_t Count;
    std::size_t kdtree_get_point_count() const { return Count; }
    float kdtree_get_pt(std::size_t i, std::size_t d) const { return Points[3 * i + d]; }
    template <class BBox>
    bool kdtree_get_bbox(BBox&) const { return false; }
  };
  using IndexType = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>,
    CloudAdaptor, 3, std::uint32_t>;

  template <class Visit>
  struct Callback
  {
    Callback(float radius2, Visit& fn)
      : Radius2(radius2)
      , Worst(std::nextafter(radius2, std::numeric_limits<float>::infinity()))
      , Fn(fn)
    {
    }
    float Radius2;
    // nanoflann keeps points strictly closer than this; one ulp more makes the ball
    // closed. Kept: nanoflann asks at every node it visits.
    float Worst;
    Visit& Fn;
    std::size_t Found = 0;
    std::size_t size() const { return Found; }
    bool full() const { return true; }
    float worstDist() const { return Worst; }
    bool addPoint(float d2, std::uint32_t index)
    {
      if (d2 <= Radius2)
      {
        ++Found;
        Fn(index, d2);
      }
      return true;
    }
  };

  CloudAdaptor Cloud;
  std::unique_ptr<IndexType> Index;
};
} // namespace surfelkit
