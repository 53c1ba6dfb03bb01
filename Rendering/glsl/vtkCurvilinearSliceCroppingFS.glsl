// Cropping, replacing //VTK::Cropping::Impl of vtkCurvilinearSliceFS when the mapper crops
// (a shader that may discard loses the early depth test, so it is compiled in only then): the
// region r = ix + 3 iy + 9 iz of the fragment (model coordinates against the region planes)
// must be kept by croppingFlags.
  int r = region(positionMC.x, croppingPlanes[0], croppingPlanes[1]) +
    3 * region(positionMC.y, croppingPlanes[2], croppingPlanes[3]) +
    9 * region(positionMC.z, croppingPlanes[4], croppingPlanes[5]);
  if ((croppingFlags & (1 << r)) == 0)
  {
    discard;
  }
