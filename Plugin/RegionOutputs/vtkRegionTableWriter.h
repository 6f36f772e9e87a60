// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRegionTableWriter
 * @brief   Writes Histogram Hierarchy's Regions table as CSV, whole or not at all.
 *
 * Input: port 1 of vtkHistogramHierarchy (one row per histogram cell, with
 * the statistics). The bytes are those of ParaView's CSV writer run in one
 * process with the same settings, wherever the filter runs: under MPI and
 * in a pvserver of several ranks ParaView's own writer intersects the
 * ranks' columns and writes them sorted by name, and it truncates an
 * earlier file before it fails. Here the first rank, which holds the
 * table, writes a temporary file beside the target and renames it over
 * the target when it is complete (gve::writeFilesAtomically); the other
 * ranks hold an empty table and write nothing.
 */
#ifndef vtkRegionTableWriter_h
#define vtkRegionTableWriter_h

#include "vtkRegionOutputsModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class VTKREGIONOUTPUTS_EXPORT vtkRegionTableWriter : public vtkWriter
{
public:
  static vtkRegionTableWriter* New();
  vtkTypeMacro(vtkRegionTableWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// vtkCSVWriter's settings (the Python module passes ParaView's CSV
  /// writer proxy's).
  vtkSetMacro(Precision, int);
  vtkSetMacro(UseScientificNotation, bool);
  vtkSetStdStringFromCharMacro(FieldDelimiter);
  vtkSetMacro(AddMetaData, bool);

  /// Why the last write failed ("" when it succeeded): the first rank's.
  vtkGetCharFromStdStringMacro(LastError);

protected:
  vtkRegionTableWriter();
  ~vtkRegionTableWriter() override;

  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkRegionTableWriter(const vtkRegionTableWriter&) = delete;
  void operator=(const vtkRegionTableWriter&) = delete;

  std::string FileName;
  std::string FieldDelimiter = ",";
  std::string LastError;
  int Precision = 6;
  bool UseScientificNotation = true;
  bool AddMetaData = false;
};

#endif
