//VTK::System::Dec
// Slice polygons of vtkCurvilinearSliceMapper: P-Space position and C-Space texture coordinate.
in vec4 vertexMC;
in vec3 tcoordMC;
uniform mat4 MCDCMatrix;
out vec3 tc;
void main()
{
  tc = tcoordMC;
  gl_Position = MCDCMatrix * vertexMC;
}
