// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRegionOperationLine
 * @brief An operation line written by the core's grammar, for Python.
 *
 * The dock writes its lines with gve::Operation::toString; the Python module
 * reaches the same code through this class's client-only proxy
 * (graph_volume_explorer / OperationLine): Verb and Arguments in, the
 * canonical Line (or the grammar's Error) out. The arguments are parsed as
 * the filter parses the Operations list, so a line the filter would refuse
 * (a region 2.5, a count 0) is refused here, with the same message.
 */
#pragma once

#include "vtkObject.h"
#include "vtkRegionSessionModule.h" // for the export macro

#include <string>
#include <vector>

class VTKREGIONSESSION_EXPORT vtkRegionOperationLine : public vtkObject
{
public:
  static vtkRegionOperationLine* New();
  vtkTypeMacro(vtkRegionOperationLine, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The operation's verb: split, join, delete, restore, color, opacity,
  /// components or refine.
  void SetVerb(const char* verb);
  void ClearArguments();
  void AddArgument(double value);

  /// The canonical line ("" when refused).
  const char* GetLine();
  /// Why the line is refused ("" when it is not).
  const char* GetError();

protected:
  vtkRegionOperationLine() = default;
  ~vtkRegionOperationLine() override = default;

private:
  vtkRegionOperationLine(const vtkRegionOperationLine&) = delete;
  void operator=(const vtkRegionOperationLine&) = delete;
  void Compose();

  std::string Verb;
  std::vector<double> Arguments;
  std::string Line;
  std::string Error;
};
