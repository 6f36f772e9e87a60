// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkHistogramHierarchy
 * @brief Classifies a volume through a hierarchy of 2D-histogram cells.
 *
 * Builds the 2D histogram of a scalar field against its gradient magnitude
 * (or any second point array), segments it into cells, joins the cells with
 * the weighted Kruskal of Ponciano et al. (2016) down to NumberOfRegions
 * regions and applies the user's exploration Operations (split, join,
 * delete, restore, color, opacity).
 *
 * Outputs: 0 the volume with RegionId, CellId and RegionColor (RGBA) point
 * arrays; 1 the histogram as a 2D image; 2 a table with one row per cell;
 * 3 the table of joins.
 *
 * Changing NumberOfRegions, Operations or anything else that only affects
 * the exploration reuses the cached histogram, cells and hierarchy and only
 * relabels the voxels. Under MPI, ranges and histograms are reduced over
 * all ranks, so each rank builds the same hierarchy; the ranks exchange the
 * voxel planes at their piece borders, so the gradients there equal the
 * serial ones.
 */
#pragma once

#include "vtkHistogramHierarchyModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <array>    // for std::array
#include <cstdint>  // for std::int32_t
#include <memory>   // for std::unique_ptr
#include <optional> // for std::optional
#include <string>   // for std::string
#include <vector>   // for std::vector

namespace gve
{
struct CheckedAnalysisSettings;
class Exploration;
struct Grid;
struct RegionStatistics;
struct StartAppearance;
struct ValueRange;
struct TransferSource;
struct WeightOptions;
}
class vtkDoubleArray;
class vtkIntArray;
class vtkStringArray;

class VTKHISTOGRAMHIERARCHY_EXPORT vtkHistogramHierarchy : public vtkImageAlgorithm
{
public:
  static vtkHistogramHierarchy* New();
  vtkTypeMacro(vtkHistogramHierarchy, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OutputPorts
  {
    VOLUME_PORT = 0,
    HISTOGRAM_PORT = 1,
    REGIONS_PORT = 2,
    HIERARCHY_PORT = 3
  };

  enum SecondAxisModes
  {
    GRADIENT_MAGNITUDE = 0,
    POINT_ARRAY = 1
  };

  enum HeightScales
  {
    LINEAR = 0,
    LOG = 1
  };

  // SmoothingSigma's documented domain, and every other analysis property's,
  // is checked by gve::checkAnalysisSettings (values outside are clamped
  // with a warning: state files and scripts bypass the GUI's checks).
  /// The Volume output's gradient magnitude array (16-bit: 0..65535 over the
  /// range held in the field array GradientMagnitudeRange, which runs from
  /// the steepest gradient down: gve::quantizedGradientSpan; real gradients
  /// stay below gve::RealGradientTop, the flattest next to it, and the
  /// values above mark the voxels of regions made by components and refine,
  /// see TransferImage.h).
  static constexpr const char* GradientArrayName = "GradientMagnitude";
  static constexpr const char* GradientRangeArrayName = "GradientMagnitudeRange";

  ///@{
  /// What the histogram is built from; changing these recomputes everything.
  /// The scalars are input array 0, the second attribute input array 1.
  void SetScalarsComponent(int component);
  vtkGetMacro(ScalarsComponent, int);
  void SetSecondAxis(int mode);
  vtkGetMacro(SecondAxis, int);
  void SetNumberOfBins(int nx, int ny);
  vtkGetVector2Macro(NumberOfBins, int);
  void SetHeightScale(int scale);
  vtkGetMacro(HeightScale, int);
  void SetSmoothingSigma(double sigma);
  vtkGetMacro(SmoothingSigma, double);
  void SetRepresentativeSaddle(int rule);
  vtkGetMacro(RepresentativeSaddle, int);
  void SetNoiseFraction(double fraction);
  vtkGetMacro(NoiseFraction, double);
  void SetNoisePeakCount(int count);
  vtkGetMacro(NoisePeakCount, int);
  void SetHierarchyRules(int rules);
  vtkGetMacro(HierarchyRules, int);
  void SetUseHeightFactor(bool use);
  vtkGetMacro(UseHeightFactor, bool);
  void SetUseAreaFactor(bool use);
  vtkGetMacro(UseAreaFactor, bool);
  void SetUseDistanceFactor(bool use);
  vtkGetMacro(UseDistanceFactor, bool);
  ///@}

  enum SaddleRules
  {
    LOWEST_SADDLE = 0, ///< the paper
    HIGHEST_SADDLE = 1 ///< topological persistence
  };

  enum HierarchyRuleSets
  {
    CUSTOM_RULES = 0, ///< the properties below (their defaults are measured)
    PAPER_RULES = 1   ///< exactly the paper: lowest saddle, all three factors, no noise tier
  };

  enum InitialOpacityModes
  {
    OPAQUE_REGIONS = 0, ///< the paper: every region visible at opacity 1
    SUGGESTED = 1,      ///< the k-cut, background hidden, depth cbrt(voxels) (gve::suggestStart)
    MATERIALS = 2 ///< materials kept from the background, chords, equal shares (gve::materialStart)
  };

  ///@{
  /// Exploration; changing these only relabels.
  /// k; below 1 is reported and taken as 1 (scripts and state files can set anything).
  vtkSetMacro(NumberOfRegions, int);
  vtkGetMacro(NumberOfRegions, int);
  vtkSetClampMacro(InitialOpacities, int, OPAQUE_REGIONS, MATERIALS);
  vtkGetMacro(InitialOpacities, int);
  /// Also write the per-voxel RGBA array RegionColor (4 bytes a voxel), for
  /// the "Flat regions" rendering; the default rendering, a 2D transfer
  /// function on the original scalars, does not need it.
  vtkSetMacro(OutputRegionColors, bool);
  vtkGetMacro(OutputRegionColors, bool);
  void AddOperation(const char* line);
  void ClearOperations();
  void SetOperations(const std::vector<std::string>& lines);
  int GetNumberOfOperations() const;
  const char* GetOperation(int index) const;
  /// A saved exploration's region map (lines of gve::formatRegionMap, as
  /// save_exploration writes them): its regions are found in this volume's
  /// histogram and take their looks before Operations apply (carry-over to
  /// another scan). Empty: none.
  void AddCarriedRegionsLine(const char* line);
  void ClearCarriedRegions();
  /// For inputs with time steps: carry the exploration from the step its
  /// operations were made on to every other step (gve::RegionFollower), so
  /// the same structures keep their looks while time changes. Off: the
  /// operations apply as written at every step.
  vtkSetMacro(FollowRegions, bool);
  vtkGetMacro(FollowRegions, bool);
  ///@}

  ///@{
  /// Temporarily emphasise regions (paper Sec. 8): while set, these visible
  /// regions are opaque in RegionColor and the other visible ones faint.
  /// Not part of the exploration state; changing it only relabels.
  void AddHighlightRegion(int region);
  void ClearHighlightRegions();
  ///@}

  /// The name of the scalars array the latest update read (the active
  /// scalars when Scalars names none): the GUI fills an empty Scalars with it.
  vtkGetStringMacro(ScalarsUsed);

  /// Messages of the operation lines the last update could not apply.
  vtkStringArray* GetOperationErrors();
  /// The line number (1-based, over the whole Operations list) of each of
  /// them, in the same order: the number as data, not text to parse.
  vtkIntArray* GetOperationErrorLines();
  // Beside OperationErrors, the Regions output's field data holds two
  // string arrays: RegionMap, the current regions as a region map
  // (gve::formatRegionMap lines, what an exploration file keeps to carry it
  // to another volume), and CarryOverReport, what the last carry-over
  // (CarriedRegions, or FollowRegions at a step other than the one the
  // operations were made on) could not find.

  ///@{
  /// Small summaries for client-side widgets (information-only properties,
  /// so they reach a remote client without fetching whole outputs; the
  /// per-bin data comes from the Histogram port, since ParaView saves every
  /// information property in state files).
  /// HistogramAxes: nx, ny, x origin, x bin width, y origin, y bin width,
  /// counted voxels. RegionSummary: per current region, in id order, the
  /// the values of gve::RegionSummaryRow (its layout: encodeRegionSummary,
  /// decodeRegionSummary), gve::HistogramAxesSummary likewise.
  vtkDoubleArray* GetHistogramAxes();
  vtkDoubleArray* GetRegionSummary();
  ///@}

  /// How often the histogram, cells and hierarchy were computed: exploration
  /// changes must leave it alone.
  int GetAnalysisCount() const;

#ifndef __VTK_WRAP__
  /// What a region 2D transfer function is built from after the latest
  /// update (histogram binning, rendered ranges, colour of every bin);
  /// invalid before the first successful update. Read by
  /// vtkRegionTransferFunction2D in the same process.
  const gve::TransferSource& GetTransferSource() const;
#endif
  /// Bumped whenever GetTransferSource() changes.
  vtkMTimeType GetTransferSourceTime() const;

protected:
  vtkHistogramHierarchy();
  ~vtkHistogramHierarchy() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int ScalarsComponent = -1;
  int SecondAxis = GRADIENT_MAGNITUDE;
  // The analysis defaults are gve::AnalysisSettings' (set in the
  // constructor): measured on 12 phantoms and 4 real CT/MRI volumes
  // (docs/exploration-quality.md); HierarchyRules = PAPER_RULES restores the paper.
  int NumberOfBins[2];
  int HeightScale;
  double SmoothingSigma;
  int HierarchyRules;
  int RepresentativeSaddle;
  double NoiseFraction;
  int NoisePeakCount;
  bool UseHeightFactor;
  bool UseAreaFactor;
  bool UseDistanceFactor;
  int NumberOfRegions = 6;
  int InitialOpacities = MATERIALS;
  bool OutputRegionColors = false;
  bool FollowRegions = true;
  char* ScalarsUsed = nullptr;
  vtkSetStringMacro(ScalarsUsed);

private:
  vtkHistogramHierarchy(const vtkHistogramHierarchy&) = delete;
  void operator=(const vtkHistogramHierarchy&) = delete;

  /// Marks the cached histogram and hierarchy stale.
  void AnalysisModified();

  struct Internals;
  struct Arrays;

  /// RequestData's body (RequestData turns std::bad_alloc into an error).
  int RunRequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  /// The stages of RequestData, in order.
  bool SelectArrays(vtkImageData* input, Arrays& arrays);
  vtkImageData* GrowPiece(
    vtkInformationVector** inputVector, vtkImageData* input, bool inputChanged, Arrays& arrays);
  bool Analyze(vtkInformationVector** inputVector, vtkImageData* input, const Arrays& arrays);
  gve::CheckedAnalysisSettings CheckedAnalysisProperties(const Arrays& arrays);
  void ReleaseLabels();
  void Explore(int rank, vtkImageData* input, const Arrays& arrays);
  std::vector<std::uint64_t> CountRunStarts(const std::vector<std::int32_t>& regionOfCell);
  std::optional<double> FollowedTime();
  void PrepareVoxelAccess(vtkImageData* input, const Arrays& arrays);
  void ShareVoxelPieces(vtkImageData* input, const Arrays& arrays, const std::string& refused);
  bool BinVoxels(const gve::Grid& grid, vtkDataArray* xArray, vtkDataArray* yArray,
    const gve::ValueRange& xr, const gve::ValueRange& yr, const bool integer[2], bool emptyPiece,
    const gve::CheckedAnalysisSettings& settings, std::int32_t* bins);
  bool BuildCells(vtkImageData* input, const gve::Grid& grid, vtkDataArray* xArray,
    const gve::CheckedAnalysisSettings& settings, std::int32_t* bins);
  void ReportTally(const Arrays& arrays);
  void MeasureCells(vtkImageData* input, const gve::Grid& grid, vtkDataArray* values);
  bool WriteVolume(vtkImageData* input, vtkImageData* source, vtkImageData* volume,
    vtkInformation* volumeInfo, bool analysed, bool cropToRequest);
  std::vector<gve::RegionStatistics> CurrentStatistics(vtkImageData* input, const Arrays& arrays);
  static void fillSummaries(Internals& in, const std::vector<gve::RegionStatistics>& statistics);
  std::unique_ptr<Internals> Internal;
};
