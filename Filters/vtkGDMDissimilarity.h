// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGDMDissimilarity
 * @brief   dissimilarity of two shapes by matching their GDM row histograms
 *
 * Thesis section 4.6.3. Each of the M row histograms of one descriptor is compared with
 * each of the other (HistogramDistance: ChiSquare, eq. 4.24, or ScaleSearch, eq. 4.23 over
 * 100 scales); the exact minimum-weight perfect bipartite matching of the two sets (the
 * Hungarian method) pairs them, and the dissimilarity is the sum of the matched distances
 * (eq. 4.25). The order of the reference points does not matter.
 *
 * Inputs `Input` (port 0) and `Source` (port 1): surfel sets or meshes (their
 * descriptors are computed here, with ReferenceCount, BinCount and Seed as in
 * vtkGeodesicDistanceMatrix) or descriptor tables (output 1 of vtkGeodesicDistanceMatrix).
 *
 * With DatabaseDirectory set (a folder of .gdm descriptor files, one per model, e.g.
 * written through vtkGeodesicDistanceMatrix::DescriptorFileName), Input is ranked against
 * every model of the database instead (Source is not used; a surfel input is described
 * with the database's M, B and histogram range). With AllPairs also on, the output is
 * the N x N dissimilarity matrix of the database itself (no input needed), the input of
 * vtkRetrievalScores.
 *
 * Output port 0, a vtkTable: one row with the column `Dissimilarity` (pair mode); the
 * ranked database with the columns `Rank`, `Name`, `Dissimilarity` (database mode); or
 * the column `Name` and one column per model (all pairs). The field array
 * `Dissimilarity` holds the pair's value, or the ranked values.
 * Output port 1, a vtkTable: the matching, M rows with `InputRow`, `SourceRow` (the row
 * histogram of Source matched to that of Input) and `Cost` (pair mode; database mode:
 * the matching with the best-ranked model).
 *
 * @sa vtkGeodesicDistanceMatrix vtkRetrievalScores
 */
#ifndef vtkGDMDissimilarity_h
#define vtkGDMDissimilarity_h

#include "SurfelKitFiltersModule.h"

#include <vtkTableAlgorithm.h>

class SURFELKITFILTERS_EXPORT vtkGDMDissimilarity : public vtkTableAlgorithm
{
public:
  static vtkGDMDissimilarity* New();
  vtkTypeMacro(vtkGDMDissimilarity, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of HistogramDistance.
  enum HistogramDistances
  {
    CHI_SQUARE = 0,  ///< eq. 4.24 (fast, default)
    SCALE_SEARCH = 1 ///< eq. 4.23: L1 of mean-aligned densities, best of 100 scales
  };

  ///@{
  /**
   * CHI_SQUARE (default) or SCALE_SEARCH.
   */
  vtkSetMacro(HistogramDistance, int);
  vtkGetMacro(HistogramDistance, int);
  ///@}

  ///@{
  /**
   * M, B and the sampling seed used to describe surfel or mesh inputs (defaults 256, 16,
   * 0). Descriptor tables and database files carry their own.
   */
  vtkSetMacro(ReferenceCount, int);
  vtkGetMacro(ReferenceCount, int);
  vtkSetMacro(BinCount, int);
  vtkGetMacro(BinCount, int);
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * A folder of .gdm descriptor files: rank Input against it (empty: compare Input with
   * Source).
   */
  vtkSetStringMacro(DatabaseDirectory);
  vtkGetStringMacro(DatabaseDirectory);
  ///@}

  ///@{
  /**
   * With DatabaseDirectory: output the N x N dissimilarity matrix of the database
   * (default off).
   */
  vtkSetMacro(AllPairs, bool);
  vtkGetMacro(AllPairs, bool);
  vtkBooleanMacro(AllPairs, bool);
  ///@}

protected:
  vtkGDMDissimilarity();
  ~vtkGDMDissimilarity() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int HistogramDistance = CHI_SQUARE;
  int ReferenceCount;
  int BinCount;
  int Seed;
  char* DatabaseDirectory = nullptr;
  bool AllPairs = false;

private:
  vtkGDMDissimilarity(const vtkGDMDissimilarity&) = delete;
  void operator=(const vtkGDMDissimilarity&) = delete;
};

#endif
