#include "glcheck/gl_shaders.hpp"

namespace texel::gl {

namespace {

std::string header(bool perspective_correct) {
  // One macro decides how every varying is interpolated; both stages declare it the same way.
  return std::string("#version 450 core\n") + "#define INTERPOLATION " +
         (perspective_correct ? "smooth" : "noperspective") + "\n#define MAX_LIGHTS " +
         std::to_string(max_shader_lights) + "\n#define MAX_SHADOW_MAPS " + std::to_string(max_shader_shadow_maps) + "\n";
}

const char* vertex_body = R"GLSL(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec4 a_tangent;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;            // inverse transpose of the model's upper 3x3
uniform mat4 u_model_view_projection;    // projection * view * model, multiplied in double

INTERPOLATION out vec2 v_uv;
INTERPOLATION out vec3 v_position;
INTERPOLATION out vec3 v_normal;
INTERPOLATION out vec4 v_tangent;

void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_position = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_tangent = vec4(mat3(u_model) * a_tangent.xyz, a_tangent.w);
  v_uv = a_uv;
  gl_Position = u_model_view_projection * vec4(a_position, 1.0);
}
)GLSL";

const char* fragment_inputs = R"GLSL(
INTERPOLATION in vec2 v_uv;
INTERPOLATION in vec3 v_position;
INTERPOLATION in vec3 v_normal;
INTERPOLATION in vec4 v_tangent;

layout(location = 0) out vec4 o_color;

uniform vec4 u_base_color;
uniform bool u_has_base_texture;
layout(binding = 0) uniform sampler2D u_base_texture;
)GLSL";

// output = base_color * base texture
const char* unlit_body = R"GLSL(
void main() {
  vec4 color = u_base_color;
  if (u_has_base_texture) color *= texture(u_base_texture, v_uv);
  o_color = color;
}
)GLSL";

// ambient * albedo + sum over lights of (albedo * n.l + specular * max(0, n.h)^shininess) * radiance
// * visibility; no fall-off; back faces lit with the flipped normal. Visibility is texel's
// shadow_visibility: one texelFetch of the cell that texel's truncate-and-min index arithmetic picks.
const char* blinn_phong_body = R"GLSL(
uniform bool u_has_specular_texture;
uniform bool u_has_normal_texture;
layout(binding = 1) uniform sampler2D u_specular_texture;
layout(binding = 2) uniform sampler2D u_normal_texture;

uniform vec3 u_ambient;
uniform vec3 u_specular_color;
uniform float u_shininess;
uniform vec3 u_eye;

uniform int u_light_count;
uniform int u_light_directional[MAX_LIGHTS];  // 1 directional, 0 point
uniform vec3 u_light_direction[MAX_LIGHTS];   // the direction the light travels
uniform vec3 u_light_position[MAX_LIGHTS];
uniform vec3 u_light_radiance[MAX_LIGHTS];    // color * intensity
uniform int u_light_shadow[MAX_LIGHTS];       // the light's shadow map, -1: it casts none

uniform mat4 u_shadow_matrix[MAX_SHADOW_MAPS];  // the light's view-projection (world to clip)
uniform float u_shadow_bias[MAX_SHADOW_MAPS];
// GL_DEPTH_COMPONENT32F, compare mode off: .r is the stored window depth; row 0 is NDC y = -1
// (GL's window row 0), as in texel's ShadowMap.
layout(binding = 3) uniform sampler2D u_shadow_map[MAX_SHADOW_MAPS];

vec3 safe_normalize(vec3 v, vec3 fallback) {
  float len = length(v);
  return len > 1e-20 ? v / len : fallback;
}

vec3 direction_to_light(int index, vec3 position) {
  if (u_light_directional[index] != 0) return -normalize(u_light_direction[index]);
  vec3 to_light = u_light_position[index] - position;
  float len = length(to_light);
  return len > 0.0 ? to_light / len : vec3(0.0, 1.0, 0.0);
}

// 1 lit, 0 in shadow (d2 - bias > d1); lit outside the map's [-1, 1]^2, beyond its far plane
// and behind the light. `precise` keeps the compiler from fusing what texel rounds twice.
float shadow_visibility(int map, vec3 world_position) {
  precise vec4 clip = u_shadow_matrix[map] * vec4(world_position, 1.0);
  if (!(clip.w > 0.0)) return 1.0;
  precise vec3 ndc = clip.xyz / clip.w;
  if (ndc.x < -1.0 || ndc.x > 1.0 || ndc.y < -1.0 || ndc.y > 1.0 || ndc.z > 1.0) return 1.0;
  ivec2 size = textureSize(u_shadow_map[map], 0);
  // M_d2t, then the cell: truncation of a non-negative value, the right/top edge kept inside.
  precise float s = (ndc.x * 0.5 + 0.5) * float(size.x);
  precise float t = (ndc.y * 0.5 + 0.5) * float(size.y);
  ivec2 cell = ivec2(min(size.x - 1, int(s)), min(size.y - 1, int(t)));
  float d1 = texelFetch(u_shadow_map[map], cell, 0).r;
  precise float d2 = ndc.z * 0.5 + 0.5;
  return d2 - u_shadow_bias[map] > d1 ? 0.0 : 1.0;
}

void main() {
  // Every lookup happens in uniform control flow, so implicit derivatives are defined.
  vec4 albedo = u_base_color;
  if (u_has_base_texture) albedo *= texture(u_base_texture, v_uv);
  vec3 specular = u_specular_color;
  if (u_has_specular_texture) specular *= texture(u_specular_texture, v_uv).rgb;
  vec4 normal_texel = u_has_normal_texture ? texture(u_normal_texture, v_uv) : vec4(0.5, 0.5, 1.0, 1.0);

  vec3 normal = safe_normalize(v_normal, vec3(0.0, 0.0, 1.0));
  if (!gl_FrontFacing) normal = -normal;
  if (u_has_normal_texture && v_tangent != vec4(0.0)) {
    // Tangent-space normal maps store n * 0.5 + 0.5 in a data (linear) texture.
    vec3 mapped = normal_texel.rgb * 2.0 - 1.0;
    vec3 tangent = safe_normalize(v_tangent.xyz - normal * dot(normal, v_tangent.xyz), vec3(1.0, 0.0, 0.0));
    vec3 bitangent = (v_tangent.w < 0.0 ? -1.0 : 1.0) * cross(normal, tangent);
    normal = safe_normalize(mapped.x * tangent + mapped.y * bitangent + mapped.z * normal, normal);
  }

  vec3 to_eye = safe_normalize(u_eye - v_position, normal);
  vec3 color = u_ambient * albedo.rgb;
  for (int index = 0; index < u_light_count; ++index) {
    vec3 to_light = direction_to_light(index, v_position);
    float n_dot_l = dot(normal, to_light);
    if (n_dot_l <= 0.0) continue;
    int map = u_light_shadow[index];
    float visibility = map >= 0 ? shadow_visibility(map, v_position) : 1.0;
    if (visibility <= 0.0) continue;
    vec3 half_vector = safe_normalize(to_light + to_eye, normal);
    float n_dot_h = max(0.0, dot(normal, half_vector));
    color += u_light_radiance[index] * visibility * (albedo.rgb * n_dot_l + specular * pow(n_dot_h, u_shininess));
  }
  o_color = vec4(color, albedo.a);
}
)GLSL";

// Depth only: the light's matrix times the model, multiplied in double on the CPU as texel's
// vertex stage does. The fragment stage writes nothing; depth is the fixed-function one.
const char* depth_vertex_body = R"GLSL(
layout(location = 0) in vec3 a_position;
uniform mat4 u_light_model_view_projection;
void main() { gl_Position = u_light_model_view_projection * vec4(a_position, 1.0); }
)GLSL";

const char* depth_fragment_body = R"GLSL(
void main() {}
)GLSL";

}  // namespace

std::string depth_vertex_shader_source() { return header(true) + depth_vertex_body; }
std::string depth_fragment_shader_source() { return header(true) + depth_fragment_body; }

std::string vertex_shader_source(bool perspective_correct) { return header(perspective_correct) + vertex_body; }

std::string fragment_shader_source(MaterialModel model, bool perspective_correct) {
  return header(perspective_correct) + fragment_inputs +
         (model == MaterialModel::BlinnPhong ? blinn_phong_body : unlit_body);
}

}  // namespace texel::gl
