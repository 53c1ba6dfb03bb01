// Pre-integrated classification, replacing //VTK::PreIntegration::Impl of vtkCurvilinearSliceFS
// (composite blending with vtkCurvilinearSliceMapper::PreIntegration): the slab from this slice
// to the next one away from the eye is classified by its front sample v and its back sample,
// the texture one slab further along the ray. The C-Space step of that P-Space step dMC comes
// from the rows of M^-1 (basisTex0..2, scaled for one-texel differences: 2 rows . dMC texels).
// The table holds the slab's opacity (and, unless colouring by an array, its colour).
  {
    vec3 toBackVC = perspective != 0 ? normalize(positionVC) : vec3(0.0, 0.0, -1.0);
    vec3 dirMC = normalize(transpose(normalMatrixMCVC) * toBackVC);
    float along = max(abs(dot(dirMC, planeNormalMC)), 1e-3);
    vec3 dMC = dirMC * (sliceSpacing / along);
    vec3 steps = 2.0 * vec3(dot(texture(basisTex0, tc).rgb, dMC), dot(texture(basisTex1, tc).rgb, dMC),
      dot(texture(basisTex2, tc).rgb, dMC));
    // The back sample stays inside the block of the front one (blocks are stacked along z in
    // the atlas; beyond a block lie padding or another block).
    vec3 backTc = tc + steps / vec3(textureSize(volumeTex, 0));
    for (int b = numberOfBlocks - 1; b >= 0; --b)
    {
      if (tc.z >= blockLo[b].z)
      {
        backTc = clamp(backTc, blockLo[b], blockHi[b]);
        break;
      }
    }
    float back = texture(volumeTex, backTc).r;
    vec4 slab = texture(preIntegratedTex, preIntegratedCoordinate(normalised(v, scalarRange),
      normalised(back, scalarRange)));
    c.a = slab.a;
    if (colorByArray == 0)
    {
      c.rgb = slab.rgb;
    }
  }
