// Gradient shading, replacing //VTK::Shading::Impl of vtkCurvilinearSliceFS when the volume
// property shades: the texture is differenced one texel either way along each C-Space axis and
// the differences weigh the P-Space gradients of the C-Space coordinates (basisTex0..2, rows
// of M^-1 scaled for the differences), which gives the P-Space gradient (M^-T grad_xi f) in
// model coordinates; its normal in view coordinates lights the classified colour with the
// renderer's lights (two-sided, Blinn-Phong, the property's ambient, diffuse and specular).
// Where the texture is flat (no gradient) the colour stays unshaded.
  {
    vec3 d = 1.0 / vec3(textureSize(volumeTex, 0));
    vec3 grad =
      (texture(volumeTex, tc + vec3(d.x, 0.0, 0.0)).r - texture(volumeTex, tc - vec3(d.x, 0.0, 0.0)).r) *
        texture(basisTex0, tc).rgb +
      (texture(volumeTex, tc + vec3(0.0, d.y, 0.0)).r - texture(volumeTex, tc - vec3(0.0, d.y, 0.0)).r) *
        texture(basisTex1, tc).rgb +
      (texture(volumeTex, tc + vec3(0.0, 0.0, d.z)).r - texture(volumeTex, tc - vec3(0.0, 0.0, d.z)).r) *
        texture(basisTex2, tc).rgb;
    vec3 nVC = normalMatrixMCVC * grad;
    if (length(nVC) > minimumGradient)
    {
      vec3 n = normalize(nVC);
      vec3 toEye = perspective != 0 ? normalize(-positionVC) : vec3(0.0, 0.0, 1.0);
      n = dot(n, toEye) < 0.0 ? -n : n;
      vec3 lit = ambientCoefficient * c.rgb;
      for (int l = 0; l < numberOfLights; ++l)
      {
        vec3 toLight = lightDirectionVC[l];
        vec3 halfway = normalize(toLight + toEye);
        lit += lightColor[l] * (diffuseCoefficient * max(dot(n, toLight), 0.0) * c.rgb +
          specularCoefficient * pow(max(dot(n, halfway), 0.0), specularPower));
      }
      c.rgb = lit;
    }
  }
