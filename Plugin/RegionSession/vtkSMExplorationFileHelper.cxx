// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMExplorationFileHelper.h"

#include "ExplorationRecord.h"
#include "RegionSessionProxies.h"

#include "AtomicFile.h"

#include "vtkObjectFactory.h"
#include "vtkPVDataInformation.h"
#include "vtkSMSourceProxy.h"
#include "vtkStringArray.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

vtkStandardNewMacro(vtkSMExplorationFileHelper);

namespace rs = gve::regionsession;

vtkSMExplorationFileHelper::vtkSMExplorationFileHelper()
  : NotesArray(vtkStringArray::New())
{
}

vtkSMExplorationFileHelper::~vtkSMExplorationFileHelper()
{
  this->NotesArray->Delete();
}

vtkSMExplorationFileHelper::Result vtkSMExplorationFileHelper::SaveFile(
  vtkSMSourceProxy* hierarchy, const std::string& path)
{
  Result result;
  rs::Description description;
  if (!rs::describe(hierarchy, description, result.Error))
  {
    return result;
  }
  std::string text;
  if (!rs::recordExploration(hierarchy, description, path, text, result.Error))
  {
    return result;
  }
  result.Error = gve::writeFilesAtomically({ path },
    [&text](std::size_t, const std::string& temporary) -> std::string
    {
      std::ofstream out(temporary, std::ios::binary);
      out << text;
      out.close();
      return out ? std::string() : std::string("cannot write it");
    },
    { static_cast<unsigned long long>(text.size()) });
  result.FileSystemError = !result.Error.empty();
  return result;
}

vtkSMExplorationFileHelper::Result vtkSMExplorationFileHelper::LoadFile(
  vtkSMSourceProxy* hierarchy, const std::string& path, bool carryOver)
{
  Result result;
  rs::Description description;
  if (!rs::describe(hierarchy, description, result.Error))
  {
    return result;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    // (A file that cannot be read is not an exploration: ValueError in
    // Python, as before the dock and Python shared this.)
    result.Error = path + " is not a readable exploration file: " + std::strerror(errno);
    return result;
  }
  std::stringstream text;
  text << in.rdbuf();
  rs::Exploration exploration;
  if (!rs::readExploration(text.str(), path, description, exploration, result.Error))
  {
    return result;
  }
  if (carryOver && exploration.RegionMap.empty())
  {
    result.Error =
      path + " has no region map (written before carry-over existed): loading it replays it on the "
             "volume it was made on";
    return result;
  }
  if (!rs::setExploration(hierarchy, path, exploration, carryOver, result.Error))
  {
    return result;
  }
  result.Notes = carryOver ? rs::carryOverNotes(hierarchy) : rs::loadNotes(hierarchy, exploration);
  return result;
}

vtkSMSourceProxy* vtkSMExplorationFileHelper::FindHierarchy()
{
  return gve::regionsession::proxyWithId<vtkSMSourceProxy>(this->HierarchyID);
}

void vtkSMExplorationFileHelper::Save()
{
  this->Last = SaveFile(this->FindHierarchy(), this->FileName);
}

void vtkSMExplorationFileHelper::Load()
{
  this->Last = LoadFile(this->FindHierarchy(), this->FileName, false);
}

void vtkSMExplorationFileHelper::Apply()
{
  this->Last = LoadFile(this->FindHierarchy(), this->FileName, true);
}

vtkStringArray* vtkSMExplorationFileHelper::GetNotes()
{
  this->NotesArray->SetNumberOfValues(static_cast<vtkIdType>(this->Last.Notes.size()));
  for (std::size_t i = 0; i < this->Last.Notes.size(); ++i)
  {
    this->NotesArray->SetValue(static_cast<vtkIdType>(i), this->Last.Notes[i]);
  }
  return this->NotesArray;
}

void vtkSMExplorationFileHelper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HierarchyID: " << this->HierarchyID << "\n";
  os << indent << "FileName: " << this->FileName << "\n";
}
