// Clipping planes, replacing //VTK::Clipping::Impl of vtkCurvilinearSliceFS when the mapper has
// clipping planes (vtkAbstractMapper::AddClippingPlane; compiled in only then, as a shader
// that may discard loses the early depth test): a fragment on the negative side of a plane
// (model coordinates, normal towards what is kept) is dropped.
  for (int p = 0; p < numberOfClippingPlanes; ++p)
  {
    if (dot(clippingPlanes[p], vec4(positionMC, 1.0)) < 0.0)
    {
      discard;
    }
  }
