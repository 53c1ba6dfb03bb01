# Tests outside the VTK module test harness: Python checks of the wrapped modules.
include("${PROJECT_SOURCE_DIR}/CMake/CurviFlowOutputTest.cmake")
if (CURVIFLOW_PYTHON_PACKAGE_DIR)
  set(CURVIFLOW_PYTHON_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH
    "Python interpreter that has Debian's vtkmodules (python3-vtk9)")
  add_test(NAME CurviFlow::Python-TestCSpaceResample
    COMMAND "${CURVIFLOW_PYTHON_EXECUTABLE}"
      "${PROJECT_SOURCE_DIR}/Filters/Testing/Python/TestCSpaceResample.py")
  set_tests_properties(CurviFlow::Python-TestCSpaceResample PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CURVIFLOW_PYTHON_PACKAGE_DIR};CURVIFLOW_DATA_DIR=${CURVIFLOW_DATA_DIR}"
    LABELS "CurviFlow::Python")
  add_test(NAME CurviFlow::Python-TestSliceMapper
    COMMAND "${CURVIFLOW_PYTHON_EXECUTABLE}"
      "${PROJECT_SOURCE_DIR}/Rendering/Testing/Python/TestSliceMapper.py")
  set_tests_properties(CurviFlow::Python-TestSliceMapper PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CURVIFLOW_PYTHON_PACKAGE_DIR}"
    LABELS "CurviFlow::Python")
  # Every PrintSelf prints every property its class's header declares (issue 26, item 6):
  # judged by the exit code (1 names the missing properties; 125: no class could be created).
  add_test(NAME CurviFlow::Python-TestPrintSelf
    COMMAND "${CURVIFLOW_PYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Testing/TestPrintSelf.py"
      "${PROJECT_SOURCE_DIR}")
  set_tests_properties(CurviFlow::Python-TestPrintSelf PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CURVIFLOW_PYTHON_PACKAGE_DIR}"
    SKIP_RETURN_CODE 125 LABELS "CurviFlow::Python")
endif ()

# The ParaView representation's XML defaults are vtkCurviFlowPipeline's (or named exceptions).
if (CURVIFLOW_PYTHON_PACKAGE_DIR)
  add_test(NAME CurviFlow::Python-TestRepresentationDefaults
    COMMAND "${CURVIFLOW_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestRepresentationDefaults.py"
      "${PROJECT_SOURCE_DIR}/Plugin/CurviFlowRepresentation.xml")
  set_tests_properties(CurviFlow::Python-TestRepresentationDefaults PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CURVIFLOW_PYTHON_PACKAGE_DIR}" LABELS "CurviFlow::Python")
endif ()

# The library's reader of the data files: CGNS against .vtm, cell data, .pvts pieces, bad files.
add_executable(TestDataInput TestDataInput.cxx)
target_include_directories(TestDataInput PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Include")
target_link_libraries(TestDataInput PRIVATE CurviFlow::Filters CurviFlow::IO VTK::IOCGNSReader VTK::cgns
  VTK::IOXML VTK::IOParallelXML VTK::FiltersCore)
vtk_module_autoinit(TARGETS TestDataInput MODULES CurviFlow::Filters VTK::IOCGNSReader VTK::IOXML)
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary/data-input")
add_test(NAME CurviFlow::Example-data-input
  COMMAND TestDataInput "${CMAKE_BINARY_DIR}/Testing/Temporary/data-input" "${CURVIFLOW_DATA_DIR}")
set_tests_properties(CurviFlow::Example-data-input PROPERTIES LABELS "CurviFlow::Examples"
  FIXTURES_SETUP data-input-files)

# The reader on a .pvd time series written by curviflow-series' writer (issue 27): times, the
# step at a time, one file read per step, steps unlike step 0, bad .pvd files.
add_executable(TestSeriesReader TestSeriesReader.cxx)
target_include_directories(TestSeriesReader PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Include"
  "${PROJECT_SOURCE_DIR}/Examples")
target_link_libraries(TestSeriesReader PRIVATE CurviFlow::Filters CurviFlow::IO VTK::IOXML
  VTK::vtksys VTK::cgns)
vtk_module_autoinit(TARGETS TestSeriesReader MODULES CurviFlow::Filters VTK::IOXML)
add_test(NAME CurviFlow::Example-series-reader
  COMMAND TestSeriesReader "${CMAKE_BINARY_DIR}/Testing/Temporary/series-reader")
# (A missing step must fail the unsteady chain, not hang it: TIMEOUT.)
set_tests_properties(CurviFlow::Example-series-reader PROPERTIES LABELS "CurviFlow::Examples"
  TIMEOUT 120 FIXTURES_SETUP curviflow-series-files)
# curviflow-render on a PLOT3D Q-file series (the reader test's files, a pattern the program
# expands): advected through VTK's index times 0 to 4.
set(series_files "${CMAKE_BINARY_DIR}/Testing/Temporary/series-reader")
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-render-q-series
  COMMAND curviflow-render --xyz "${series_files}/gyre-p3d_0000.xyz"
    --q "${series_files}/gyre-p3d_*.q" --factor 1 --size 160 120
    --out "${CMAKE_BINARY_DIR}/Testing/Temporary/q-series"
  MATCH "unsteady: +5 stored steps in \\[0, 4\\]; advected 0 -> 4 in [0-9]+ steps"
  FAIL "rror" LABELS "CurviFlow::Examples")
set_tests_properties(CurviFlow::Example-curviflow-render-q-series PROPERTIES
  FIXTURES_REQUIRED curviflow-series-files)
# curviflow-series writes its series and says so; an output it cannot write is an error.
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-series
  COMMAND curviflow-series --case vortex-street --dims 9 17 2 --steps 3 --spacing 0.25
    --out "${CMAKE_BINARY_DIR}/Testing/Temporary/curviflow-series/street.pvd"
  MATCH "wrote: [^\n]*/street.pvd: 3 steps of vortex-street \\(9 x 17 x 2 nodes\\), t = 0 to 0.5 \\(period 5\\)"
  FAIL "rror" LABELS "CurviFlow::Examples")
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-series-unwritable
  COMMAND curviflow-series --case double-gyre --dims 5 4 2 --steps 2
    --out "${CMAKE_BINARY_DIR}/CMakeCache.txt/series/gyre.pvd"
  MATCH "curviflow-series: error: cannot create the folder [^\n]*CMakeCache.txt/series" EXIT_CODE 1
  LABELS "CurviFlow::Examples")
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-series-cgns
  COMMAND curviflow-series --case rotating-grid --dims 5 9 2 --steps 3
    --out "${CMAKE_BINARY_DIR}/Testing/Temporary/curviflow-series/turn.cgns"
  MATCH "wrote: [^\n]*/turn.cgns: 3 steps of rotating-grid \\(5 x 9 x 2 nodes\\), t = 0 to 1"
  FAIL "rror" LABELS "CurviFlow::Examples")
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-series-cgns-unwritable
  COMMAND curviflow-series --case double-gyre --dims 5 4 2 --steps 2 --out /proc/gyre.cgns
  MATCH "curviflow-series: error: cannot write /proc/gyre.cgns \\(cgio_open_file" EXIT_CODE 1
  LABELS "CurviFlow::Examples")
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-series-bad-option
  COMMAND curviflow-series --case double-gyre --dims 1 4 2 --out x.pvd
  MATCH "--dims takes 3 integers in \\[2, 100000\\], not '1'" EXIT_CODE 2
  LABELS "CurviFlow::Examples")

# The plain VTK Python example on every format it reads (the files above, ../shared/data).
if (CURVIFLOW_PYTHON_PACKAGE_DIR)
  add_test(NAME CurviFlow::Example-python-picture
    COMMAND "${CURVIFLOW_PYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Testing/TestPythonPicture.py"
      "${PROJECT_SOURCE_DIR}/Examples/Python/curviflow_picture.py" "${CURVIFLOW_DATA_DIR}"
      "${CMAKE_BINARY_DIR}/Testing/Temporary/data-input"
      "${CMAKE_BINARY_DIR}/Testing/Temporary/python-picture")
  set_tests_properties(CurviFlow::Example-python-picture PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CURVIFLOW_PYTHON_PACKAGE_DIR}" FIXTURES_REQUIRED data-input-files
    SKIP_RETURN_CODE 125 LABELS "CurviFlow::Examples")
endif ()

# --save-textures: the textures and the grid with the texture at its nodes, read back.
if (CURVIFLOW_PYTHON_PACKAGE_DIR)
  add_test(NAME CurviFlow::Example-curviflow-render-save-textures
    COMMAND "${CURVIFLOW_PYTHON_EXECUTABLE}"
      "${PROJECT_SOURCE_DIR}/Examples/Testing/TestSaveTextures.py" $<TARGET_FILE:curviflow-render>
      "${CMAKE_BINARY_DIR}/Testing/Temporary/save-textures" "${CURVIFLOW_DATA_DIR}")
  set_tests_properties(CurviFlow::Example-curviflow-render-save-textures PROPERTIES
    SKIP_RETURN_CODE 125 LABELS "CurviFlow::Examples")
endif ()

# The defaults on a grid of the kind that broke them (the synthetic delta wing, graded 1e4 : 1,
# a singular apex line): the view, the run in body lengths, the animation, a rake's reach and
# winding against vtkStreamTracer.
if (CURVIFLOW_PYTHON_PACKAGE_DIR)
  add_test(NAME CurviFlow::Example-curviflow-render-delta-wing
    COMMAND "${CURVIFLOW_PYTHON_EXECUTABLE}"
      "${PROJECT_SOURCE_DIR}/Examples/Testing/TestDeltaWingDefaults.py" $<TARGET_FILE:curviflow-render>
      "${CMAKE_BINARY_DIR}/Testing/Temporary/delta-wing")
  set_tests_properties(CurviFlow::Example-curviflow-render-delta-wing PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CURVIFLOW_PYTHON_PACKAGE_DIR}"
    SKIP_RETURN_CODE 125 LABELS "CurviFlow::Examples")
endif ()

# Four curviflow-render runs at once under one X server give the lone run's picture byte for
# byte: the texture's size within the time budget (2 s: it binds) and the backend follow a
# rule, not timings under the load.
if (CURVIFLOW_PYTHON_EXECUTABLE)
  add_test(NAME CurviFlow::Example-curviflow-render-same-picture-under-load
    COMMAND "${CURVIFLOW_PYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Testing/TestConcurrentRuns.py"
      "${CMAKE_BINARY_DIR}/Testing/Temporary/same-picture" 4 curviflow.png --
      $<TARGET_FILE:curviflow-render> --size 200 150 --steps 24 --time-budget 2 --out @OUT@)
  set_tests_properties(CurviFlow::Example-curviflow-render-same-picture-under-load PROPERTIES
    SKIP_RETURN_CODE 125 LABELS "CurviFlow::Examples" TIMEOUT 600)
endif ()

# The readers' paths under seeded byte flips and truncations of real files (PLOT3D grid and
# solution files, a .vts, a .vtm, an unsteady CGNS file): no read ends in a signal or hangs
# (Testing/TestReaderFuzz.py).
if (CURVIFLOW_PYTHON_PACKAGE_DIR)
  add_test(NAME CurviFlow::Example-reader-fuzz
    COMMAND "${CURVIFLOW_PYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Testing/TestReaderFuzz.py"
      "${CURVIFLOW_DATA_DIR}" "${CMAKE_BINARY_DIR}/Testing/Temporary/reader-fuzz" 56
      $<TARGET_FILE:curviflow-series>)
  set_tests_properties(CurviFlow::Example-reader-fuzz PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CURVIFLOW_PYTHON_PACKAGE_DIR}" SKIP_RETURN_CODE 125
    LABELS "CurviFlow::Examples" TIMEOUT 600)
endif ()

# Writes that cannot complete leave no partial file under a final name: SIGINT during the
# advection, SIGTERM while frames and a movie are written; a full disk and a read-only folder
# (a small tmpfs: skipped where it cannot be mounted).
if (CURVIFLOW_PYTHON_PACKAGE_DIR)
  foreach (part IN ITEMS signals disk)
    add_test(NAME CurviFlow::Example-curviflow-render-unfinished-writes-${part}
      COMMAND "${CURVIFLOW_PYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Testing/TestUnfinishedWrites.py"
        $<TARGET_FILE:curviflow-render> "${CMAKE_BINARY_DIR}/Testing/Temporary/unfinished-${part}"
        ${part})
    set_tests_properties(CurviFlow::Example-curviflow-render-unfinished-writes-${part} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CURVIFLOW_PYTHON_PACKAGE_DIR}" SKIP_RETURN_CODE 125
      LABELS "CurviFlow::Examples" TIMEOUT 300)
  endforeach ()
endif ()

# --backend auto takes the nominally faster backend for a still picture and says which ran and why;
# --backend cpu runs the CPU path.
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-render-backend-auto
  COMMAND curviflow-render --size 160 120 --steps 8 --out "${CMAKE_BINARY_DIR}/Testing/Temporary/backend-auto"
  MATCH "on the (CPU|GPU) \\(auto: nominally [0-9.e+]+ ns per texel-step over [0-9]+ steps on the CPU, ([0-9.e+]+ ns and [0-9.e+]+ ms a step on the (software rasteriser|GPU) [^)]*|no usable GPU)\\)"
  LABELS "CurviFlow::Examples")
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-render-backend-cpu
  COMMAND curviflow-render --size 160 120 --steps 8 --backend cpu --frames 2 --out "${CMAKE_BINARY_DIR}/Testing/Temporary/backend-cpu"
  MATCH "on the CPU, dye at P-Space seeds" FAIL "ERR\\||rror|cannot"
  LABELS "CurviFlow::Examples")

# --mode reference: the exact picture (the CPU ray caster), under a parallel camera.
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-render-reference
  COMMAND curviflow-render --mode reference --parallel --size 120 90 --steps 4 --factor 1
    --out "${CMAKE_BINARY_DIR}/Testing/Temporary/reference"
  MATCH "slicing: +reference, [^\n]*exact: ray-cast point samples on the slice planes"
  FAIL "ERR\\||rror"
  LABELS "CurviFlow::Examples")

# --mode adaptive: the clusters, the bound reached, and a frame-time target's trial frames.
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-render-adaptive
  COMMAND curviflow-render --mode adaptive --tau 2 --frame-time 0.5 --size 160 120 --steps 4
    --out "${CMAKE_BINARY_DIR}/Testing/Temporary/adaptive"
  MATCH "slicing: +adaptive tau [0-9.e+-]+ px \\(chosen for 0.5[0-9]* s a frame after [0-9]+ trial frames: [0-9.e+-]+ s\\): [0-9]+ clusters, every grid node within [0-9.e+-]+ px of where per cell draws it"
  FAIL "ERR\\||rror"
  LABELS "CurviFlow::Examples")

# The main job on its embedded default case: it runs and writes its picture and report.
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-render
  COMMAND curviflow-render --size 200 150 --steps 40 --out "${CMAKE_BINARY_DIR}/Testing/Temporary/curviflow-render"
  MATCH "wrote: +[^ ]*/curviflow.png"
  FAIL "ERR\\||rror"
  LABELS "CurviFlow::Examples")

# The bad-input catalogue (issue 14): the library from Python and both programs, every case
# with its expected message, a non-zero exit and no "wrote:" (values out of range are named
# with their range, not clamped; numbers that are not numbers are named; unwritable outputs
# are errors; grids without volume are errors; a grid translated by 1e8 renders as at the
# origin).
if (CURVIFLOW_PYTHON_PACKAGE_DIR)
  add_test(NAME CurviFlow::Example-bad-input-catalogue
    COMMAND "${CURVIFLOW_PYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Testing/TestBadInputCatalogue.py"
      $<TARGET_FILE:curviflow-render>
      "${CMAKE_BINARY_DIR}/Testing/Temporary/bad-input-catalogue")
  set_tests_properties(CurviFlow::Example-bad-input-catalogue PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CURVIFLOW_PYTHON_PACKAGE_DIR}" LABELS "CurviFlow::Examples")
endif ()
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-render-rake-outside
  COMMAND curviflow-render --mode PERCELL --rake 50 50 50 60 60 60 --steps 2 --size 64 48
    --out "${CMAKE_BINARY_DIR}/Testing/Temporary/curviflow-render-rake-outside"
  MATCH "the seeds lie entirely outside the grid" EXIT_CODE 1 LABELS "CurviFlow::Examples")
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-render-factor-over-budget
  COMMAND curviflow-render --factor 60 --steps 2 --size 64 48
    --out "${CMAKE_BINARY_DIR}/Testing/Temporary/curviflow-render-factor-over-budget"
  MATCH "above the memory budget of 512 MiB.*a sampling factor of 60 exceeds the memory budget" EXIT_CODE 1
  LABELS "CurviFlow::Examples")
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-render-grid-over-budget
  COMMAND curviflow-render --memory-budget 1 --steps 2 --size 64 48
    --out "${CMAKE_BINARY_DIR}/Testing/Temporary/curviflow-render-grid-over-budget"
  MATCH "One texel per grid node already needs 28809 texels" EXIT_CODE 1
  LABELS "CurviFlow::Examples")
# The default sizes the texture from the screen and says so, here within a 16 MiB budget.
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-render-screen-size
  COMMAND curviflow-render --size 400 300 --steps 4 --time-budget 0 --memory-budget 16
    --out "${CMAKE_BINARY_DIR}/Testing/Temporary/curviflow-render-screen-size"
  MATCH "texture size: +factors [0-9.]+ x [0-9.]+ x [0-9.]+ texels per cell, [0-9.]+ MiB of textures \\(budget 16 MiB\\); from the screen: cells of [0-9.]+ x [0-9.]+ x [0-9.]+ px \\(90th percentile of the edges\\), 1 px per texel, scaled down to the memory budget"
  FAIL "ERR\\||rror"
  LABELS "CurviFlow::Examples")
# --interactive: a window on the display to orbit in, the flow moving (closed after 1 s, its
# last frame written), and a clear refusal without a display.
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-render-interactive
  COMMAND curviflow-render --interactive --exit-after 1 --steps 4 --size 160 120 --samples 32
    --time-budget 1 --out "${CMAKE_BINARY_DIR}/Testing/Temporary/curviflow-render-interactive"
  MATCH "interactive: +[1-9][0-9]* frames drawn[^\n]*\nwrote: +[^\n]*interactive-last\\.png"
  FAIL "ERR\\||rror" LABELS "CurviFlow::Examples")
curviflow_add_output_test(NAME CurviFlow::Example-curviflow-render-interactive-no-display
  COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY $<TARGET_FILE:curviflow-render> --interactive
  MATCH "--interactive needs a display" EXIT_CODE 2 LABELS "CurviFlow::Examples")
# Without a display at all: a message and exit 1 (VTK's X window would abort the process).
add_test(NAME CurviFlow::Example-curviflow-render-no-display
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/TestNoDisplay.sh" $<TARGET_FILE:curviflow-render>
    "${CMAKE_BINARY_DIR}/Testing/Temporary/no-display")
set_tests_properties(CurviFlow::Example-curviflow-render-no-display PROPERTIES
  LABELS "CurviFlow::Examples")
# Under an X server of its own that resets when its last client leaves (xvfb-run without
# -noreset), the main job runs 5 times in a row without losing its display: it opens one
# window and hands it to every stage.
find_program(CURVIFLOW_XVFB_RUN xvfb-run)
if (CURVIFLOW_XVFB_RUN)
  curviflow_add_output_test(NAME CurviFlow::Example-curviflow-render-xvfb-reset
    COMMAND sh -c "for i in 1 2 3 4 5; do '${CURVIFLOW_XVFB_RUN}' -a -s '-screen 0 640x480x24' \
      '$<TARGET_FILE:curviflow-render>' --size 120 90 --steps 4 --time-budget 1 --samples 32 \
      --out '${CMAKE_BINARY_DIR}/Testing/Temporary/curviflow-render-xvfb-reset' || exit 1; \
      done; echo all 5 runs wrote their picture"
    MATCH "all 5 runs wrote their picture" LABELS "CurviFlow::Examples")
  # Rendering processes starting while others exit, on one such server: none refused.
  add_test(NAME CurviFlow::Example-xvfb-reset-race
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/TestDisplayReset.sh" "${CURVIFLOW_XVFB_RUN}"
      $<TARGET_FILE:CurviFlowRenderingCxxTests>
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")
  set_tests_properties(CurviFlow::Example-xvfb-reset-race PROPERTIES
    LABELS "CurviFlow::Examples")
endif ()

# The main job with nothing but a data file, on every real data set: a picture that shows and
# moves the flow (skipped without ../shared/data).
if (CURVIFLOW_PYTHON_PACKAGE_DIR)
  add_test(NAME CurviFlow::Example-curviflow-render-real-data
    COMMAND "${CURVIFLOW_PYTHON_EXECUTABLE}"
      "${PROJECT_SOURCE_DIR}/Examples/Testing/TestRenderRealData.py"
      $<TARGET_FILE:curviflow-render> "${CURVIFLOW_DATA_DIR}"
      "${CMAKE_BINARY_DIR}/Testing/Temporary/render-real-data")
  set_tests_properties(CurviFlow::Example-curviflow-render-real-data PROPERTIES
    SKIP_RETURN_CODE 125 LABELS "CurviFlow::Examples")
endif ()

# The install tree: an installed program runs (RPATH), and a project outside this tree finds
# the package (find_package(curviflow)), builds against its targets and runs.
add_test(NAME CurviFlow::Example-install-consumer
  COMMAND sh "${PROJECT_SOURCE_DIR}/Testing/Consumer/run-consumer.sh" "${CMAKE_BINARY_DIR}"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/install-consumer" "${CMAKE_COMMAND}")
set_tests_properties(CurviFlow::Example-install-consumer PROPERTIES LABELS "CurviFlow::Examples")

# The size rules of the code (no file over 800 lines, no function over 120): a failing check
# names each offender.
find_package(Python3 COMPONENTS Interpreter)
if (Python3_Interpreter_FOUND)
  add_test(NAME CurviFlow::CodeSize
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Utilities/check-code-size.py")
  set_tests_properties(CurviFlow::CodeSize PROPERTIES LABELS "CurviFlow::Style")
endif ()
