#version 330 core
// Solid strokes fade over their outermost pixel (coverage from the distance to the edge), which
// gives smooth edges without multisampling; text takes its coverage from the glyph atlas.
in vec2 v_uv;
in vec2 v_aa;
in vec4 v_color;

uniform sampler2D u_atlas;

out vec4 o_color;

void main()
{
  float coverage;
  if (v_uv.x < 0.0)
    coverage = clamp(v_aa.y + 0.5 - abs(v_aa.x), 0.0, 1.0);
  else
    coverage = texture(u_atlas, v_uv).r;
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}
