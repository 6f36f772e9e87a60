// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkInVesaliusReader
 * @brief Reads the CT volume of an InVesalius 3 project (.inv3).
 *
 * An .inv3 file is a gzip-compressed tar archive. Its main.plist (an XML
 * property list) names the volume file (matrix.dat), its type (int16),
 * shape (z, y, x) and spacing; the volume is raw little-endian with x
 * varying fastest. Values are kept as stored (Hounsfield units for CT),
 * with the spacing; masks and surfaces in the project are ignored.
 */
#pragma once

#include "vtkImageAlgorithm.h"
#include "vtkInVesaliusReaderModule.h" // for export macro

#include <memory> // for std::unique_ptr

class VTKINVESALIUSREADER_EXPORT vtkInVesaliusReader : public vtkImageAlgorithm
{
public:
  static vtkInVesaliusReader* New();
  vtkTypeMacro(vtkInVesaliusReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// True when the file looks like an InVesalius project (gzip magic).
  static int CanReadFile(const char* fileName);

protected:
  vtkInVesaliusReader();
  ~vtkInVesaliusReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkInVesaliusReader(const vtkInVesaliusReader&) = delete;
  void operator=(const vtkInVesaliusReader&) = delete;

  /// Decompresses and parses the project unless already done for this file.
  bool Load();

  struct Project;
  std::unique_ptr<Project> Loaded;
};
