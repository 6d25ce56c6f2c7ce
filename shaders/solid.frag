#version 330 core
// Solid colour. Strokes fade over their outermost pixel (coverage from the distance to the edge),
// which gives smooth edges without multisampling. No texture here: llvmpipe would evaluate a
// glyph lookup for every pixel of a shader that branches between the two.
in vec2 v_uv;
in vec2 v_aa;
in vec4 v_color;

out vec4 o_color;

void main()
{
  float coverage = clamp(v_aa.y + 0.5 - abs(v_aa.x), 0.0, 1.0);
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}
