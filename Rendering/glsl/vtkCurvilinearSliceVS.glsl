//VTK::System::Dec
// Slice polygons of vtkCurvilinearSliceMapper: P-Space position, texture coordinate in the
// volume atlas and (colouring by a grid array) in the colour atlas.
in vec4 vertexMC;
in vec3 tcoordMC;
in vec3 ccoordMC;
uniform mat4 MCDCMatrix;
uniform mat4 MCVCMatrix;
out vec3 tc;
out vec3 positionVC; // view coordinates: the camera at the origin, looking down -z
out vec3 cc;
out vec3 positionMC;
void main()
{
  tc = tcoordMC;
  cc = ccoordMC;
  positionMC = vertexMC.xyz;
  positionVC = (MCVCMatrix * vertexMC).xyz;
  gl_Position = MCDCMatrix * vertexMC;
}
