// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGeodesicDistanceMatrix
 * @brief   bending-invariant shape descriptor: row histograms of the geodesic distance matrix
 *
 * Thesis section 4.6. M reference points are spread evenly over the surface, by farthest
 * point sampling on the eSIG (default) or by geodesic dart throwing with Poisson radius
 * G_min; their M x M geodesic distance matrix (GDM) is normalised by the sum of its
 * entries, and each row becomes a histogram of B bins (bin k of B covers [k, k + 1) *
 * HistogramRange / B mean distances; each histogram sums to 1). Geodesic distances do
 * not change when the shape bends without stretching and the normalisation removes
 * scale, so the descriptor is invariant to rotation, scale and isometric bending.
 * Compare two descriptors with vtkGDMDissimilarity.
 *
 * Input: a surfel set (points with `Normals` and `Radius` point arrays) or a triangle
 * mesh (polygons, no `Normals`/`Radius`), which is surfelized first with the defaults of
 * vtkSurfelizeMesh (use that filter upstream to choose its options). Inputs larger than
 * GraphSurfelLimit are thinned on a voxel grid before the eSIG is built.
 *
 * Output port 0: the reference points (vertex cells) with point arrays `SurfelId`
 * (input point id; -1 for a mesh input, whose surfels are made here) and `SamplingOrder`.
 * Output port 1: the descriptor, a vtkTable of M rows (one per reference point) and B
 * float columns `Bin0` .. `Bin<B-1>`, with the field arrays `ReferenceCount`,
 * `BinCount` and `HistogramRange`.
 * Output port 2: the normalised M x M GDM as a vtkImageData (point array `GDM`), to look
 * at as in thesis figure 4.18.
 *
 * When DescriptorFileName is set, the descriptor is also written there (atomically), in
 * the file format the descriptor databases of vtkGDMDissimilarity read.
 *
 * @sa vtkGDMDissimilarity vtkRetrievalScores vtkSurfelGraph vtkGDMDescriptorBridge
 */
#ifndef vtkGeodesicDistanceMatrix_h
#define vtkGeodesicDistanceMatrix_h

#include "SurfelKitFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>


class SURFELKITFILTERS_EXPORT vtkGeodesicDistanceMatrix : public vtkPolyDataAlgorithm
{
public:
  static vtkGeodesicDistanceMatrix* New();
  vtkTypeMacro(vtkGeodesicDistanceMatrix, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of Sampling.
  enum Samplings
  {
    FARTHEST_POINT = 0, ///< farthest point sampling (thesis' choice)
    DART_THROWING = 1   ///< geodesic dart throwing with Poisson radius G_min
  };

  ///@{
  /**
   * M: the number of reference points (thesis: 256; 1000 for high precision).
   */
  vtkSetMacro(ReferenceCount, int);
  vtkGetMacro(ReferenceCount, int);
  ///@}

  ///@{
  /**
   * B: bins per row histogram (thesis: 16; 64 with M = 1000).
   */
  vtkSetMacro(BinCount, int);
  vtkGetMacro(BinCount, int);
  ///@}

  ///@{
  /**
   * Seed of the random start of the sampling (results are reproducible for a seed).
   */
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * FARTHEST_POINT (default) or DART_THROWING.
   */
  vtkSetMacro(Sampling, int);
  vtkGetMacro(Sampling, int);
  ///@}

  ///@{
  /**
   * G_min of dart throwing, in model units; 0 (default) estimates it from the geodesic
   * diameter and M. It shrinks by 10 % per pass until M points fit.
   */
  vtkSetMacro(PoissonRadius, double);
  vtkGetMacro(PoissonRadius, double);
  ///@}

  ///@{
  /**
   * The histogram bins span [0, HistogramRange] times the mean geodesic distance
   * (default 3); larger distances go to the last bin.
   */
  vtkSetMacro(HistogramRange, double);
  vtkGetMacro(HistogramRange, double);
  ///@}

  ///@{
  /**
   * Larger inputs are thinned on a voxel grid to about this many surfels before the
   * eSIG is built (default 20000; 0 = never).
   */
  vtkSetMacro(GraphSurfelLimit, int);
  vtkGetMacro(GraphSurfelLimit, int);
  ///@}

  ///@{
  /**
   * k of the eSIG, 1 to 64 (default 4).
   */
  vtkSetMacro(NeighborCount, int);
  vtkGetMacro(NeighborCount, int);
  ///@}

  ///@{
  /**
   * Use only the largest connected component of the eSIG (default off: a disconnected
   * input is an error, since distances between components are undefined).
   */
  vtkSetMacro(LargestComponentOnly, bool);
  vtkGetMacro(LargestComponentOnly, bool);
  vtkBooleanMacro(LargestComponentOnly, bool);
  ///@}

  ///@{
  /**
   * When set, the descriptor is also written to this file (atomically).
   */
  vtkSetStringMacro(DescriptorFileName);
  vtkGetStringMacro(DescriptorFileName);
  ///@}


protected:
  vtkGeodesicDistanceMatrix();
  ~vtkGeodesicDistanceMatrix() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // Defaults are those of surfelkit::GdmOptions (the constructor copies them).
  int ReferenceCount;
  int BinCount;
  int Seed;
  int Sampling;
  double PoissonRadius;
  double HistogramRange;
  int GraphSurfelLimit;
  int NeighborCount;
  bool LargestComponentOnly;
  char* DescriptorFileName = nullptr;
  // After a failed run every port is out of date, and one update asks for the data
  // again (measured: the error came twice per UpdatePipeline, up to 8 times with the
  // three outputs shown). The time of the inputs and properties of the last failure, so
  // that it is reported once.
  vtkMTimeType FailedAt = 0;

private:
  vtkGeodesicDistanceMatrix(const vtkGeodesicDistanceMatrix&) = delete;
  void operator=(const vtkGeodesicDistanceMatrix&) = delete;
};

#endif
