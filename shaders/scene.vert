#version 330 core
// Every primitive of the scene: 2-D positions through one 3x3 transform (camera or pixels).
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_uv;     // glyph atlas coordinates; u < 0 means solid colour
layout(location = 2) in vec2 a_aa;     // distance across the stroke, stroke half width [px]
layout(location = 3) in vec4 a_color;

uniform mat3 u_xform;

out vec2 v_uv;
out vec2 v_aa;
out vec4 v_color;

void main()
{
  vec3 p = u_xform * vec3(a_pos, 1.0);
  gl_Position = vec4(p.xy, 0.0, 1.0);
  v_uv = a_uv;
  v_aa = a_aa;
  v_color = a_color;
}
