// Gradient shading, replacing //VTK::Shading::Impl of vtkCurvilinearSliceFS when the volume
// property shades: the P-Space gradient (gradientMC) in view coordinates lights the
// classified colour with the
// renderer's lights (two-sided, Blinn-Phong, the property's ambient, diffuse and specular).
// Where the texture is flat (no gradient) the colour stays unshaded.
  {
    vec3 grad = gradientMC();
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
