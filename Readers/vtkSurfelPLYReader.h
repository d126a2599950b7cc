// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfelPLYReader
 * @brief   read a surfel or mesh PLY file as a SurfelKit surfel set
 *
 * Reads ascii and binary (little and big endian) PLY. The vertex properties x y z
 * become the points, nx ny nz the `Normals` array, radius the `Radius` array and
 * red green blue the `RGB` array; other properties and elements are skipped. A face
 * element (vertex_indices) becomes polygons, otherwise every point gets a vertex cell.
 * The `obj_info surfelkit-field NAME VALUE` lines of vtkSurfelPLYWriter become field
 * arrays (double, one value).
 * A truncated or corrupt file fails with one error naming the line (ascii) or the
 * byte offset (binary) where the problem is.
 *
 * The output follows the SurfelKit surfel-set convention (see vtkSurfelKitConversion).
 *
 * @sa vtkSurfelFileReader
 */
#ifndef vtkSurfelPLYReader_h
#define vtkSurfelPLYReader_h

#include "SurfelKitReadersModule.h" // For export macro
#include "vtkSurfelFileReader.h"

class SURFELKITREADERS_EXPORT vtkSurfelPLYReader : public vtkSurfelFileReader
{
public:
  static vtkSurfelPLYReader* New();
  vtkTypeMacro(vtkSurfelPLYReader, vtkSurfelFileReader);

  /**
   * 1 when the file starts like a PLY file, else 0. Looks at the first bytes only.
   */
  static int CanReadFile(const char* fileName);

protected:
  vtkSurfelPLYReader() = default;
  ~vtkSurfelPLYReader() override = default;

#ifndef __VTK_WRAP__
  void ReadSurfels(const char* fileName, surfelkit::SurfelSet& out) override;
#endif

private:
  vtkSurfelPLYReader(const vtkSurfelPLYReader&) = delete;
  void operator=(const vtkSurfelPLYReader&) = delete;
};

#endif
