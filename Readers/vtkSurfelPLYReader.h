// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfelPLYReader
 * @brief   read a surfel or mesh PLY file as a SurfelKit surfel set
 *
 * Reads ascii and binary (little and big endian) PLY. The vertex properties x y z
 * become the points, nx ny nz the `Normals` array, radius the `Radius` array and
 * red green blue the `RGB` array; other properties and elements are skipped. A face
 * element (vertex_indices) becomes polygons, otherwise every point gets a vertex cell.
 * A truncated or corrupt file fails with one error naming the line (ascii) or the
 * byte offset (binary) where the problem is.
 *
 * The output follows the SurfelKit surfel-set convention (see vtkSurfelKitConversion).
 */
#ifndef vtkSurfelPLYReader_h
#define vtkSurfelPLYReader_h

#include "SurfelKitReadersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class SURFELKITREADERS_EXPORT vtkSurfelPLYReader : public vtkPolyDataAlgorithm
{
public:
  static vtkSurfelPLYReader* New();
  vtkTypeMacro(vtkSurfelPLYReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The PLY file to read. Required.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * 1 when the file starts like a PLY file, else 0. Looks at the first bytes only.
   */
  static int CanReadFile(const char* fileName);

protected:
  vtkSurfelPLYReader();
  ~vtkSurfelPLYReader() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;

private:
  vtkSurfelPLYReader(const vtkSurfelPLYReader&) = delete;
  void operator=(const vtkSurfelPLYReader&) = delete;
};

#endif
