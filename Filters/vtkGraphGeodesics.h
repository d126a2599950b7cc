// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGraphGeodesics
 * @brief   fast geodesic distances and paths on the eSIG of a surfel set
 *
 * Computes graph geodesics (thesis section 2.3.2): the length of the shortest path on
 * the extended sphere-of-influence graph from the nearest of the SourceIds to every
 * surfel, as the point array `GeodesicDistance` (float). Surfels that no source reaches
 * get NaN there and 0 in the point array `Reachable`; a warning says how many.
 *
 * With a TargetId, output port 1 holds the shortest path from the nearest source to
 * the target as one polyline through the surfel centres, with the field array `Length`
 * and the point array `SurfelId`. The path comes from a bidirectional A* search, which
 * explores a small neighbourhood of the straight segment instead of the whole surface;
 * switch ComputeDistanceField off to get only the path.
 *
 * The graph: when the input has line cells (the output of vtkSurfelGraph), they are the
 * graph; otherwise the eSIG is built with the thesis defaults (put a vtkSurfelGraph
 * before this filter to tune it). The graph is kept between updates that change only
 * the source or target ids.
 *
 * @sa vtkSurfelGraph
 */
#ifndef vtkGraphGeodesics_h
#define vtkGraphGeodesics_h

#include "SurfelKitFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>
#include <vector>

namespace surfelkit
{
class PointToPointSearch;
class SurfelGraph;
}

class SURFELKITFILTERS_EXPORT vtkGraphGeodesics : public vtkPolyDataAlgorithm
{
public:
  static vtkGraphGeodesics* New();
  vtkTypeMacro(vtkGraphGeodesics, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The source surfel ids (point ids of the input); distances are to the nearest one.
   */
  void AddSourceId(vtkIdType id);
  void RemoveAllSourceIds();
  void SetSourceId(vtkIdType id);
  int GetNumberOfSourceIds() const { return static_cast<int>(this->SourceIds.size()); }
  vtkIdType GetSourceId(int i) const { return this->SourceIds.at(i); }
  ///@}

  ///@{
  /**
   * Surfel id the shortest path leads to; -1 (default) for no path. Other ids out of
   * range are an error.
   */
  vtkSetMacro(TargetId, vtkIdType);
  vtkGetMacro(TargetId, vtkIdType);
  ///@}

  ///@{
  /**
   * Compute `GeodesicDistance` for every surfel (default on). Off: only the path.
   */
  vtkSetMacro(ComputeDistanceField, bool);
  vtkGetMacro(ComputeDistanceField, bool);
  vtkBooleanMacro(ComputeDistanceField, bool);
  ///@}

protected:
  vtkGraphGeodesics();
  ~vtkGraphGeodesics() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<vtkIdType> SourceIds;
  vtkIdType TargetId = -1;
  bool ComputeDistanceField = true;

private:
  vtkGraphGeodesics(const vtkGraphGeodesics&) = delete;
  void operator=(const vtkGraphGeodesics&) = delete;

  // Kept while the input is unchanged: new source or target ids reuse them.
  std::unique_ptr<surfelkit::SurfelGraph> Graph;
  std::unique_ptr<surfelkit::PointToPointSearch> Search;
  vtkMTimeType GraphInputTime = 0;
  const void* GraphInput = nullptr;
};

#endif
