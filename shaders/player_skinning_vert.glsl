#version 330 core
// GPU reconstruction of one frame: p = Σ_k w_k A_k x + e (DESIGN.md 4.5).
// Transforms: samplerBuffer RGBA32F, 3 texels (rows of [L | t]) per cluster.
// The first four (cluster, weight) pairs come as attributes; a vertex with more reads the rest
// from u_extra_weights (RG32F: cluster id, weight) at a_extra.x .. a_extra.x + a_extra.y.

layout(location = 0) in vec3 a_key_position;
layout(location = 1) in vec3 a_residual;
layout(location = 2) in ivec4 a_clusters;
layout(location = 3) in vec4 a_weights;
layout(location = 4) in ivec2 a_extra;

uniform samplerBuffer u_transforms;
uniform samplerBuffer u_extra_weights;
uniform mat4 u_view_projection;

out vec3 v_position;  // also captured by transform feedback
flat out int v_cluster;
out float v_w0;
out float v_residual;

vec3 ApplyClusterTransform(int cluster, vec4 x) {
  int t = 3 * cluster;
  return vec3(dot(texelFetch(u_transforms, t), x), dot(texelFetch(u_transforms, t + 1), x),
              dot(texelFetch(u_transforms, t + 2), x));
}

void main() {
  vec4 x = vec4(a_key_position, 1.0);
  vec3 p = vec3(0.0);
  for (int i = 0; i < 4; ++i) p += a_weights[i] * ApplyClusterTransform(a_clusters[i], x);
  for (int i = 0; i < a_extra.y; ++i) {
    vec2 pair = texelFetch(u_extra_weights, a_extra.x + i).xy;
    p += pair.y * ApplyClusterTransform(int(pair.x), x);
  }
  p += a_residual;
  v_position = p;
  v_cluster = a_clusters.x;
  v_w0 = a_weights.x;
  v_residual = length(a_residual);
  gl_Position = u_view_projection * vec4(p, 1.0);
}
