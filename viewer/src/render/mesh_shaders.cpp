// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/mesh_shaders.h"

namespace meshqa::viewer {

const char* const kMeshVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_scalar;
uniform mat4 u_mvp;
uniform mat4 u_modelview;
out vec3 v_view_position;
out vec3 v_normal;
out float v_scalar;
void main() {
  vec4 p = u_modelview * vec4(a_position, 1.0);
  v_view_position = p.xyz;
  // The model matrix is a rotation and translation: no inverse transpose needed.
  v_normal = mat3(u_modelview) * a_normal;
  v_scalar = a_scalar;
  gl_Position = u_mvp * vec4(a_position, 1.0);
}
)";

const char* const kMeshFragmentShader = R"(#version 330 core
in vec3 v_view_position;
in vec3 v_normal;
in float v_scalar;
uniform bool u_flat;
uniform bool u_use_scalar;
uniform bool u_lighting;
uniform bool u_reversed;
uniform bool u_wire_pass;
uniform bool u_log;
uniform vec2 u_range;
uniform vec3 u_material;
uniform sampler2D u_lut;
out vec4 frag_color;

vec3 field_color() {
  if (isnan(v_scalar)) return vec3(0.55);
  float t;
  if (u_log) {  // the range is positive here (see shown_scale); zero and below take the low end
    float span = log(u_range.y) - log(u_range.x);
    t = v_scalar > 0.0 && span > 0.0 ? clamp((log(v_scalar) - log(u_range.x)) / span, 0.0, 1.0) : 0.0;
  } else {
    float span = u_range.y - u_range.x;
    t = span > 0.0 ? clamp((v_scalar - u_range.x) / span, 0.0, 1.0) : 0.0;
  }
  if (u_reversed) t = 1.0 - t;
  return texture(u_lut, vec2((t * 255.0 + 0.5) / 256.0, 0.5)).rgb;
}

void main() {
  if (u_wire_pass) {
    frag_color = vec4(0.12, 0.13, 0.17, 1.0);
    return;
  }
  vec3 base = u_use_scalar ? field_color() : u_material;
  if (!u_lighting) {
    frag_color = vec4(base, 1.0);
    return;
  }
  vec3 n = u_flat ? cross(dFdx(v_view_position), dFdy(v_view_position)) : v_normal;
  n = normalize(n);
  vec3 to_eye = normalize(-v_view_position);
  // Two-sided: meshes with inconsistent orientation still look solid.
  if (dot(n, to_eye) < 0.0) n = -n;
  vec3 key = normalize(vec3(-0.35, 0.45, 1.0));
  vec3 fill = normalize(vec3(0.6, -0.25, 0.5));
  float diffuse = 0.72 * max(dot(n, key), 0.0) + 0.22 * max(dot(n, fill), 0.0);
  float specular = pow(max(dot(n, normalize(key + to_eye)), 0.0), 48.0);
  vec3 color = base * (0.24 + diffuse) + vec3(u_use_scalar ? 0.10 : 0.22) * specular;
  frag_color = vec4(color, 1.0);
}
)";

}  // namespace meshqa::viewer
