// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkSMExplorationFileHelper
 * @brief Saves, loads and carries over exploration files: the one
 * implementation the dock and the Python module share.
 *
 * The file (docs/exploration-file.md) is JSON on the client's machine: its
 * format name, version and recorded properties come from the filter's XML
 * hint ExplorationFile. Reading checks the whole file before anything
 * changes (format, version, known properties, types, control characters,
 * nesting, each value against its property's domains, arrays the input
 * has), and setting is all or nothing: a value the filter refuses puts
 * every property back. Writing is whole or not at all
 * (gve::writeFilesAtomically).
 *
 * The dock calls the static functions (inside its undo set); Python sets
 * the client-only proxy graph_volume_explorer / ExplorationFile (the
 * filter's global id, the file name) and invokes Save, Load or Apply.
 */
#pragma once

#include "vtkObject.h"
#include "vtkRegionSessionModule.h" // for the export macro

#include <string>
#include <vector>

class vtkSMSourceProxy;
class vtkStringArray;

class VTKREGIONSESSION_EXPORT vtkSMExplorationFileHelper : public vtkObject
{
public:
  static vtkSMExplorationFileHelper* New();
  vtkTypeMacro(vtkSMExplorationFileHelper, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

#ifndef __VTK_WRAP__
  struct Result
  {
    /// "" when it worked; else what went wrong, naming the file.
    std::string Error;
    /// Whether the error is the file system's (a missing folder, a full
    /// disk: Python's OSError) rather than the file's content (ValueError).
    bool FileSystemError = false;
    /// What no longer applies after a load (another volume, refused lines)
    /// or which saved regions a carry-over did not find.
    std::vector<std::string> Notes;
  };
  static Result SaveFile(vtkSMSourceProxy* hierarchy, const std::string& path);
  /// Replays the file's properties and operations (load), or carries its
  /// regions to this volume (carryOver: its analysis properties but not its
  /// arrays, its region map as CarriedRegions, no operations). Updates.
  static Result LoadFile(vtkSMSourceProxy* hierarchy, const std::string& path, bool carryOver);
#endif

  ///@{
  /// The proxy's way in (Python).
  vtkSetMacro(HierarchyID, int);
  void SetFileName(const char* path)
  {
    this->FileName = path ? path : "";
  }
  void Save();
  void Load();
  void Apply();
  const char* GetError()
  {
    return this->Last.Error.c_str();
  }
  int GetFileSystemError()
  {
    return this->Last.FileSystemError ? 1 : 0;
  }
  vtkStringArray* GetNotes();
  ///@}

protected:
  vtkSMExplorationFileHelper();
  ~vtkSMExplorationFileHelper() override;

private:
  vtkSMExplorationFileHelper(const vtkSMExplorationFileHelper&) = delete;
  void operator=(const vtkSMExplorationFileHelper&) = delete;
  vtkSMSourceProxy* FindHierarchy();

  int HierarchyID = 0;
  std::string FileName;
#ifndef __VTK_WRAP__
  Result Last;
#endif
  vtkStringArray* NotesArray;
};
