//VTK::System::Dec
// Classify the C-Space texture through the transfer functions; premultiplied alpha, opacity
// corrected for the slice spacing; blended back to front with (ONE, ONE_MINUS_SRC_ALPHA).
in vec3 tc;
uniform sampler3D volumeTex;
uniform sampler2D transferTex; // 256 x 1 RGBA: colour and scalar opacity over scalarRange
uniform vec2 scalarRange;
uniform float opacityExponent; // sample distance / scalar-opacity unit distance
//VTK::Output::Dec
void main()
{
  float v = texture(volumeTex, tc).r;
  float u = clamp((v - scalarRange.x) / max(scalarRange.y - scalarRange.x, 1e-30), 0.0, 1.0);
  vec4 c = texture(transferTex, vec2(u * (255.0 / 256.0) + 0.5 / 256.0, 0.5));
  float a = 1.0 - pow(1.0 - clamp(c.a, 0.0, 1.0), opacityExponent);
  gl_FragData[0] = vec4(c.rgb * a, a);
}
