// SPDX-License-Identifier: BSD-3-Clause
#include "vtkInVesaliusReader.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtk_zlib.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkInVesaliusReader);

struct vtkInVesaliusReader::Project
{
  std::string FileName;
  int Dims[3] = { 0, 0, 0 }; // x, y, z
  double Spacing[3] = { 1, 1, 1 };
  std::vector<char> Voxels; // int16, x fastest
};

namespace
{

bool gunzip(const std::string& path, std::string& out, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = "cannot open the file";
    return false;
  }
  const std::string packed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  z_stream z;
  std::memset(&z, 0, sizeof(z));
  if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK)
  {
    error = "zlib initialisation failed";
    return false;
  }
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed.data()));
  z.avail_in = static_cast<uInt>(packed.size());
  std::vector<char> chunk(1 << 20);
  int status = Z_OK;
  while (status == Z_OK)
  {
    z.next_out = reinterpret_cast<Bytef*>(chunk.data());
    z.avail_out = static_cast<uInt>(chunk.size());
    status = inflate(&z, Z_NO_FLUSH);
    out.append(chunk.data(), chunk.size() - z.avail_out);
  }
  inflateEnd(&z);
  if (status != Z_STREAM_END)
  {
    error = "not a gzip-compressed InVesalius project (zlib status " + std::to_string(status) + ")";
    return false;
  }
  return true;
}

/// Files of a ustar archive, by base name.
bool untar(const std::string& tar, std::vector<std::pair<std::string, std::string>>& files)
{
  std::size_t at = 0;
  while (at + 512 <= tar.size())
  {
    const char* header = tar.data() + at;
    if (header[0] == '\0')
    {
      break;
    }
    std::string name(header, strnlen(header, 100));
    const std::size_t size = std::strtoull(std::string(header + 124, 12).c_str(), nullptr, 8);
    const char type = header[156];
    at += 512;
    if (at + size > tar.size())
    {
      return false;
    }
    if (type == '0' || type == '\0')
    {
      const auto slash = name.find_last_of('/');
      files.emplace_back(
        slash == std::string::npos ? name : name.substr(slash + 1), tar.substr(at, size));
    }
    at += (size + 511) / 512 * 512;
  }
  return !files.empty();
}

/// The text after <key>key</key> up to the end of its value element.
std::string plistValue(const std::string& plist, const std::string& key)
{
  const std::string tag = "<key>" + key + "</key>";
  const auto k = plist.find(tag);
  if (k == std::string::npos)
  {
    return "";
  }
  const auto open = plist.find('<', k + tag.size());
  const auto nameEnd = plist.find_first_of(" >/", open + 1);
  const std::string element = plist.substr(open + 1, nameEnd - open - 1);
  const auto close = plist.find("</" + element + ">", open);
  return close == std::string::npos ? "" : plist.substr(open, close + element.size() + 3 - open);
}

/// Numbers inside <integer>/<real> elements of a value.
std::vector<double> plistNumbers(const std::string& value)
{
  std::vector<double> numbers;
  std::size_t at = 0;
  while ((at = value.find('>', at)) != std::string::npos)
  {
    ++at;
    const auto end = value.find('<', at);
    if (end == std::string::npos)
    {
      break;
    }
    const std::string text = value.substr(at, end - at);
    char* parsed = nullptr;
    const double v = std::strtod(text.c_str(), &parsed);
    if (!text.empty() && parsed && *parsed == '\0')
    {
      numbers.push_back(v);
    }
  }
  return numbers;
}

std::string plistString(const std::string& value)
{
  const auto open = value.find("<string>");
  const auto close = value.find("</string>");
  return open == std::string::npos || close == std::string::npos
           ? ""
           : value.substr(open + 8, close - open - 8);
}

} // namespace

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
  std::ifstream in(fileName ? fileName : "", std::ios::binary);
  unsigned char magic[2] = { 0, 0 };
  in.read(reinterpret_cast<char*>(magic), 2);
  return in && magic[0] == 0x1f && magic[1] == 0x8b ? 1 : 0;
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
  std::string tar, error;
  if (!gunzip(this->FileName, tar, error))
  {
    vtkErrorMacro("Cannot read InVesalius project '" << this->FileName << "': " << error << ".");
    return false;
  }
  std::vector<std::pair<std::string, std::string>> files;
  if (!untar(tar, files))
  {
    vtkErrorMacro("'" << this->FileName << "' is not a tar archive of an InVesalius project.");
    return false;
  }
  auto find = [&](const std::string& name) -> const std::string*
  {
    for (const auto& f : files)
    {
      if (f.first == name)
      {
        return &f.second;
      }
    }
    return nullptr;
  };
  const std::string* plist = find("main.plist");
  if (!plist)
  {
    vtkErrorMacro("'" << this->FileName << "' has no main.plist.");
    return false;
  }
  const std::string matrix = plistValue(*plist, "matrix");
  const std::string dtype = plistString(plistValue(matrix, "dtype"));
  const std::string volumeFile = plistString(plistValue(matrix, "filename"));
  const auto shape = plistNumbers(plistValue(matrix, "shape"));
  const auto spacing = plistNumbers(plistValue(*plist, "spacing"));
  if (dtype != "int16" || shape.size() != 3 || spacing.size() != 3)
  {
    vtkErrorMacro("Unsupported InVesalius volume: dtype '" << dtype << "', " << shape.size()
                                                           << "-D shape (int16, 3-D expected).");
    return false;
  }
  const std::string* voxels = find(volumeFile);
  auto project = std::make_unique<Project>();
  project->FileName = this->FileName;
  for (int a = 0; a < 3; ++a)
  {
    project->Dims[a] = static_cast<int>(shape[2 - a]); // shape is z, y, x
    project->Spacing[a] = spacing[a];
  }
  const std::size_t bytes =
    static_cast<std::size_t>(project->Dims[0]) * project->Dims[1] * project->Dims[2] * 2;
  if (!voxels || voxels->size() < bytes)
  {
    vtkErrorMacro("'" << this->FileName << "': " << volumeFile << " is missing or shorter than "
                      << bytes << " bytes.");
    return false;
  }
  project->Voxels.assign(voxels->begin(), voxels->begin() + bytes);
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
  const int whole[6] = { 0, this->Loaded->Dims[0] - 1, 0, this->Loaded->Dims[1] - 1, 0,
    this->Loaded->Dims[2] - 1 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole, 6);
  info->Set(vtkDataObject::SPACING(), this->Loaded->Spacing, 3);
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
  output->SetSpacing(this->Loaded->Spacing);
  output->SetOrigin(0, 0, 0);
  vtkNew<vtkShortArray> values;
  values->SetName("HU");
  values->SetNumberOfTuples(output->GetNumberOfPoints());
  const int* d = this->Loaded->Dims;
  const auto* source = reinterpret_cast<const unsigned char*>(this->Loaded->Voxels.data());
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
