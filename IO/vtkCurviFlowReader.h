// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurviFlowReader
 * @brief   a curvilinear data set as CurviFlow's input: the structured grids of a file, with
 *          the velocity as the active point vectors
 *
 * Reads FileName by its extension (case-insensitive): .vts, .pvts, .vtm (structured grids),
 * .cgns (every structured zone of every base, vtkCGNSReader); with a QFileName, FileName is a
 * PLOT3D grid file and QFileName its solution (formats auto-detected, single or multi-grid,
 * the velocity momentum / density: vtkMultiBlockPLOT3DReader's function 200). The output is a
 * flat vtkMultiBlockDataSet of the file's structured grids in traversal order (only those of
 * Blocks, when given), each a shallow copy whose point data holds the velocity VectorsName
 * ("", the default: "Velocity", else the active point vectors) as the active vectors: a point
 * array, or a cell array moved to the points (vtkCellDataToPointData, the average of the cells
 * around each node). vtkCurviFlowPipeline takes the output as it is (one block: that grid).
 *
 * A request fails with an error (and GetLastError() for programs' messages) for a missing or
 * unreadable file, an unknown extension, a block that is not a structured grid or has no cell,
 * a missing or non-3-component velocity, and a block index out of range.
 */
#ifndef vtkCurviFlowReader_h
#define vtkCurviFlowReader_h

#include "CurviFlowIOModule.h" // for export macro
#include "vtkMultiBlockDataSetAlgorithm.h"
#include "vtkSmartPointer.h" // for the file's data

#include <string> // for names
#include <vector> // for the blocks

class CURVIFLOWIO_EXPORT vtkCurviFlowReader : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkCurviFlowReader* New();
  vtkTypeMacro(vtkCurviFlowReader, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The data file (with QFileName: PLOT3D's grid file) and PLOT3D's solution file.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  vtkSetStdStringFromCharMacro(QFileName);
  vtkGetCharFromStdStringMacro(QFileName);
  ///@}

  ///@{
  /// The velocity's name ("": "Velocity", else the active point vectors).
  vtkSetStdStringFromCharMacro(VectorsName);
  vtkGetCharFromStdStringMacro(VectorsName);
  ///@}

  ///@{
  /// The blocks kept, by index in traversal order (none, the default: all). SetBlockList takes
  /// them as text ("0,2,3", or "" or "all" for all); false (nothing changed) for anything else.
  void SetBlocks(const std::vector<int>& blocks);
  const std::vector<int>& GetBlocks() const { return this->Blocks; }
  bool SetBlockList(const std::string& text);
  ///@}

  /// Why the last request failed ("" when it did not).
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkCurviFlowReader();
  ~vtkCurviFlowReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The file's data object, or nullptr (with LastError).
  vtkSmartPointer<vtkDataObject> ReadFile();
  /// Fails the request with @p error.
  int Fail(const std::string& error);

  std::string FileName;
  std::string QFileName;
  std::string VectorsName;
  std::vector<int> Blocks;
  std::string LastError;

private:
  vtkCurviFlowReader(const vtkCurviFlowReader&) = delete;
  void operator=(const vtkCurviFlowReader&) = delete;
};

#endif
