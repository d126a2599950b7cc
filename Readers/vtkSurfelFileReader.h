// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfelFileReader
 * @brief   abstract base of the SurfelKit file readers (PLY, OFF, XYZ/PWN)
 *
 * Holds what every reader shares: the FileName, the RequestData that checks it, reads
 * the file through Core and converts the result to a surfel-set vtkPolyData (see
 * vtkSurfelKitConversion), and the error handling that turns a bad file into one
 * vtkErrorMacro naming the line or byte offset. A subclass only says which Core
 * function parses its format, and offers its own static CanReadFile.
 *
 * @sa vtkSurfelPLYReader vtkSurfelOFFReader vtkSurfelPWNReader
 */
#ifndef vtkSurfelFileReader_h
#define vtkSurfelFileReader_h

#include "SurfelKitReadersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#ifndef __VTK_WRAP__
namespace surfelkit
{
struct SurfelSet;
}
#endif

class SURFELKITREADERS_EXPORT vtkSurfelFileReader : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkSurfelFileReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to read. Required.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkSurfelFileReader();
  ~vtkSurfelFileReader() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

#ifndef __VTK_WRAP__
  /// Parses fileName into out; throws surfelkit::Error for a bad file. Hidden from the
  /// wrappers, which do not know Core types.
  virtual void ReadSurfels(const char* fileName, surfelkit::SurfelSet& out) = 0;
#endif

  char* FileName = nullptr;

private:
  vtkSurfelFileReader(const vtkSurfelFileReader&) = delete;
  void operator=(const vtkSurfelFileReader&) = delete;
};

#endif
