// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfelPWNReader
 * @brief   read an .xyz or .pwn point list (points with optional normals)
 *
 * Reads one point per line, "x y z" or "x y z nx ny nz", with '#' comments and an
 * optional point count on the first line (as in CGAL's points_3 data). Normals go to
 * the `Normals` array; every point gets a vertex cell. Errors name the offending line.
 *
 * The output follows the SurfelKit surfel-set convention (see vtkSurfelKitConversion).
 *
 * @sa vtkSurfelFileReader
 */
#ifndef vtkSurfelPWNReader_h
#define vtkSurfelPWNReader_h

#include "SurfelKitReadersModule.h" // For export macro
#include "vtkSurfelFileReader.h"

class SURFELKITREADERS_EXPORT vtkSurfelPWNReader : public vtkSurfelFileReader
{
public:
  static vtkSurfelPWNReader* New();
  vtkTypeMacro(vtkSurfelPWNReader, vtkSurfelFileReader);

  /**
   * 1 when the file starts like an XYZ/PWN file, else 0. Looks at the first bytes only.
   */
  static int CanReadFile(const char* fileName);

protected:
  vtkSurfelPWNReader() = default;
  ~vtkSurfelPWNReader() override = default;

#ifndef __VTK_WRAP__
  void ReadSurfels(const char* fileName, surfelkit::SurfelSet& out) override;
#endif

private:
  vtkSurfelPWNReader(const vtkSurfelPWNReader&) = delete;
  void operator=(const vtkSurfelPWNReader&) = delete;
};

#endif
