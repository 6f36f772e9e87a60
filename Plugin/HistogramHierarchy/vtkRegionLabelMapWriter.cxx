// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRegionLabelMapWriter.h"

#include "HistogramHierarchyCommunicator.h"

#include "AtomicFile.h"
#include "LabelMapFile.h"
#include "VolumeFilePlacement.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkMetaReader.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <map>
#include <new>
#include <vector>

vtkStandardNewMacro(vtkRegionLabelMapWriter);

namespace
{

constexpr int PieceTag = 48213;

/// Whether s ends in the lower-case tail, in any case ("REGIONS.MHA" too).
bool endsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() &&
         std::equal(tail.rbegin(), tail.rend(), s.rbegin(),
           [](char t, char c) { return t == std::tolower(static_cast<unsigned char>(c)); });
}

/// The file the volume was read from: the first image file reader
/// upstream (through ParaView's file-series wrapper), or "" when none made it.
std::string sourceFileName(vtkAlgorithm* algorithm)
{
  for (int step = 0; algorithm && step < 256; ++step)
  {
    if (auto* series = vtkMetaReader::SafeDownCast(algorithm))
    {
      algorithm = series->GetReader();
      continue;
    }
    if (auto* reader = vtkImageReader2::SafeDownCast(algorithm))
    {
      return reader->GetFileName() ? reader->GetFileName() : "";
    }
    if (algorithm->GetNumberOfInputPorts() == 0 || algorithm->GetNumberOfInputConnections(0) == 0)
    {
      return "";
    }
    algorithm = algorithm->GetInputAlgorithm(0, 0);
  }
  return "";
}

/// out[v] = the label of region ids[v] (0 where none: deleted, excluded).
template<typename Id>
void labelsOf(const Id* ids, vtkIdType n, const std::map<int, int>& labelOfRegion, short* out)
{
  // Region ids are cell ids (small, non-negative): a table beats a map
  // lookup per voxel.
  const int largest = labelOfRegion.empty() ? 0 : labelOfRegion.rbegin()->first;
  std::vector<short> table(static_cast<std::size_t>(std::max(0, largest)) + 1, 0);
  for (const auto& [region, label] : labelOfRegion)
  {
    if (region >= 0)
    {
      table[static_cast<std::size_t>(region)] = static_cast<short>(label);
    }
  }
  for (vtkIdType v = 0; v < n; ++v)
  {
    const Id id = ids[v];
    out[v] = id >= 0 && static_cast<std::size_t>(id) < table.size()
               ? table[static_cast<std::size_t>(id)]
               : short(0);
  }
}

/// This piece's labels (0 where no visible region), over its extent.
bool pieceLabels(vtkImageData* image, const std::map<int, int>& labelOfRegion, vtkShortArray* out,
  std::string& error)
{
  vtkDataArray* regions = image->GetPointData()->GetArray("RegionId");
  const vtkIdType n = image->GetNumberOfPoints();
  if (n > 0 && (!regions || regions->GetNumberOfComponents() != 1 ||
                 regions->GetNumberOfTuples() != n || !regions->HasStandardMemoryLayout()))
  {
    error = "the input has no RegionId point array (one value per voxel): write the output of "
            "Histogram Hierarchy";
    return false;
  }
  out->SetNumberOfValues(n);
  if (n == 0)
  {
    return true;
  }
  switch (regions->GetDataType())
  {
    vtkTemplateMacro(labelsOf(static_cast<const VTK_TT*>(regions->GetVoidPointer(0)), n,
      labelOfRegion, out->GetPointer(0)));
  }
  return true;
}

/// Copies a piece (labels over extent e) into the whole map.
void place(gve::LabelMap& map, const int whole[6], const int e[6], const short* labels)
{
  std::size_t v = 0;
  for (int k = e[4]; k <= e[5]; ++k)
  {
    for (int j = e[2]; j <= e[3]; ++j)
    {
      for (int i = e[0]; i <= e[1]; ++i, ++v)
      {
        const std::size_t w =
          static_cast<std::size_t>(i - whole[0]) +
          static_cast<std::size_t>(map.dims[0]) *
            (static_cast<std::size_t>(j - whole[2]) +
              static_cast<std::size_t>(map.dims[1]) * static_cast<std::size_t>(k - whole[4]));
        map.labels[w] = labels[v];
      }
    }
  }
}

} // namespace

vtkRegionLabelMapWriter::vtkRegionLabelMapWriter() = default;
vtkRegionLabelMapWriter::~vtkRegionLabelMapWriter() = default;

vtkTypeBool vtkRegionLabelMapWriter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    gve::vtkhelpers::requestThisRanksPiece(inputVector[0]->GetInformationObject(0));
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkRegionLabelMapWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

void vtkRegionLabelMapWriter::WriteData()
{
  // Out of memory (the gathered labels, the file's bytes) is a failed
  // export with a message, not an exception through ParaView.
  try
  {
    this->WriteLabelMap();
  }
  catch (const std::bad_alloc&)
  {
    this->LastError = "not enough memory to export the label map";
    vtkErrorMacro("Region label map not written: " << this->LastError << ".");
  }
}

void vtkRegionLabelMapWriter::WriteLabelMap()
{
  this->LastError.clear();
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  gve::vtkhelpers::ControllerCommunicator communicator;
  vtkMultiProcessController* controller = communicator.controller();
  const int rank = communicator.rank();
  const int ranks = communicator.size();
  std::string error;
  const std::string& path = this->FileName;
  const bool slicer = endsWith(path, ".seg.nrrd");
  const bool nrrd = endsWith(path, ".nrrd");
  const bool mha = endsWith(path, ".mha");
  if (path.empty() || !(nrrd || mha))
  {
    error = "the file name must end in .seg.nrrd, .nrrd or .mha (got '" + path + "')";
  }
  else if (this->Compression != 0 && this->Compression != 1)
  {
    error = "Compression must be 0 (raw) or 1 (gzip), not " + std::to_string(this->Compression);
  }
  const gve::NrrdEncoding encoding =
    this->Compression == 0 ? gve::NrrdEncoding::Raw : gve::NrrdEncoding::Gzip;

  // The visible regions, in the filter's order, become labels 1..n.
  std::vector<gve::Segment> segments;
  std::map<int, int> labelOfRegion;
  vtkDataArray* ids = image ? image->GetFieldData()->GetArray("RegionLabelIds") : nullptr;
  vtkDataArray* colors = image ? image->GetFieldData()->GetArray("RegionLabelColors") : nullptr;
  if (error.empty() && (!ids || !colors || colors->GetNumberOfComponents() != 3 ||
                         colors->GetNumberOfTuples() != ids->GetNumberOfTuples()))
  {
    error = "the input does not list its regions (field arrays RegionLabelIds and "
            "RegionLabelColors): write the output of Histogram Hierarchy";
  }
  if (error.empty() && ids->GetNumberOfTuples() == 0)
  {
    error = "no region is visible: there is nothing to export";
  }
  if (error.empty() && ids->GetNumberOfTuples() > 32767)
  {
    error = "more than 32767 visible regions do not fit a 16-bit label map";
  }
  for (vtkIdType r = 0; error.empty() && r < ids->GetNumberOfTuples(); ++r)
  {
    gve::Segment s;
    s.label = static_cast<int>(r + 1);
    const int region = static_cast<int>(ids->GetTuple1(r));
    s.name = "Region " + std::to_string(region);
    colors->GetTuple(r, s.color.data());
    labelOfRegion[region] = s.label;
    segments.push_back(s);
  }
  vtkNew<vtkShortArray> labels;
  if (error.empty())
  {
    pieceLabels(image, labelOfRegion, labels, error);
  }

  // Every rank must take part in the gather, whatever it found: a rank
  // that stopped alone would leave rank 0 waiting.
  if (communicator.any(!error.empty()))
  {
    this->LastError = error.empty() ? "another rank could not export its piece" : error;
    vtkErrorMacro("Region label map not written: " << this->LastError << ".");
    return;
  }
  int whole[6];
  this->GetInputInformation()->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  int extent[6];
  image->GetExtent(extent);
  if (rank != 0)
  {
    controller->Send(extent, 6, 0, PieceTag);
    controller->Send(labels.Get(), 0, PieceTag + 1);
    return;
  }
  gve::LabelMap map;
  for (int a = 0; a < 3; ++a)
  {
    map.dims[a] = whole[2 * a + 1] - whole[2 * a] + 1;
  }
  map.labels.assign(static_cast<std::size_t>(map.dims[0]) * map.dims[1] * map.dims[2], 0);
  image->GetSpacing(map.spacing.data());
  const double* d = image->GetDirectionMatrix()->GetData();
  std::copy(d, d + 9, map.direction.begin());
  // NRRD's origin is the first voxel's position.
  image->TransformContinuousIndexToPhysicalPoint(whole[0], whole[2], whole[4], map.origin.data());
  if (image->GetNumberOfPoints() > 0)
  {
    place(map, whole, extent, labels->GetPointer(0));
  }
  for (int from = 1; from < ranks; ++from)
  {
    int e[6];
    vtkNew<vtkShortArray> piece;
    controller->Receive(e, 6, from, PieceTag);
    controller->Receive(piece.Get(), from, PieceTag + 1);
    if (piece->GetNumberOfValues() > 0)
    {
      place(map, whole, e, piece->GetPointer(0));
    }
  }
  this->PlaceLikeSource(map);
  const auto boxes = gve::labelExtents(map, static_cast<int>(segments.size()));
  for (auto& s : segments)
  {
    s.extent = boxes[static_cast<std::size_t>(s.label)];
  }

  // The label map and its .regions.json are written whole or not at all
  // (temporaries beside them, renamed when both are complete): a failed
  // export leaves no partial file and an earlier export of the same name
  // as it was.
  std::vector<std::string> targets{ path };
  if (!slicer)
  {
    targets.push_back(path.substr(0, path.size() - (mha ? 4 : 5)) + ".regions.json");
  }
  // What the label map's data takes at the least: a short file is a failure.
  const unsigned long long labelBytes =
    gve::minimumLabelMapBytes(map, mha ? gve::NrrdEncoding::Raw : encoding, mha);
  error = gve::writeFilesAtomically(targets,
    [&](std::size_t i, const std::string& file) -> std::string
    {
      if (i == 1)
      {
        return gve::writeSegmentsJson(file, segments);
      }
      return mha ? gve::writeMetaImageLabelMap(file, map)
                 : gve::writeNrrdLabelMap(file, map, segments, slicer, encoding);
    },
    { labelBytes });
  if (!error.empty())
  {
    this->LastError = error;
    vtkErrorMacro("Region label map not written: " << error << ".");
  }
}

void vtkRegionLabelMapWriter::PlaceLikeSource(gve::LabelMap& map)
{
  // ParaView 5.11's NRRD and MetaImage readers drop a file's orientation;
  // the label map is put back where the file has its voxels, so that it
  // lines up with the file in ITK and 3D Slicer (issue 25).
  this->Placement.clear();
  const std::string file = sourceFileName(this->GetInputAlgorithm());
  if (file.empty())
  {
    return;
  }
  gve::VolumeFilePlacement placement;
  std::string problem = gve::readVolumeFilePlacement(file, placement);
  if (problem.empty() && !gve::placementDiffersFromShown(placement))
  {
    return; // ParaView shows the file as the file places it
  }
  if (problem.empty())
  {
    problem = gve::placeLikeFile(placement, map);
  }
  if (problem.empty())
  {
    this->Placement = "placed as " + file +
                      " places its voxels (ParaView shows that volume without its orientation)";
  }
  else
  {
    this->Placement = "placed as ParaView shows " + file +
                      ", which may not be where ITK and 3D Slicer place it: " + problem;
    vtkWarningMacro("Region label map " << this->FileName << " is " << this->Placement << ".");
  }
  map.note = this->Placement;
}

void vtkRegionLabelMapWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Compression: " << this->Compression << "\n";
}
