#include "glcheck/gl_renderer.hpp"

// GL 4.5 core entry points come straight from libOpenGL (glvnd exports every core function),
// so no loader library is needed.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "framework/image/color.hpp"
#include "framework/image/image_io.hpp"
#include "framework/mesh/tangents.hpp"
#include "framework/render/bounds.hpp"
#include "framework/render/shadow_pass.hpp"
#include "glcheck/egl_context.hpp"
#include "glcheck/gl_shaders.hpp"
#include "labs/03_mipmap/mipmap.hpp"

namespace texel::gl {

namespace {

using Clock = std::chrono::steady_clock;

const char* gl_error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "GL error";
  }
}

void check_gl(const char* step) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  while (glGetError() != GL_NO_ERROR) {
  }
  throw std::runtime_error(std::string("OpenGL: ") + gl_error_name(error) + " after " + step);
}

// CPU time of every thread of the process, in milliseconds.
double process_cpu_milliseconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return double(now.tv_sec) * 1e3 + double(now.tv_nsec) * 1e-6;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

// "name[index]", the uniform name of one array element.
std::string element_name(const char* array, int index) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%s[%d]", array, index);
  return buffer;
}

// ---- state mapping ---------------------------------------------------------------------------

GLenum gl_wrap(Wrap wrap) {
  switch (wrap) {
    case Wrap::Repeat:
      return GL_REPEAT;
    case Wrap::MirroredRepeat:
      return GL_MIRRORED_REPEAT;
    case Wrap::ClampToEdge:
      return GL_CLAMP_TO_EDGE;
    case Wrap::ClampToBorder:
      return GL_CLAMP_TO_BORDER;
  }
  return GL_REPEAT;
}

GLenum gl_mag_filter(Filter filter) { return filter == Filter::Nearest ? GL_NEAREST : GL_LINEAR; }

GLenum gl_min_filter(Filter filter, MipMode mip) {
  const bool nearest = filter == Filter::Nearest;
  switch (mip) {
    case MipMode::None:
      return nearest ? GL_NEAREST : GL_LINEAR;
    case MipMode::Nearest:
      return nearest ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_NEAREST;
    case MipMode::Linear:
      return nearest ? GL_NEAREST_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_LINEAR;
  }
  return GL_LINEAR;
}

// ---- GL objects of one render ----------------------------------------------------------------

struct Program {
  GLuint id = 0;
  std::map<std::string, GLint> locations;
  GLint location(const std::string& name) {
    auto found = locations.find(name);
    if (found != locations.end()) return found->second;
    const GLint location = glGetUniformLocation(id, name.c_str());
    locations.emplace(name, location);
    return location;
  }
};

struct MeshBuffers {
  GLuint vertex_array = 0;
  GLuint buffers[5] = {0, 0, 0, 0, 0};  // positions, normals, uvs, tangents, indices
  GLsizei index_count = 0;
};

// One light's depth pass, as texel::render_scene runs it: the light's view-projection from
// light_view_projection over the bounds of every object, a square depth-only target of the
// light's shadow_map_size, every object drawn without culling, with a slope-scaled bias.
struct ShadowPass {
  int light = 0;  // index into Scene::lights
  int size = 0;
  float slope_bias = 0.0f;
  float bias = 0.0f;  // compared against in the lit shader
  mat4 light_view_projection{1.0f};
  std::vector<mat4> object_matrices;  // per DrawRecord: light_view_projection * model, in double
  GLuint framebuffer = 0;
  GLuint depth_texture = 0;
};

// Everything uploaded for one render, freed in one place whatever happens in between.
struct SceneObjects {
  GLuint framebuffer = 0;
  GLuint renderbuffers[2] = {0, 0};
  GLuint query = 0;
  std::vector<GLuint> samplers;
  std::vector<GLuint> textures;  // per scene texture, 0 if unused
  std::map<const Mesh*, MeshBuffers> meshes;
  std::vector<ShadowPass> shadows;

  ~SceneObjects() {
    for (ShadowPass& shadow : shadows) {
      if (shadow.framebuffer != 0) glDeleteFramebuffers(1, &shadow.framebuffer);
      if (shadow.depth_texture != 0) glDeleteTextures(1, &shadow.depth_texture);
    }
    for (auto& [mesh, buffers] : meshes) {
      glDeleteVertexArrays(1, &buffers.vertex_array);
      glDeleteBuffers(5, buffers.buffers);
    }
    for (GLuint texture : textures)
      if (texture != 0) glDeleteTextures(1, &texture);
    if (!samplers.empty()) glDeleteSamplers(GLsizei(samplers.size()), samplers.data());
    if (query != 0) glDeleteQueries(1, &query);
    if (framebuffer != 0) glDeleteFramebuffers(1, &framebuffer);
    glDeleteRenderbuffers(2, renderbuffers);
  }
};

GLuint compile_shader(GLenum stage, const std::string& source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw std::runtime_error(std::string("OpenGL: ") + (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             " shader does not compile: " + log);
  }
  return shader;
}

GLuint link_program(const std::string& vertex_source, const std::string& fragment_source) {
  const GLuint vertex = compile_shader(GL_VERTEX_SHADER, vertex_source);
  GLuint fragment = 0;
  try {
    fragment = compile_shader(GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    throw std::runtime_error("OpenGL: program does not link: " + log);
  }
  return program;
}

void upload_attribute(GLuint buffer, GLuint location, int components, const float* data, std::size_t count) {
  if (count == 0) {
    // A mesh without this attribute reads the current generic value, which draw_scene sets to
    // zero (texel's pipeline reads zeros); that value is context state, not the vertex array's.
    glDisableVertexAttribArray(location);
    return;
  }
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(count * std::size_t(components) * sizeof(float)), data, GL_STATIC_DRAW);
  glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(location);
}

MeshBuffers upload_mesh(const Mesh& mesh, bool wants_tangents) {
  MeshBuffers out;
  glGenVertexArrays(1, &out.vertex_array);
  glGenBuffers(5, out.buffers);
  glBindVertexArray(out.vertex_array);
  const std::size_t n = mesh.positions.size();
  upload_attribute(out.buffers[0], PositionAttribute, 3, glm::value_ptr(mesh.positions.front()), n);
  upload_attribute(out.buffers[1], NormalAttribute, 3, mesh.normals.size() == n && n ? &mesh.normals[0].x : nullptr,
                   mesh.normals.size() == n ? n : 0);
  upload_attribute(out.buffers[2], UvAttribute, 2, mesh.uvs.size() == n && n ? &mesh.uvs[0].x : nullptr,
                   mesh.uvs.size() == n ? n : 0);
  // Tangents as texel::render_scene makes them: only for normal-mapped materials, built once
  // from the mesh's normals and uvs (on a copy here, so the scene stays as it was).
  std::vector<vec4> tangents;
  if (wants_tangents && !mesh.uvs.empty() && !mesh.normals.empty()) {
    if (mesh.tangents.size() == n) {
      tangents = mesh.tangents;
    } else {
      Mesh copy = mesh;
      compute_tangents(copy);
      tangents = std::move(copy.tangents);
    }
  }
  upload_attribute(out.buffers[3], TangentAttribute, 4, tangents.empty() ? nullptr : &tangents[0].x,
                   tangents.size() == n ? n : 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, out.buffers[4]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.empty() ? nullptr : mesh.indices.data(), GL_STATIC_DRAW);
  out.index_count = GLsizei(mesh.indices.size() / 3 * 3);
  glBindVertexArray(0);
  return out;
}

GLuint make_sampler(const Sampler& sampler, float max_anisotropy_supported) {
  GLuint id = 0;
  glGenSamplers(1, &id);
  glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, GLint(gl_mag_filter(sampler.mag_filter)));
  glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, GLint(gl_min_filter(sampler.min_filter, sampler.mip_mode)));
  glSamplerParameteri(id, GL_TEXTURE_WRAP_S, GLint(gl_wrap(sampler.wrap.u)));
  glSamplerParameteri(id, GL_TEXTURE_WRAP_T, GLint(gl_wrap(sampler.wrap.v)));
  glSamplerParameterfv(id, GL_TEXTURE_BORDER_COLOR, glm::value_ptr(sampler.wrap.border_color));
  glSamplerParameterf(id, GL_TEXTURE_LOD_BIAS, sampler.lod_bias);
  glSamplerParameterf(id, GL_TEXTURE_MIN_LOD, sampler.min_lod);
  glSamplerParameterf(id, GL_TEXTURE_MAX_LOD, sampler.max_lod);
  if (max_anisotropy_supported >= 1.0f)
    glSamplerParameterf(id, GL_TEXTURE_MAX_ANISOTROPY,
                        std::clamp(sampler.max_anisotropy, 1.0f, max_anisotropy_supported));
  return id;
}

void upload_level(GLint level, const TextureLevel& texels, TextureFormat format) {
  if (format == TextureFormat::Rgba32F) {
    glTexSubImage2D(GL_TEXTURE_2D, level, 0, 0, texels.width, texels.height, GL_RGBA, GL_FLOAT, texels.texels.data());
    return;
  }
  // Quantized here, as write_png does, so the rounding is texel's and not the driver's.
  std::vector<unsigned char> bytes(texels.texels.size() * 4);
  for (std::size_t i = 0; i < texels.texels.size(); ++i) {
    const vec4 value = format == TextureFormat::Srgb8Alpha8 ? linear_to_srgb(texels.texels[i]) : texels.texels[i];
    for (int c = 0; c < 4; ++c) bytes[4 * i + std::size_t(c)] = quantize_unorm8(value[c]);
  }
  glTexSubImage2D(GL_TEXTURE_2D, level, 0, 0, texels.width, texels.height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
}

GLenum gl_internal_format(TextureFormat format) {
  switch (format) {
    case TextureFormat::Rgba32F:
      return GL_RGBA32F;
    case TextureFormat::Rgba8:
      return GL_RGBA8;
    case TextureFormat::Srgb8Alpha8:
      return GL_SRGB8_ALPHA8;
  }
  return GL_RGBA32F;
}

// Row j = 0 of a level is v = 0, which is the first row glTexSubImage2D takes: no flip.
GLuint upload_texture(Texture2D& texture, bool mipmapped, const GlRenderOptions& options) {
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  const int levels = mipmapped ? texture.full_level_count() : 1;
  glTexStorage2D(GL_TEXTURE_2D, levels, gl_internal_format(options.texture_format), texture.width(), texture.height());
  upload_level(0, texture.base(), options.texture_format);
  if (mipmapped && options.pyramids == PyramidSource::Ours) {
    texture.ensure_pyramid(mipmap::functions(options.downsample).downsample);
    // GL needs the full chain with its sizes (floor halving, never below 1), as texel's is.
    for (int level = 1; level < levels; ++level) {
      const int width = std::max(1, texture.width() >> level), height = std::max(1, texture.height() >> level);
      if (level >= texture.level_count() || texture.level(level).width != width ||
          texture.level(level).height != height) {
        glDeleteTextures(1, &id);
        throw std::runtime_error("texture " + texture.name() + ": pyramid level " + std::to_string(level) +
                                 " is missing or not " + std::to_string(width) + " x " + std::to_string(height));
      }
      upload_level(level, texture.level(level), options.texture_format);
    }
  } else if (mipmapped) {
    glGenerateMipmap(GL_TEXTURE_2D);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels - 1);
  glBindTexture(GL_TEXTURE_2D, 0);
  return id;
}

void make_framebuffer(SceneObjects& objects, int width, int height, const GlRenderOptions& options) {
  glGenFramebuffers(1, &objects.framebuffer);
  glGenRenderbuffers(2, objects.renderbuffers);
  glBindRenderbuffer(GL_RENDERBUFFER, objects.renderbuffers[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, options.color_format == ColorFormat::Rgba32F ? GL_RGBA32F : GL_RGBA8, width,
                        height);
  glBindRenderbuffer(GL_RENDERBUFFER, objects.renderbuffers[1]);
  glRenderbufferStorage(GL_RENDERBUFFER,
                        options.depth_format == DepthFormat::Depth32F ? GL_DEPTH_COMPONENT32F : GL_DEPTH_COMPONENT24,
                        width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, objects.framebuffer);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, objects.renderbuffers[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, objects.renderbuffers[1]);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL: the offscreen framebuffer is incomplete (status " + std::to_string(status) + ")");
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
}

// A GL_DEPTH_COMPONENT32F texture of size x size as the only attachment of a framebuffer.
// Its window row 0 (NDC y = -1) is texel row 0, as ShadowMap stores it; read with texelFetch,
// so filtering and compare modes are off.
void make_shadow_target(ShadowPass& shadow) {
  glGenTextures(1, &shadow.depth_texture);
  glBindTexture(GL_TEXTURE_2D, shadow.depth_texture);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT32F, shadow.size, shadow.size);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &shadow.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow.framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow.depth_texture, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL: the shadow map framebuffer is incomplete (status " + std::to_string(status) + ")");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// What one object's draw needs, resolved once so the timed frames only issue GL calls.
struct DrawRecord {
  const Object* object = nullptr;
  const Material* material = nullptr;
  Program* program = nullptr;
  const MeshBuffers* mesh = nullptr;
  mat3 normal_matrix{1.0f};
  mat4 model_view_projection{1.0f};
};

// As texel's vertex stage: the matrices are multiplied in double, the normal matrix is the
// inverse transpose (cofactors over the determinant; the cofactors alone if singular).
mat3 normal_matrix_of(const mat4& model) {
  const glm::dmat3 linear{dmat4(model)};
  const glm::dmat3 cofactors(glm::cross(linear[1], linear[2]), glm::cross(linear[2], linear[0]),
                             glm::cross(linear[0], linear[1]));
  const double determinant = glm::dot(linear[0], cofactors[0]);
  const double inverse = 1.0 / determinant;
  return mat3(determinant != 0.0 && std::isfinite(inverse) ? cofactors * inverse : cofactors);
}

}  // namespace

// ---- the renderer ------------------------------------------------------------------------------

struct GlRenderer::State {
  EglContext context;
  int threads = -1;
  float max_anisotropy = 0.0f;
  std::string description;
  std::map<std::pair<MaterialModel, bool>, Program> programs;  // (model, perspective-correct)
  Program depth_program;                                        // the shadow depth pass
  GLint max_texture_size = 0;

  explicit State(const GlContextOptions& options)
      : context(EglContextOptions{options.threads, options.per_pixel_lod}) {}

  Program& program(MaterialModel model, bool perspective_correct) {
    Program& program = programs[{model, perspective_correct}];
    if (program.id == 0)
      program.id =
          link_program(vertex_shader_source(perspective_correct), fragment_shader_source(model, perspective_correct));
    return program;
  }

  Program& depth() {
    if (depth_program.id == 0) depth_program.id = link_program(depth_vertex_shader_source(), depth_fragment_shader_source());
    return depth_program;
  }
};

GlRenderer::GlRenderer(const GlContextOptions& options) : state_(std::make_unique<State>(options)) {
  if (const char* threads = std::getenv("LP_NUM_THREADS")) state_->threads = std::atoi(threads);
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  state_->description = std::string(renderer ? renderer : "?") + ", " + (version ? version : "?");
  GLint extension_count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &extension_count);
  for (GLint index = 0; index < extension_count; ++index) {
    const std::string name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(index)));
    if (name == "GL_ARB_texture_filter_anisotropic" || name == "GL_EXT_texture_filter_anisotropic")
      glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &state_->max_anisotropy);
  }
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &state_->max_texture_size);
  check_gl("context setup");
}

GlRenderer::~GlRenderer() {
  if (!state_) return;
  try {
    state_->context.make_current();
    for (auto& [key, program] : state_->programs) glDeleteProgram(program.id);
    if (state_->depth_program.id != 0) glDeleteProgram(state_->depth_program.id);
  } catch (const GlUnavailable&) {
    // The context is gone already; destroying it (below) frees its programs too.
  }
}

std::string GlRenderer::description() const { return state_->description; }
int GlRenderer::threads() const { return state_->threads; }

GlFrame GlRenderer::render(const Scene& scene, const GlRenderOptions& options) {
  state_->context.make_current();
  const int width = options.width > 0 ? options.width : scene.width;
  const int height = options.height > 0 ? options.height : scene.height;
  if (width <= 0 || height <= 0) throw std::invalid_argument("GlRenderer::render: the image size must be positive");

  GlFrame frame;
  const bool perspective_correct = options.interpolation != perspective::InterpolationMode::Affine;
  if (options.interpolation == perspective::InterpolationMode::AffineSpans)
    frame.notes.push_back("affine spans have no GL equivalent: drawn perspective-correct");
  if (scene.lights.size() > std::size_t(max_shader_lights))
    frame.notes.push_back("only the first " + std::to_string(max_shader_lights) + " lights are drawn");

  SceneObjects objects;
  make_framebuffer(objects, width, height, options);
  check_gl("making the framebuffer");

  // Samplers, and which textures are read with mipmapping by any object.
  for (const Sampler& sampler : scene.samplers)
    objects.samplers.push_back(make_sampler(sampler, state_->max_anisotropy));
  if (state_->max_anisotropy < 1.0f)
    frame.notes.push_back("the driver has no anisotropic filtering: samplers are isotropic");
  // GL has no elliptical filter; its nearest relative is anisotropic filtering with the same limit.
  if (std::any_of(scene.samplers.begin(), scene.samplers.end(),
                  [](const Sampler& s) { return s.footprint == FootprintFilter::Ewa; }))
    frame.notes.push_back("GL has no EWA filter: samplers with \"footprint\": \"ewa\" are drawn with GL's "
                          "anisotropic filtering at their max_anisotropy");
  std::vector<int> texture_use(scene.textures.size(), 0);  // 0 unused, 1 base only, 2 mipmapped
  for (const Object& object : scene.objects) {
    const Material& material = scene.materials[std::size_t(object.material)];
    for (const TextureBinding* binding :
         {&material.base_texture, &material.specular_texture, &material.normal_texture}) {
      if (!binding->bound()) continue;
      const bool mipmapped = scene.samplers[std::size_t(binding->sampler)].mip_mode != MipMode::None;
      int& use = texture_use[std::size_t(binding->texture)];
      use = std::max(use, mipmapped ? 2 : 1);
    }
  }
  objects.textures.assign(scene.textures.size(), 0);
  for (std::size_t index = 0; index < scene.textures.size(); ++index)
    if (texture_use[index] > 0)
      objects.textures[index] = upload_texture(*scene.textures[index], texture_use[index] == 2, options);
  check_gl("uploading textures and samplers");

  // Meshes (one set of buffers per mesh, shared by the objects that use it) and programs.
  std::map<const Mesh*, bool> mesh_wants_tangents;
  for (const Object& object : scene.objects) {
    const Material& material = scene.materials[std::size_t(object.material)];
    mesh_wants_tangents[object.mesh.get()] |=
        material.model == MaterialModel::BlinnPhong && material.normal_texture.bound();
  }
  const dmat4 view_projection =
      dmat4(projection_matrix(scene.camera, float(width) / float(height))) * dmat4(view_matrix(scene.camera));
  std::vector<DrawRecord> draws;
  for (const Object& object : scene.objects) {
    if (!object.mesh || object.mesh->indices.empty() || object.mesh->positions.empty()) continue;
    DrawRecord draw;
    draw.object = &object;
    draw.material = &scene.materials[std::size_t(object.material)];
    auto found = objects.meshes.find(object.mesh.get());
    if (found == objects.meshes.end())
      found =
          objects.meshes.emplace(object.mesh.get(), upload_mesh(*object.mesh, mesh_wants_tangents[object.mesh.get()]))
              .first;
    draw.mesh = &found->second;
    draw.program = &state_->program(draw.material->model, perspective_correct);
    draw.normal_matrix = normal_matrix_of(object.transform);
    draw.model_view_projection = mat4(view_projection * dmat4(object.transform));
    draws.push_back(draw);
  }
  check_gl("uploading meshes and compiling shaders");

  // Shadow passes, for the lights the lit shader takes. texel::render_scene skips them when no
  // visible object is lit; GL makes them whenever any object is, which draws the same image.
  const bool any_lit = std::any_of(draws.begin(), draws.end(), [](const DrawRecord& draw) {
    return draw.material->model == MaterialModel::BlinnPhong;
  });
  std::vector<int> light_shadow(scene.lights.size(), -1);  // per light: index into objects.shadows
  Bounds scene_bounds;  // as texel's plan: every object of the scene, visible or not
  for (const Object& object : scene.objects)
    if (object.mesh) scene_bounds.include(world_bounds(*object.mesh, object.transform));
  for (std::size_t index = 0; index < scene.lights.size(); ++index) {
    const Light& light = scene.lights[index];
    if (!light.casts_shadows || !any_lit || index >= std::size_t(max_shader_lights)) continue;
    if (int(objects.shadows.size()) == max_shader_shadow_maps) {
      frame.notes.push_back("light " + light.name + " casts shadows: drawn without them (GL takes " +
                            std::to_string(max_shader_shadow_maps) + " shadow maps)");
      continue;
    }
    if (light.shadow_map_size < 1 || light.shadow_map_size > state_->max_texture_size) {
      frame.notes.push_back("light " + light.name + " casts shadows: drawn without them (a " +
                            std::to_string(light.shadow_map_size) + "-texel map is beyond this driver's textures)");
      continue;
    }
    ShadowPass shadow;
    shadow.light = int(index);
    shadow.size = light.shadow_map_size;
    shadow.slope_bias = light.shadow_slope_bias;
    shadow.bias = light.shadow_bias;
    shadow.light_view_projection = light_view_projection(light, scene_bounds);
    for (const DrawRecord& draw : draws)
      shadow.object_matrices.push_back(mat4(dmat4(shadow.light_view_projection) * dmat4(draw.object->transform)));
    light_shadow[index] = int(objects.shadows.size());
    objects.shadows.push_back(std::move(shadow));
    make_shadow_target(objects.shadows.back());
  }
  if (!objects.shadows.empty()) state_->depth();
  check_gl("making the shadow maps");

  auto bind_texture = [&](Program& program, const TextureBinding& binding, GLuint unit, const char* flag) {
    const bool bound = binding.bound();
    glUniform1i(program.location(flag), bound ? 1 : 0);
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, bound ? objects.textures[std::size_t(binding.texture)] : 0);
    glBindSampler(unit, bound ? objects.samplers[std::size_t(binding.sampler)] : 0);
  };

  // texel's depth pass: z < stored, cleared to 1, no culling (closed and open meshes both
  // cast), and a bias of slope_bias * max(|dz/dx|, |dz/dy|), which is glPolygonOffset(slope, 0)
  // (GL 4.6 14.6.5; llvmpipe computes m as that maximum). Depth range (0, 1) maps NDC z to
  // z * 0.5 + 0.5, the window depth texel stores.
  auto draw_shadow_maps = [&]() {
    if (objects.shadows.empty()) return;
    Program& program = state_->depth();
    glUseProgram(program.id);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDepthRange(0.0, 1.0);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_POLYGON_OFFSET_FILL);
    for (const ShadowPass& shadow : objects.shadows) {
      glBindFramebuffer(GL_FRAMEBUFFER, shadow.framebuffer);
      glViewport(0, 0, shadow.size, shadow.size);
      glClearDepth(1.0);
      glClear(GL_DEPTH_BUFFER_BIT);
      glPolygonOffset(shadow.slope_bias, 0.0f);
      for (std::size_t index = 0; index < draws.size(); ++index) {
        glUniformMatrix4fv(program.location("u_light_model_view_projection"), 1, GL_FALSE,
                           glm::value_ptr(shadow.object_matrices[index]));
        glBindVertexArray(draws[index].mesh->vertex_array);
        glDrawElements(GL_TRIANGLES, draws[index].mesh->index_count, GL_UNSIGNED_INT, nullptr);
      }
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindVertexArray(0);
    for (std::size_t slot = 0; slot < objects.shadows.size(); ++slot) {
      glActiveTexture(GL_TEXTURE0 + FirstShadowMapUnit + GLuint(slot));
      glBindTexture(GL_TEXTURE_2D, objects.shadows[slot].depth_texture);
      glBindSampler(FirstShadowMapUnit + GLuint(slot), 0);
    }
  };

  auto draw_scene = [&]() {
    draw_shadow_maps();
    glBindFramebuffer(GL_FRAMEBUFFER, objects.framebuffer);
    glViewport(0, 0, width, height);
    glDepthRange(0.0, 1.0);
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(scene.background.r, scene.background.g, scene.background.b, scene.background.a);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glFrontFace(GL_CCW);
    for (GLuint location : {NormalAttribute, UvAttribute, TangentAttribute})
      glVertexAttrib4f(location, 0.0f, 0.0f, 0.0f, 0.0f);
    for (const DrawRecord& draw : draws) {
      const Material& material = *draw.material;
      Program& program = *draw.program;
      glUseProgram(program.id);
      glUniformMatrix4fv(program.location("u_model"), 1, GL_FALSE, glm::value_ptr(draw.object->transform));
      glUniformMatrix3fv(program.location("u_normal_matrix"), 1, GL_FALSE, glm::value_ptr(draw.normal_matrix));
      glUniformMatrix4fv(program.location("u_model_view_projection"), 1, GL_FALSE,
                         glm::value_ptr(draw.model_view_projection));
      glUniform4fv(program.location("u_base_color"), 1, glm::value_ptr(material.base_color));
      bind_texture(program, material.base_texture, BaseTextureUnit, "u_has_base_texture");
      if (material.model == MaterialModel::BlinnPhong) {
        bind_texture(program, material.specular_texture, SpecularTextureUnit, "u_has_specular_texture");
        bind_texture(program, material.normal_texture, NormalTextureUnit, "u_has_normal_texture");
        glUniform3fv(program.location("u_ambient"), 1, glm::value_ptr(material.ambient));
        glUniform3fv(program.location("u_specular_color"), 1, glm::value_ptr(material.specular_color));
        glUniform1f(program.location("u_shininess"), material.shininess);
        glUniform3fv(program.location("u_eye"), 1, glm::value_ptr(scene.camera.eye));
        const int count = std::min(int(scene.lights.size()), max_shader_lights);
        glUniform1i(program.location("u_light_count"), count);
        for (int index = 0; index < count; ++index) {
          const Light& light = scene.lights[std::size_t(index)];
          const vec3 radiance = light.color * light.intensity;
          glUniform1i(program.location(element_name("u_light_directional", index)),
                      light.type == LightType::Directional ? 1 : 0);
          glUniform3fv(program.location(element_name("u_light_direction", index)), 1, glm::value_ptr(light.direction));
          glUniform3fv(program.location(element_name("u_light_position", index)), 1, glm::value_ptr(light.position));
          glUniform3fv(program.location(element_name("u_light_radiance", index)), 1, glm::value_ptr(radiance));
          glUniform1i(program.location(element_name("u_light_shadow", index)), light_shadow[std::size_t(index)]);
        }
        for (std::size_t slot = 0; slot < objects.shadows.size(); ++slot) {
          const ShadowPass& shadow = objects.shadows[slot];
          glUniformMatrix4fv(program.location(element_name("u_shadow_matrix", int(slot))), 1, GL_FALSE,
                             glm::value_ptr(shadow.light_view_projection));
          glUniform1f(program.location(element_name("u_shadow_bias", int(slot))), shadow.bias);
        }
      }
      if (material.cull == CullMode::None) {
        glDisable(GL_CULL_FACE);
      } else {
        glEnable(GL_CULL_FACE);
        glCullFace(material.cull == CullMode::Back ? GL_BACK : GL_FRONT);
      }
      if (material.blend == BlendMode::Opaque) {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
      } else {
        glEnable(GL_BLEND);
        if (material.blend == BlendMode::Alpha)
          glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        else
          glBlendFunc(GL_ONE, GL_ONE);
        glDepthMask(GL_FALSE);  // as texel's renderer: only opaque draws write depth
      }
      glBindVertexArray(draw.mesh->vertex_array);
      glDrawElements(GL_TRIANGLES, draw.mesh->index_count, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
  };

  // ---- frames: warm-up, then timed ones (or a single untimed one) --------------------------
  if (options.timed_frames > 0) {
    glGenQueries(1, &objects.query);
    for (int index = 0; index < std::max(0, options.warmup_frames); ++index) {
      draw_scene();
      glFinish();
    }
    check_gl("warm-up frames");
    for (int index = 0; index < options.timed_frames; ++index) {
      const auto start = Clock::now();
      const double cpu_start = process_cpu_milliseconds();
      glBeginQuery(GL_TIME_ELAPSED, objects.query);
      draw_scene();
      glEndQuery(GL_TIME_ELAPSED);
      glFinish();
      const auto stop = Clock::now();
      frame.times.cpu_milliseconds.push_back(process_cpu_milliseconds() - cpu_start);
      GLuint64 nanoseconds = 0;
      glGetQueryObjectui64v(objects.query, GL_QUERY_RESULT, &nanoseconds);
      frame.times.gpu_milliseconds.push_back(double(nanoseconds) * 1e-6);
      frame.times.wall_milliseconds.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    }
    frame.times.median_gpu_milliseconds = median(frame.times.gpu_milliseconds);
    frame.times.median_wall_milliseconds = median(frame.times.wall_milliseconds);
    frame.times.median_cpu_milliseconds = median(frame.times.cpu_milliseconds);
  } else {
    draw_scene();
  }
  check_gl("drawing");

  // ---- read back: GL's row 0 is the bottom (window y up), the Image's is the top -----------
  std::vector<float> rows(std::size_t(width) * std::size_t(height) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, objects.framebuffer);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rows.data());
  check_gl("glReadPixels");
  frame.image = Image(width, height);
  std::size_t non_finite = 0;
  for (int y = 0; y < height; ++y) {
    const float* source = &rows[std::size_t(height - 1 - y) * std::size_t(width) * 4];
    for (int x = 0; x < width; ++x) {
      vec4 pixel(source[4 * x], source[4 * x + 1], source[4 * x + 2], source[4 * x + 3]);
      // The driver may return NaN (llvmpipe does for noperspective uvs at a grazing horizon);
      // texel's images never hold one, so it is zeroed here and counted in a note.
      for (int c = 0; c < 4; ++c) {
        if (!std::isfinite(pixel[c])) {
          pixel[c] = 0.0f;
          ++non_finite;
        }
      }
      frame.image.at(x, y) = pixel;
    }
  }
  if (non_finite > 0)
    frame.notes.push_back("the driver returned " + std::to_string(non_finite) +
                          " non-finite channel values (NaN or Inf); they are read back as 0");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return frame;
}

std::unique_ptr<GlRenderer> try_make_renderer(const GlContextOptions& options, std::string* why_not) {
  try {
    return std::make_unique<GlRenderer>(options);
  } catch (const GlUnavailable& error) {
    if (why_not != nullptr) *why_not = error.what();
    return nullptr;
  }
}

}  // namespace texel::gl
