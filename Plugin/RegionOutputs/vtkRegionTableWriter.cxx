// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRegionTableWriter.h"

#include "ControllerCommunicator.h"

#include "AtomicFile.h"

#include "vtkCSVWriter.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <new>

vtkStandardNewMacro(vtkRegionTableWriter);

vtkRegionTableWriter::vtkRegionTableWriter() = default;
vtkRegionTableWriter::~vtkRegionTableWriter() = default;

vtkTypeBool vtkRegionTableWriter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    gve::vtkhelpers::requestThisRanksPiece(inputVector[0]->GetInformationObject(0));
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkRegionTableWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  return 1;
}

void vtkRegionTableWriter::WriteData()
{
  this->LastError.clear();
  if (gve::vtkhelpers::ControllerCommunicator().rank() != 0)
  {
    return; // the table is the first rank's
  }
  vtkTable* table = vtkTable::SafeDownCast(this->GetInput());
  const std::string& path = this->FileName;
  std::string error;
  if (path.empty())
  {
    error = "no file name";
  }
  else if (!table || table->GetNumberOfRows() == 0)
  {
    error = "the input has no rows: write Histogram Hierarchy's Regions output";
  }
  else if (this->Precision < 0 || this->Precision > 17)
  {
    error = "Precision must be 0 to 17, not " + std::to_string(this->Precision);
  }
  if (error.empty())
  {
    try
    {
      // A header and a line per row at the least.
      const auto least = static_cast<unsigned long long>(2 * (table->GetNumberOfRows() + 1));
      error = gve::writeFilesAtomically({ path },
        [&](std::size_t, const std::string& temporary) -> std::string
        {
          vtkNew<vtkCSVWriter> csv;
          csv->SetController(nullptr); // one process: this rank's whole table
          csv->SetPrecision(this->Precision);
          csv->SetUseScientificNotation(this->UseScientificNotation);
          csv->SetFieldDelimiter(this->FieldDelimiter.c_str());
          csv->SetAddMetaData(this->AddMetaData);
          csv->SetInputData(table);
          csv->SetFileName(temporary.c_str());
          if (!csv->Write() || csv->GetErrorCode() != 0)
          {
            return "the CSV writer failed (VTK error code " + std::to_string(csv->GetErrorCode()) +
                   ")";
          }
          return "";
        },
        { least });
    }
    catch (const std::bad_alloc&)
    {
      error = "not enough memory to write the table";
    }
  }
  if (!error.empty())
  {
    this->LastError = error;
    vtkErrorMacro("Region table not written: " << error << ".");
  }
}

void vtkRegionTableWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Precision: " << this->Precision << "\n";
}
