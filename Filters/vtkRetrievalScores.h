// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRetrievalScores
 * @brief   retrieval effectiveness of a distance matrix against a classification
 *
 * Thesis section 4.1.2 with the Princeton Shape Benchmark's conventions, for any shape
 * descriptor: each model is a query against all others (itself excluded); queries of
 * classes with fewer than MinOtherMembers other models are skipped; scores are averaged
 * over queries (micro-average). Scores: nearest neighbour (NN), first tier (= R-precision),
 * second tier (the thesis' BEP), E-measure (first 32), DCG, and P50 / P100, the mean
 * interpolated precision over recall 1/G .. 50 % and 1/G .. 100 % (G = RecallSteps).
 *
 * Input: a vtkTable distance matrix, N rows and N numeric columns (e.g. the all-pairs
 * output of vtkGDMDissimilarity), optionally with a string column `Name` naming the
 * models. ClassificationFile: a Princeton .cla file; models are found by name (without a
 * `Name` column: in the file's order). Unclassified models are no query and never
 * relevant; a warning names them.
 *
 * Output port 0: one row per evaluated query: `Name`, `Class`, `NearestNeighbor`,
 * `FirstTier`, `SecondTier`, `EMeasure`, `DCG`, `P50`, `P100`; the micro-averages as
 * field arrays of the same names (and `QueryCount`).
 * Output port 1: the averaged interpolated precision-recall curve (`Recall`, `Precision`).
 * Output port 2: the distance-matrix image (thesis fig. 4.22), N x N unsigned char grey
 * levels (`Distance`, 0 black .. largest distance white), models grouped by class; the
 * field array `Name` lists the models in image order (row 0 = the image's bottom row,
 * as VTK images go up).
 *
 * @sa vtkGDMDissimilarity
 */
#ifndef vtkRetrievalScores_h
#define vtkRetrievalScores_h

#include "SurfelKitFiltersModule.h"

#include <vtkTableAlgorithm.h>

class SURFELKITFILTERS_EXPORT vtkRetrievalScores : public vtkTableAlgorithm
{
public:
  static vtkRetrievalScores* New();
  vtkTypeMacro(vtkRetrievalScores, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The Princeton Shape Benchmark .cla classification of the models.
   */
  vtkSetStringMacro(ClassificationFile);
  vtkGetStringMacro(ClassificationFile);
  ///@}

  ///@{
  /**
   * G: recall levels 1/G, 2/G, ..., 1 of the precision-recall curve (default 20).
   */
  vtkSetMacro(RecallSteps, int);
  vtkGetMacro(RecallSteps, int);
  ///@}

  ///@{
  /**
   * Queries of classes with fewer other models are skipped (default 2).
   */
  vtkSetMacro(MinOtherMembers, int);
  vtkGetMacro(MinOtherMembers, int);
  ///@}

protected:
  vtkRetrievalScores();
  ~vtkRetrievalScores() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* ClassificationFile = nullptr;
  int RecallSteps;
  int MinOtherMembers;

private:
  vtkRetrievalScores(const vtkRetrievalScores&) = delete;
  void operator=(const vtkRetrievalScores&) = delete;
};

#endif
