// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfelOFFReader
 * @brief   read an OFF mesh or point set (OFF, COFF, NOFF, CNOFF, 4OFF)
 *
 * Reads Geomview's Object File Format as used by CGAL's sample data. Vertices become
 * the points, NOFF normals the `Normals` array and COFF colours the `RGB` array; faces
 * (at least 3 vertices each) become polygons. A file without faces is a point set and
 * every point gets a vertex cell. Errors name the offending line.
 *
 * The output follows the SurfelKit surfel-set convention (see vtkSurfelKitConversion).
 *
 * @sa vtkSurfelFileReader
 */
#ifndef vtkSurfelOFFReader_h
#define vtkSurfelOFFReader_h

#include "SurfelKitReadersModule.h" // For export macro
#include "vtkSurfelFileReader.h"

class SURFELKITREADERS_EXPORT vtkSurfelOFFReader : public vtkSurfelFileReader
{
public:
  static vtkSurfelOFFReader* New();
  vtkTypeMacro(vtkSurfelOFFReader, vtkSurfelFileReader);

  /**
   * 1 when the file starts like an OFF file, else 0. Looks at the first bytes only.
   */
  static int CanReadFile(const char* fileName);

protected:
  vtkSurfelOFFReader() = default;
  ~vtkSurfelOFFReader() override = default;

#ifndef __VTK_WRAP__
  void ReadSurfels(const char* fileName, surfelkit::SurfelSet& out) override;
#endif

private:
  vtkSurfelOFFReader(const vtkSurfelOFFReader&) = delete;
  void operator=(const vtkSurfelOFFReader&) = delete;
};

#endif
