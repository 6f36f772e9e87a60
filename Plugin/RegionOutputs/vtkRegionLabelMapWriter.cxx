// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRegionLabelMapWriter.h"

#include "ControllerCommunicator.h"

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

/// This piece's labels (0 where no visible region), over its extent, in
/// memory whose failure is a std::bad_alloc (VTK's arrays abort instead).
bool pieceLabels(vtkImageData* image, const std::map<int, int>& labelOfRegion,
  std::vector<short>& out, std::string& error)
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
  out.resize(static_cast<std::size_t>(n));
  if (n == 0)
  {
    return true;
  }
  switch (regions->GetDataType())
  {
    vtkTemplateMacro(labelsOf(
      static_cast<const VTK_TT*>(regions->GetVoidPointer(0)), n, labelOfRegion, out.data()));
  }
  return true;
}

/// The visible regions, in the filter's order, as labels 1..n.
std::string segmentsOf(
  vtkImageData* image, std::vector<gve::Segment>& segments, std::map<int, int>& labelOfRegion)
{
  vtkDataArray* ids = image ? image->GetFieldData()->GetArray("RegionLabelIds") : nullptr;
  vtkDataArray* colors = image ? image->GetFieldData()->GetArray("RegionLabelColors") : nullptr;
  if (!ids || !colors || colors->GetNumberOfComponents() != 3 ||
      colors->GetNumberOfTuples() != ids->GetNumberOfTuples())
  {
    return "the input does not list its regions (field arrays RegionLabelIds and "
           "RegionLabelColors): write the output of Histogram Hierarchy";
  }
  if (ids->GetNumberOfTuples() == 0)
  {
    return "no region is visible: there is nothing to export";
  }
  if (ids->GetNumberOfTuples() > 32767)
  {
    return "more than 32767 visible regions do not fit a 16-bit label map";
  }
  for (vtkIdType r = 0; r < ids->GetNumberOfTuples(); ++r)
  {
    gve::Segment s;
    s.label = static_cast<int>(r + 1);
    const int region = static_cast<int>(ids->GetTuple1(r));
    s.name = "Region " + std::to_string(region);
    colors->GetTuple(r, s.color.data());
    labelOfRegion[region] = s.label;
    segments.push_back(s);
  }
  return "";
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
  this->Placement.clear(); // (a failed write places nothing)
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
  std::vector<gve::Segment> segments;
  std::map<int, int> labelOfRegion;
  if (error.empty())
  {
    error = segmentsOf(image, segments, labelOfRegion);
  }

  // Every buffer the gather needs is allocated before the ranks agree:
  // a rank that ran out of memory after it would leave the others waiting
  // in a send or a receive (under MPI), or abort inside VTK's arrays.
  int whole[6];
  this->GetInputInformation()->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  if (image)
  {
    image->GetExtent(extent);
  }
  const std::int64_t largestPiece = communicator.allReduce(
    static_cast<std::int64_t>(image ? image->GetNumberOfPoints() : 0), gve::ReduceOp::Max);
  std::vector<short> labels, received;
  gve::LabelMap map;
  try
  {
    if (error.empty())
    {
      pieceLabels(image, labelOfRegion, labels, error);
    }
    if (error.empty() && rank == 0)
    {
      for (int a = 0; a < 3; ++a)
      {
        map.dims[a] = whole[2 * a + 1] - whole[2 * a] + 1;
      }
      map.labels.assign(static_cast<std::size_t>(map.dims[0]) * map.dims[1] * map.dims[2], 0);
      received.resize(ranks > 1 ? static_cast<std::size_t>(largestPiece) : 0);
    }
  }
  catch (const std::bad_alloc&)
  {
    const long long voxels = static_cast<long long>(whole[1] - whole[0] + 1) *
                             (whole[3] - whole[2] + 1) * (whole[5] - whole[4] + 1);
    error = "not enough memory to export the label map of " + std::to_string(voxels) + " voxels";
  }
  if (communicator.any(!error.empty()))
  {
    this->LastError = error.empty() ? "another rank could not export its piece" : error;
    vtkErrorMacro("Region label map not written: " << this->LastError << ".");
    return;
  }
  if (rank != 0)
  {
    controller->Send(extent, 6, 0, PieceTag);
    controller->Send(labels.data(), static_cast<vtkIdType>(labels.size()), 0, PieceTag + 1);
    return;
  }
  image->GetSpacing(map.spacing.data());
  const double* d = image->GetDirectionMatrix()->GetData();
  std::copy(d, d + 9, map.direction.begin());
  // NRRD's origin is the first voxel's position.
  image->TransformContinuousIndexToPhysicalPoint(whole[0], whole[2], whole[4], map.origin.data());
  if (!labels.empty())
  {
    place(map, whole, extent, labels.data());
  }
  for (int from = 1; from < ranks; ++from)
  {
    int e[6];
    controller->Receive(e, 6, from, PieceTag);
    controller->Receive(
      received.data(), static_cast<vtkIdType>(received.size()), from, PieceTag + 1);
    if (e[1] >= e[0] && e[3] >= e[2] && e[5] >= e[4])
    {
      place(map, whole, e, received.data());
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
