// SPDX-License-Identifier: BSD-3-Clause
#include "vtkInVesaliusReader.h"

#include "InVesaliusProject.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkInVesaliusReader);

struct vtkInVesaliusReader::Project
{
  std::string FileName;
  gve::inv3::Volume Volume;
};

vtkInVesaliusReader::vtkInVesaliusReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkInVesaliusReader::~vtkInVesaliusReader()
{
  this->SetFileName(nullptr);
}

int vtkInVesaliusReader::CanReadFile(const char* fileName)
{
  return fileName && gve::inv3::looksLikeProject(fileName) ? 1 : 0;
}

bool vtkInVesaliusReader::Load()
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName given.");
    return false;
  }
  if (this->Loaded && this->Loaded->FileName == this->FileName)
  {
    return true;
  }
  auto project = std::make_unique<Project>();
  std::string error;
  if (!gve::inv3::readProject(this->FileName, project->Volume, error))
  {
    vtkErrorMacro("Cannot read InVesalius project '" << this->FileName << "': " << error << ".");
    this->Loaded.reset();
    return false;
  }
  project->FileName = this->FileName;
  this->Loaded = std::move(project);
  return true;
}

int vtkInVesaliusReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->Load())
  {
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int whole[6] = { 0, this->Loaded->Volume.dims[0] - 1, 0, this->Loaded->Volume.dims[1] - 1,
    0, this->Loaded->Volume.dims[2] - 1 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole, 6);
  info->Set(vtkDataObject::SPACING(), this->Loaded->Volume.spacing, 3);
  const double origin[3] = { 0, 0, 0 };
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  info->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_SHORT, 1);
  return 1;
}

int vtkInVesaliusReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->Load())
  {
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  int extent[6];
  info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  output->SetExtent(extent);
  output->SetSpacing(this->Loaded->Volume.spacing);
  output->SetOrigin(0, 0, 0);
  // Memory whose failure is a message: VTK's SetNumberOfTuples aborts the
  // process when its allocation fails.
  const vtkIdType voxels = output->GetNumberOfPoints();
  auto* memory = static_cast<short*>(
    std::malloc(static_cast<std::size_t>(voxels > 0 ? voxels : 1) * sizeof(short)));
  if (!memory)
  {
    vtkErrorMacro("Not enough memory for the " << voxels << " voxels of " << this->FileName << ".");
    return 0;
  }
  vtkNew<vtkShortArray> values;
  values->SetName("HU");
  values->SetArray(memory, voxels, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  const int* d = this->Loaded->Volume.dims;
  const auto* source = reinterpret_cast<const unsigned char*>(this->Loaded->Volume.voxels.data());
  vtkIdType out = 0;
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i, ++out)
      {
        const std::size_t at = ((static_cast<std::size_t>(k) * d[1] + j) * d[0] + i) * 2;
        // Little-endian int16, whatever the host.
        values->SetValue(out, static_cast<short>(source[at] | (source[at + 1] << 8)));
      }
    }
  }
  output->GetPointData()->SetScalars(values);
  return 1;
}

void vtkInVesaliusReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
