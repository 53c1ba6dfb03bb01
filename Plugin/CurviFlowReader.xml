<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- vtkCurviFlowReader: every size a file's header asks for is checked before anything is
         allocated (VTK's own readers allocate what a damaged header asks for and abort).
         The name sorts after ParaView's readers': vtkSMReaderFactory tries the readers of a
         file in the order of their names and paraview.simple.OpenDataFile takes the first
         that can read it, so loading the plugin changes no script's reader; the GUI offers
         this one beside ParaView's, and Python creates it as CurviFlowReader (its label). -->
    <SourceProxy name="zCurviFlowReader" class="vtkCurviFlowReader"
                 label="CurviFlow Reader">
      <Documentation short_help="Curvilinear flow data with every size the file asks for checked first."
                     long_help="Reads PLOT3D (a grid file with its solution file), VTK XML structured grids (.vts, .pvts, .vtm), CGNS structured zones, a .pvd series and a PLOT3D .p3d meta file as CurviFlow's input: the structured grids, with the velocity as the active point vectors.">
        The CurviFlow Reader reads the files curviflow-render reads, with the same checks: the
        sizes a header asks for are compared with the file's length and the memory guard before
        anything is allocated, so that a damaged or hostile file gives an error in the output
        window instead of ending ParaView. A PLOT3D grid file needs its solution file (Q File Name);
        further solution files make a Q-file series on the one grid. The velocity is the point
        (or cell) array Vectors ("": "Velocity", else the active vectors); PLOT3D's is
        momentum / density. Time series (.pvd, .p3d, a CGNS file with several times, a Q-file
        series) follow the animation time.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The data file (PLOT3D: the grid file).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="QFileName" label="Q File Name" command="SetQFileName"
                            number_of_elements="1" animateable="0" default_values="">
        <FileListDomain name="files"/>
        <Documentation>PLOT3D's solution file (empty for the other formats).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MoreQFileNames" label="More Q File Names" command="AddQFileName"
                            clean_command="RemoveAllQFileNames" repeat_command="1"
                            number_of_elements_per_command="1" animateable="0"
                            panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Documentation>Further PLOT3D solution files after Q File Name: a Q-file series.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="VectorsName" label="Vectors" command="SetVectorsName"
                            number_of_elements="1" animateable="0" default_values="">
        <Documentation>The velocity's array ("": "Velocity", else the active point vectors).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The series' times.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="xyz bin p3d cgns vts pvts vtm pvd"
                       file_description="CurviFlow curvilinear data (checked sizes)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
