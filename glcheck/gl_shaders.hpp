#pragma once
// GLSL 4.50 sources of the material models, written to compute what
// framework/render/material_shaders.cpp computes, in the same order of operations.
// Internal to glcheck.
#include <string>

#include "framework/scene/scene.hpp"

namespace texel::gl {

// Vertex attribute locations shared by the mesh buffers and the vertex shader.
enum AttributeLocation { PositionAttribute = 0, NormalAttribute = 1, UvAttribute = 2, TangentAttribute = 3 };
// Texture units of the material slots; shadow map k is on unit FirstShadowMapUnit + k.
enum TextureUnit { BaseTextureUnit = 0, SpecularTextureUnit = 1, NormalTextureUnit = 2, FirstShadowMapUnit = 3 };
// Lights one Blinn-Phong draw takes (uniform arrays).
inline constexpr int max_shader_lights = 16;
// Shadow maps one Blinn-Phong draw reads: 3 material units + 8 stays within the 16 texture
// image units every GL 4.5 fragment stage has.
inline constexpr int max_shader_shadow_maps = 8;

// `perspective_correct` false gives `noperspective` varyings (screen-space interpolation).
std::string vertex_shader_source(bool perspective_correct);
std::string fragment_shader_source(MaterialModel model, bool perspective_correct);
// The shadow depth pass: positions through one light-space matrix, no color output.
std::string depth_vertex_shader_source();
std::string depth_fragment_shader_source();

}  // namespace texel::gl
