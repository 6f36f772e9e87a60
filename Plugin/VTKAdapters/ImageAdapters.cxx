// SPDX-License-Identifier: BSD-3-Clause
#include "ImageAdapters.h"

#include "LargeBuffer.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cstring>

namespace gve
{
namespace vtkhelpers
{

ImageGeometry imageGeometryOf(vtkImageData* image)
{
  ImageGeometry g;
  image->GetOrigin(g.origin.data());
  image->GetSpacing(g.spacing.data());
  const double* d = image->GetDirectionMatrix()->GetData();
  std::copy(d, d + 9, g.direction.begin());
  return g;
}

namespace
{

/// The rows of extent out of an array over extent in, or nullptr when the
/// array is not a plain numeric one (or memory ran out).
vtkSmartPointer<vtkDataArray> cropArray(
  vtkDataArray* array, const int in[6], const int out[6], vtkDataArray* reuse = nullptr)
{
  if (!array || !array->HasStandardMemoryLayout())
  {
    return nullptr;
  }
  const int components = array->GetNumberOfComponents();
  const std::size_t valueSize = static_cast<std::size_t>(array->GetDataTypeSize());
  const std::size_t tupleBytes = valueSize * static_cast<std::size_t>(components);
  const std::size_t inX = static_cast<std::size_t>(in[1] - in[0] + 1);
  const std::size_t inY = static_cast<std::size_t>(in[3] - in[2] + 1);
  const std::size_t outX = static_cast<std::size_t>(out[1] - out[0] + 1);
  const std::size_t rows =
    static_cast<std::size_t>(out[3] - out[2] + 1) * static_cast<std::size_t>(out[5] - out[4] + 1);
  const std::size_t bytes = rows * outX * tupleBytes;
  vtkSmartPointer<vtkDataArray> copy;
  void* data = nullptr;
  if (reuse && reuse->GetDataType() == array->GetDataType() &&
      reuse->GetNumberOfComponents() == components &&
      static_cast<std::size_t>(reuse->GetNumberOfTuples()) == rows * outX)
  {
    // Rewritten in place (as the filter's own arrays are): fresh memory
    // costs page faults, and downstream renders what the latest update wrote.
    copy = reuse;
    data = reuse->GetVoidPointer(0);
    copy->Modified();
  }
  else
  {
    copy = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(array->GetDataType()));
    if (!copy)
    {
      return nullptr;
    }
    data = allocateLarge(bytes);
    if (!data)
    {
      // Not VTK's Crop instead: its arrays abort the process when their
      // memory is not there; RequestData turns this into a message.
      throw std::bad_alloc();
    }
    copy->SetName(array->GetName());
    copy->SetNumberOfComponents(components);
    copy->SetVoidArray(data, static_cast<vtkIdType>(rows * outX * components), 0,
      vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  }
  const auto* source = static_cast<const unsigned char*>(array->GetVoidPointer(0));
  auto* target = static_cast<unsigned char*>(data);
  std::size_t row = 0;
  for (int k = out[4]; k <= out[5]; ++k)
  {
    for (int j = out[2]; j <= out[3]; ++j, ++row)
    {
      const std::size_t first =
        static_cast<std::size_t>(out[0] - in[0]) +
        inX * (static_cast<std::size_t>(j - in[2]) + inY * static_cast<std::size_t>(k - in[4]));
      std::memcpy(target + row * outX * tupleBytes, source + first * tupleBytes, outX * tupleBytes);
    }
  }
  // The ranges cached on the array (seeded by the filter: global, so every
  // rank maps the same way) stay valid for the cropped copy.
  vtkInformation* from = array->GetInformation();
  vtkInformation* to = copy->GetInformation();
  for (vtkInformationInformationVectorKey* key :
    { vtkAbstractArray::PER_COMPONENT(), vtkAbstractArray::PER_FINITE_COMPONENT() })
  {
    if (from->Has(key))
    {
      to->CopyEntry(from, key, 1);
    }
  }
  for (vtkInformationDoubleVectorKey* key :
    { vtkDataArray::L2_NORM_RANGE(), vtkDataArray::L2_NORM_FINITE_RANGE() })
  {
    if (from->Has(key))
    {
      to->CopyEntry(from, key);
    }
  }
  return copy;
}

} // namespace

namespace
{

/// Every array of attributes cropped from extent in to out, or false when
/// one cannot be (then nothing changed). Copies made by the previous call
/// for an unchanged array (same object, MTime and extents) are reused.
bool cropAttributes(vtkDataSetAttributes* attributes, const int in[6], const int out[6],
  const CropCache& previous, CropCache& next)
{
  std::vector<vtkSmartPointer<vtkDataArray>> cropped;
  for (int a = 0; a < attributes->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = attributes->GetArray(a);
    CropCache::Entry key;
    if (array)
    {
      key.Source = array;
      key.SourceTime = array->GetMTime();
      std::copy(in, in + 6, key.Extents.begin());
      std::copy(out, out + 6, key.Extents.begin() + 6);
    }
    const auto same = std::find_if(previous.Entries.begin(), previous.Entries.end(),
      [&](const CropCache::Entry& e)
      { return array && e.Source == key.Source && e.Extents == key.Extents; });
    if (same == previous.Entries.end())
    {
      cropped.push_back(cropArray(array, in, out));
    }
    else
    {
      cropped.push_back(
        same->SourceTime == key.SourceTime ? same->Copy : cropArray(array, in, out, same->Copy));
    }
    key.Copy = cropped.back();
    next.Entries.push_back(key);
    if (!cropped.back())
    {
      return false;
    }
  }
  vtkSmartPointer<vtkDataSetAttributes> fresh =
    vtkSmartPointer<vtkDataSetAttributes>::Take(attributes->NewInstance());
  for (int a = 0; a < attributes->GetNumberOfArrays(); ++a)
  {
    fresh->AddArray(cropped[a]);
    if (attributes->GetArray(a) == attributes->GetScalars())
    {
      fresh->SetScalars(cropped[a]);
    }
  }
  attributes->ShallowCopy(fresh);
  return true;
}

/// The cell extent of a point extent (a flat axis keeps its one layer).
void cellExtent(const int points[6], int cells[6])
{
  for (int a = 0; a < 3; ++a)
  {
    cells[2 * a] = points[2 * a];
    cells[2 * a + 1] = std::max(points[2 * a], points[2 * a + 1] - 1);
  }
}

} // namespace

void cropImage(vtkImageData* image, const int extent[6], CropCache& cache)
{
  int in[6], cellIn[6], cellOut[6];
  image->GetExtent(in);
  cellExtent(in, cellIn);
  cellExtent(extent, cellOut);
  // Point arrays first: when the cell arrays (the reader's cell ghosts)
  // cannot be copied, VTK's Crop still sees the uncropped image.
  vtkNew<vtkImageData> probe;
  probe->GetPointData()->ShallowCopy(image->GetPointData());
  probe->GetCellData()->ShallowCopy(image->GetCellData());
  CropCache next;
  if (!cropAttributes(probe->GetPointData(), in, extent, cache, next) ||
      !cropAttributes(probe->GetCellData(), cellIn, cellOut, cache, next))
  {
    cache.Entries.clear();
    image->Crop(extent); // arrays this helper does not copy: VTK's way
    return;
  }
  cache = std::move(next);
  image->SetExtent(const_cast<int*>(extent));
  image->GetPointData()->ShallowCopy(probe->GetPointData());
  image->GetCellData()->ShallowCopy(probe->GetCellData());
}

} // namespace vtkhelpers
} // namespace gve
