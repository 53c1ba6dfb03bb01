// Pre-integrated classification, replacing //VTK::PreIntegration::Impl of vtkCurvilinearSliceFS
// (composite blending with vtkCurvilinearSliceMapper::PreIntegration): the slab from this slice
// to the next one away from the eye is classified by its front sample v and its back sample,
// the texture one slab further along the ray (slabBackTc).
// The table holds the slab's opacity (and, unless colouring by an array, its colour).
  {
    float back = texture(volumeTex, slabBackTc()).r;
    vec4 slab = texture(preIntegratedTex, preIntegratedCoordinate(normalised(v, scalarRange),
      normalised(back, scalarRange)));
    c.a = slab.a;
    if (colorByArray == 0)
    {
      c.rgb = slab.rgb;
    }
  }
