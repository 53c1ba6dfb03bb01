// Gradient shading, replacing //VTK::Shading::Impl of vtkCurvilinearSliceFS when the volume
// property shades: the P-Space gradient (gradientMC) in view coordinates lights the
// classified colour with the
// renderer's lights (two-sided: |n . L|, Blinn-Phong, the property's ambient, diffuse and
// specular).
// Where the texture is flat (no gradient) the colour stays unshaded.
  {
    vec3 grad = gradientMC();
    vec3 nVC = normalMatrixMCVC * grad;
    if (length(nVC) > minimumGradient)
    {
      // Two-sided: a sheet of dye is lit from either side alike (|n . L|), and the highlight
      // uses the normal turned towards the light. (Turning it towards the eye instead leaves an
      // edge-on sheet to the sign of rounding noise.)
      vec3 n = normalize(nVC);
      vec3 toEye = perspective != 0 ? normalize(-positionVC) : vec3(0.0, 0.0, 1.0);
      vec3 lit = ambientCoefficient * c.rgb;
      for (int l = 0; l < numberOfLights; ++l)
      {
        vec3 toLight = lightDirectionVC[l];
        float ndl = dot(n, toLight);
        vec3 facing = ndl < 0.0 ? -n : n;
        vec3 halfway = normalize(toLight + toEye);
        lit += lightColor[l] * (diffuseCoefficient * abs(ndl) * c.rgb +
          specularCoefficient * pow(max(dot(facing, halfway), 0.0), specularPower));
      }
      c.rgb = lit;
    }
  }
