//VTK::System::Dec
// Composite the slices accumulated in floating point (premultiplied RGBA) over the scene,
// pixel for pixel, with (ONE, ONE_MINUS_SRC_ALPHA). The accumulation texture is as large as
// the framebuffer, so gl_FragCoord addresses it directly; texCoord (the quad's [0,1]
// coordinate) only bounds the quad.
in vec2 texCoord;
uniform sampler2D accumTex;
//VTK::Output::Dec
void main()
{
  if (any(lessThan(texCoord, vec2(0.0))) || any(greaterThan(texCoord, vec2(1.0))))
  {
    discard;
  }
  gl_FragData[0] = texelFetch(accumTex, ivec2(gl_FragCoord.xy), 0);
}
