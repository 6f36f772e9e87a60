// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRegionOperationLine.h"

#include "Operation.h"

#include "vtkObjectFactory.h"

#include <cstdio>

vtkStandardNewMacro(vtkRegionOperationLine);

void vtkRegionOperationLine::SetVerb(const char* verb)
{
  this->Verb = verb ? verb : "";
  this->Modified();
}

void vtkRegionOperationLine::ClearArguments()
{
  this->Arguments.clear();
  this->Modified();
}

void vtkRegionOperationLine::AddArgument(double value)
{
  this->Arguments.push_back(value);
  this->Modified();
}

void vtkRegionOperationLine::Compose()
{
  // The verb and the arguments as the user would type them, read by the
  // filter's own parser: what it accepts comes back in its canonical form.
  std::string typed = this->Verb;
  for (double value : this->Arguments)
  {
    char text[32];
    std::snprintf(text, sizeof(text), " %.17g", value);
    typed += text;
  }
  this->Line.clear();
  this->Error.clear();
  if (this->Verb.empty() || this->Verb.find_first_of(" \t#") != std::string::npos)
  {
    this->Error = "an operation needs one verb (split, join, delete, restore, color, opacity, "
                  "components or refine), not '" +
                  this->Verb + "'";
    return;
  }
  std::string error;
  const auto operation = gve::parseOperation(typed, error);
  if (!operation)
  {
    this->Error = error;
    return;
  }
  this->Line = operation->toString();
}

const char* vtkRegionOperationLine::GetLine()
{
  this->Compose();
  return this->Line.c_str();
}

const char* vtkRegionOperationLine::GetError()
{
  this->Compose();
  return this->Error.c_str();
}

void vtkRegionOperationLine::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Verb: " << this->Verb << "\n";
  os << indent << "Arguments: " << this->Arguments.size() << "\n";
}
