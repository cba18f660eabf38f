#version 330 core
// Flat shading from screen-space derivatives of the position, headlight, two-sided.
// u_colour_mode: 0 grey, 1 cluster id (categorical), 2 own-cluster weight w0 (viridis over
// [0, 1]), 3 residual length (viridis over [0, u_scalar_max]).
// Needs colormaps.glsl spliced in after the #version line.

in vec3 v_position;
flat in int v_cluster;
in float v_w0;
in float v_residual;

uniform int u_colour_mode;
uniform float u_scalar_max;
uniform vec3 u_eye_position;

out vec4 frag_colour;

void main() {
  vec3 normal = normalize(cross(dFdx(v_position), dFdy(v_position)));
  vec3 to_eye = normalize(u_eye_position - v_position);
  float diffuse = abs(dot(normal, to_eye));
  vec3 base = vec3(0.75);
  if (u_colour_mode == 1) base = famc_category(v_cluster);
  if (u_colour_mode == 2) base = famc_viridis(v_w0);
  if (u_colour_mode == 3) base = famc_viridis(v_residual / max(u_scalar_max, 1e-30));
  frag_colour = vec4(base * (0.25 + 0.75 * diffuse), 1.0);
}
