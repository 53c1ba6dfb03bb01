//VTK::System::Dec
// Composite the slices accumulated in floating point over the scene, pixel for pixel, with
// (ONE, ONE_MINUS_SRC_ALPHA): premultiplied RGBA (composite), or the extreme normalised scalar
// and a coverage flag (intensity projections), classified here. The accumulation texture is as
// large as the framebuffer, so gl_FragCoord addresses it directly; texCoord (the quad's [0,1]
// coordinate) only bounds the quad.
in vec2 texCoord;
uniform sampler2D accumTex;
uniform sampler2D transferTex; // transferTableSize x 1 RGBA over the scalar range
uniform int projection;        // 0 composite, 1 maximum, 2 minimum intensity
//VTK::Output::Dec
//VTK::TransferTable::Dec
void main()
{
  if (any(lessThan(texCoord, vec2(0.0))) || any(greaterThan(texCoord, vec2(1.0))))
  {
    discard;
  }
  vec4 a = texelFetch(accumTex, ivec2(gl_FragCoord.xy), 0);
  if (projection == 0)
  {
    gl_FragData[0] = a;
    return;
  }
  if (a.g == 0.0)
  {
    discard; // no slice covers this pixel
  }
  float u = projection == 2 ? 1.0 - a.r : a.r;
  vec4 c = texture(transferTex, transferTableCoordinate(u));
  gl_FragData[0] = vec4(c.rgb * c.a, c.a);
}
