// Jittering, replacing //VTK::Jitter::Impl of vtkCurvilinearSliceFS
// (vtkCurvilinearSliceMapper::UseJittering with per-slice classification): every slice samples
// the texture a fraction of its slab behind itself, the same fraction for all slices of a pixel
// and a different one per pixel (interleaved gradient noise, Jimenez 2014), which turns slice
// banding into fine noise, as ray casters jitter their rays' starts.
  {
    float jitter = fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
    sampleTc = mix(tc, slabBackTc(), jitter);
  }
