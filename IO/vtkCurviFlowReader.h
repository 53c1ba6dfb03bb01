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
 *
 * **Time series** (issue 27): a FileName ending in .pvd is ParaView's collection file
 * (`<VTKFile type="Collection"><Collection><DataSet timestep="t" file="..."/>...`), each
 * DataSet one time step: a .vts, .pvts or .vtm file (a relative path is relative to the .pvd's
 * folder), read as above. RequestInformation parses the .pvd and publishes TIME_STEPS (in the
 * order written, which must be strictly increasing) and TIME_RANGE; a series of one step has
 * one time value. RequestData reads the one step at UPDATE_TIME_STEP (the last step whose time
 * is at or below the request, within a millionth of the smallest spacing; the first step for
 * an earlier time or no request), and only that step's file, and sets the output's
 * DATA_TIME_STEP to its time. Its blocks must match step 0's: the same number of datasets, each
 * of the same grid dimensions (step 0's are taken from its header, .vtm: from its data, once;
 * not compared when step 0 cannot be read). Errors name the step (its index, time and file):
 * a missing or unreadable step file fails that request only (the other steps stay readable);
 * blocks unlike step 0's; an empty or malformed .pvd, one without DataSet entries, an entry
 * without a finite timestep or a file, or times not strictly increasing (naming both entries)
 * fail RequestInformation. QFileName must be empty with a .pvd.
 *
 * A FileName ending in .p3d is a PLOT3D meta file (a JSON list of grid and solution files with
 * their times, read by VTK's vtkPlot3DMetaReader; a moving grid lists a grid file per time):
 * its times are published as above and each request reads the step at UPDATE_TIME_STEP. The
 * velocity is function 200 when the file lists it ("functions": [200]), else momentum / density.
 * A PLOT3D grid file with two or more solution files (QFileName, then AddQFileName) is a
 * Q-file series in the same way (vtkMultiBlockPLOT3DReader's file series), with VTK's times: an
 * Overflow solution's header time, else the file's index (0, 1, 2, ...: VTK does not trust a
 * plain Q file's time header); a .p3d meta file gives such a series other times. A .cgns file
 * with two or more times (BaseIterativeData's TimeValues, the steps' solutions named by
 * ZoneIterativeData's FlowSolutionPointers, a moving grid's coordinates by its
 * GridCoordinatesPointers, all read by vtkCGNSReader) is a series in the same way.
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
  /// Further PLOT3D solution files after QFileName: a Q-file series on the one grid
  /// (vtkMultiBlockPLOT3DReader's file series; its times: see the class comment).
  void AddQFileName(const char* name);
  void RemoveAllQFileNames();
  int GetNumberOfQFileNames() const { return static_cast<int>(this->MoreQFileNames.size()); }
  const char* GetQFileName(int index) const;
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

  /// 1 when @p name is a file of a type this reader reads (by its extension; any other: a file
  /// whose header reads as PLOT3D), else 0: ParaView's reader factory asks.
  int CanReadFile(const char* name);

  /// Why the last request failed ("" when it did not).
  const char* GetLastError() const { return this->LastError.c_str(); }

  ///@{
  /// A .pvd series' number of time steps and their times, in order, after UpdateInformation
  /// (0 and none for other files, or when the .pvd could not be parsed).
  int GetNumberOfTimeSteps() { return static_cast<int>(this->Series.size()); }
  std::vector<double> GetTimeSteps();
  ///@}

protected:
  vtkCurviFlowReader();
  ~vtkCurviFlowReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The data object of @p path (PLOT3D with @p qPath), or nullptr (with LastError).
  vtkSmartPointer<vtkDataObject> ReadFile(const std::string& path, const std::string& qPath);
  /// The kept blocks of @p data (read from @p path) into @p output; 0 (with LastError) when
  /// one cannot be advected.
  int CollectBlocks(vtkDataObject* data, const std::string& path, vtkMultiBlockDataSet* output);
  /// Fails the request with @p error (prefixed with StepContext when set).
  int Fail(const std::string& error);

  /// One step of a .pvd series: its time and its file (absolute).
  struct SeriesStep
  {
    double Time;
    std::string File;
  };
  /// Parses the .pvd FileName into Series; "" or why it cannot be read.
  std::string ParseSeries();
  /// The index of the step read for time @p t.
  int SeriesIndex(double t) const;
  /// Reads series step @p index into @p output (and checks it against step 0).
  int ReadSeriesStep(int index, vtkMultiBlockDataSet* output);
  /// Why the grids of @p data, step @p index, differ from step 0's ("" when they do not or
  /// cannot be compared); step 0's data (@p index 0) is remembered.
  std::string CompareWithStepZero(vtkDataObject* data, int index);

  std::string FileName;
  std::string QFileName;
  std::vector<std::string> MoreQFileNames;
  std::string VectorsName;
  std::vector<int> Blocks;
  std::string LastError;
  std::vector<SeriesStep> Series;
  /// The reader of a file that stores its own times: a .p3d's vtkPlot3DMetaReader, or a
  /// .cgns' vtkCGNSReader when the file has two or more times; nullptr otherwise.
  vtkSmartPointer<vtkAlgorithm> TimeReader;
  /// Publishes a .p3d's, a .cgns' or a Q-file series' times (RequestInformation); 0 with an
  /// error when a file cannot be read.
  int TimeReaderInformation(vtkInformation* outInfo);
  /// The reader TimeReaderInformation uses, configured for the files; nullptr (with LastError)
  /// when a file is missing.
  vtkSmartPointer<vtkAlgorithm> NewTimeReader();
  /// Reads the step at @p t of the TimeReader's file into @p output.
  int ReadTimeReaderStep(double t, vtkMultiBlockDataSet* output);
  /// "step 3 (t = 1.5, file ...)" while a series step is read, else "".
  std::string StepContext;
  /// Step 0's grid dimensions (one per dataset) and the file and time stamp they are from.
  std::vector<std::vector<int>> StepZeroDimensions;
  std::string StepZeroKey;

private:
  vtkCurviFlowReader(const vtkCurviFlowReader&) = delete;
  void operator=(const vtkCurviFlowReader&) = delete;
};

#endif
