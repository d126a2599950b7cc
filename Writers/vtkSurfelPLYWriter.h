// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfelPLYWriter
 * @brief   write a SurfelKit surfel set (or mesh) as a surfel PLY file
 *
 * Writes the points as x y z, the `Normals` array as nx ny nz, the `Radius` array as
 * radius and the `RGB` array (or 3-component scalars) as red green blue, all float32
 * except the uchar colours, for whichever of these arrays the input has; polygons go
 * into a face element; field arrays of one value each (e.g. Surfelize Mesh's record of
 * its mesh) go into the header as `obj_info surfelkit-field NAME VALUE` lines. The file
 * is written under a temporary name and renamed when
 * complete, so a failed write never leaves a partial file and never damages an
 * existing one. vtkSurfelPLYReader reads the result back exactly.
 *
 * FileType follows vtkPLYWriter: VTK_ASCII (1) or VTK_BINARY (2, the default, little
 * endian).
 *
 * On failure GetErrorCode() tells why: vtkErrorCode::CannotOpenFileError for a file that
 * cannot be created, written or put in place, OutOfDiskSpaceError when the disk, the
 * quota or the file size limit runs out, UserError for input the file cannot hold.
 */
#ifndef vtkSurfelPLYWriter_h
#define vtkSurfelPLYWriter_h

#include "SurfelKitWritersModule.h" // For export macro
#include "vtkWriter.h"

class vtkPolyData;

class SURFELKITWRITERS_EXPORT vtkSurfelPLYWriter : public vtkWriter
{
public:
  static vtkSurfelPLYWriter* New();
  vtkTypeMacro(vtkSurfelPLYWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The PLY file to write. Required.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * VTK_ASCII (1) for a text file, VTK_BINARY (2, default) for binary little endian,
   * which is smaller and exact.
   */
  vtkSetMacro(FileType, int);
  vtkGetMacro(FileType, int);
  void SetFileTypeToASCII() { this->SetFileType(VTK_ASCII); }
  void SetFileTypeToBinary() { this->SetFileType(VTK_BINARY); }
  ///@}

  ///@{
  /**
   * The polydata to write.
   */
  vtkPolyData* GetInput();
  vtkPolyData* GetInput(int port);
  ///@}

protected:
  vtkSurfelPLYWriter();
  ~vtkSurfelPLYWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  int FileType = VTK_BINARY;

private:
  vtkSurfelPLYWriter(const vtkSurfelPLYWriter&) = delete;
  void operator=(const vtkSurfelPLYWriter&) = delete;
};

#endif
