#include "framework/render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <set>

#include "framework/labs/placeholder.hpp"
#include "framework/mesh/tangents.hpp"
#include "framework/render/bounds.hpp"
#include "framework/render/debug_shaders.hpp"
#include "framework/render/lab_sphere_uvs.hpp"
#include "framework/render/material_shaders.hpp"
#include "framework/render/shadow_pass.hpp"
#include "labs/01_uv_mapping/uv_mapping.hpp"

namespace texel {

namespace {

using Clock = std::chrono::steady_clock;

bool is_periodic(Wrap wrap) { return wrap == Wrap::Repeat || wrap == Wrap::MirroredRepeat; }

// Setup may rebase uv on an axis only if every texture the material reads wraps periodically there.
void set_periodic_axes(const Scene& scene, const Material& material, DrawCall& draw) {
  draw.periodic_u = draw.periodic_v = true;
  for (const TextureBinding* binding : {&material.base_texture, &material.specular_texture, &material.normal_texture}) {
    if (!binding->bound()) continue;
    const WrapModes& wrap = scene.samplers[std::size_t(binding->sampler)].wrap;
    draw.periodic_u = draw.periodic_u && is_periodic(wrap.u);
    draw.periodic_v = draw.periodic_v && is_periodic(wrap.v);
  }
}

bool wants_normal_map(const Material& material) {
  return material.model == MaterialModel::BlinnPhong && material.normal_texture.bound();
}

// Tangent frames are built in place, once per mesh, and only for meshes a visible normal-mapped
// material uses. The lock keeps two renders of one scene (the viewer's student and reference
// panes) from building the same frames at once.
std::mutex tangent_mutex;

// Which frame resources exist now, for the statistics.
void report_textures(const Scene& scene, const std::vector<const Material*>& visible_materials,
                     const std::vector<bool>& built_before, FrameStats& stats) {
  std::set<int> reported;
  for (const Material* material : visible_materials) {
    for (const TextureBinding* binding :
         {&material->base_texture, &material->specular_texture, &material->normal_texture}) {
      if (!binding->bound() || !reported.insert(binding->texture).second) continue;
      const Texture2D& texture = *scene.textures[std::size_t(binding->texture)];
      if (texture.pyramid_built()) {
        stats.resources_built.push_back("pyramid " + texture.name() + " (" + std::to_string(texture.level_count()) +
                                        " levels" + (built_before[std::size_t(binding->texture)] ? ", built by an earlier frame" : "") +
                                        ")");
      } else if (const Sampler& sampler = scene.samplers[std::size_t(binding->sampler)];
                 sampler.mip_mode == MipMode::None && sampler.footprint == FootprintFilter::Probes) {  // EWA mipmaps anyway
        stats.resources_skipped.push_back("pyramid " + texture.name() + ": its sampler does not mipmap");
      } else {
        stats.resources_skipped.push_back("pyramid " + texture.name() + ": never minified");
      }
    }
  }
}

// Shades a draw whose vertex data came from an unfinished step: marking every fragment makes
// the pipeline paint it with the placeholder checker.
class PlaceholderShader final : public FragmentShader {
 public:
  explicit PlaceholderShader(const char* step) : step_(step) {}
  vec4 shade(const Fragment&, ShadingCounters&) const override {
    lab_placeholder(step_);
    return vec4(0.0f, 0.0f, 0.0f, 1.0f);
  }

 private:
  const char* step_;
};

}  // namespace

Frame render_scene(const Scene& scene, const RenderOptions& options) { return render_scene(scene, options, Frame{}); }

Frame render_scene(const Scene& scene, const RenderOptions& options, Frame&& previous) {
  const auto frame_start = Clock::now();
  const int width = options.width > 0 ? options.width : scene.width;
  const int height = options.height > 0 ? options.height : scene.height;
  const SamplingLabs labs = SamplingLabs::from(options.pipeline.labs);

  Frame frame;
  FrameStats& stats = frame.stats;
  std::vector<bool> pyramids_built_before;
  for (const auto& texture : scene.textures) pyramids_built_before.push_back(texture->pyramid_built());

  const mat4 view = view_matrix(scene.camera);
  const mat4 projection = projection_matrix(scene.camera, float(width) / float(height));
  const mat4 view_projection = projection * view;

  // ---- plan: what is visible, and what the visible objects need ----------------------------
  Bounds scene_bounds;
  std::vector<const Object*> visible;
  std::vector<const Material*> visible_materials;
  bool any_visible_lit = false;
  for (const Object& object : scene.objects) {
    const Bounds bounds = world_bounds(*object.mesh, object.transform);
    scene_bounds.include(bounds);
    if (!may_be_visible(bounds, view_projection)) {
      stats.passes_skipped.push_back({"draw " + object.name, "outside the camera's view"});
      continue;
    }
    visible.push_back(&object);
    const Material& material = scene.materials[std::size_t(object.material)];
    visible_materials.push_back(&material);
    any_visible_lit = any_visible_lit || material.model == MaterialModel::BlinnPhong;
  }

  for (const Object* object : visible) {
    const Material& material = scene.materials[std::size_t(object->material)];
    if (!wants_normal_map(material)) continue;
    Mesh& mesh = *object->mesh;
    if (mesh.uvs.empty() || mesh.normals.empty()) {
      stats.resources_skipped.push_back("tangents " + mesh.name + ": the mesh has no uvs or normals");
      continue;
    }
    std::lock_guard lock(tangent_mutex);
    if (mesh.tangents.size() != mesh.positions.size()) {
      compute_tangents(mesh);
      stats.resources_built.push_back("tangents " + mesh.name);
    }
  }

  // ---- shadow depth passes -------------------------------------------------------------------
  std::vector<std::unique_ptr<ShadowMap>> shadow_maps;
  std::vector<ShadedLight> shaded_lights;
  for (const Light& light : scene.lights) {
    ShadedLight shaded{&light, nullptr};
    const std::string pass_name = "shadow " + light.name;
    if (!light.casts_shadows) {
      stats.passes_skipped.push_back({pass_name, "the light casts no shadows"});
    } else if (!any_visible_lit) {
      stats.passes_skipped.push_back({pass_name, "no visible object is lit"});
    } else if (options.output != FrameOutput::Color) {
      stats.passes_skipped.push_back({pass_name, "the frame shows an intermediate buffer, not light"});
    } else {
      PassDesc pass;
      pass.name = pass_name;
      const mat4 light_matrix = light_view_projection(light, scene_bounds);
      pass.projection = light_matrix;  // view stays identity: the light matrix is complete
      for (const Object& object : scene.objects) {
        DrawCall draw;
        draw.mesh = object.mesh.get();
        draw.model = object.transform;
        draw.cull = CullMode::None;  // closed and open meshes both cast
        draw.depth_bias_slope = light.shadow_slope_bias;
        draw.depth_bias_constant = 0.0f;
        pass.draws.push_back(draw);
      }
      RenderTarget depth = RenderTarget::depth_only(light.shadow_map_size, light.shadow_map_size);
      stats.passes_ran.push_back(run_pass(depth, pass, options.pipeline));
      auto map = std::make_unique<ShadowMap>();
      map->width = depth.width;
      map->height = depth.height;
      map->depth = std::move(depth.depth);
      map->light_view_projection = light_matrix;
      map->bias = light.shadow_bias;
      shaded.shadow = map.get();
      shadow_maps.push_back(std::move(map));
    }
    shaded_lights.push_back(shaded);
  }

  // ---- main view -----------------------------------------------------------------------------
  PassDesc main_pass;
  main_pass.name = "main";
  main_pass.view = view;
  main_pass.projection = projection;
  main_pass.clear_color = options.output == FrameOutput::Color ? scene.background : vec4(0.0f);
  main_pass.store_depth = false;  // the frame is its color: nothing reads this depth
  std::vector<std::unique_ptr<FragmentShader>> shaders;
  // Lecture spheres take their uvs from lab 01's sphere_uv, the reference's too: then a student
  // body that computes what the reference does gives the reference's image bit for bit.
  const SphereUvFunction sphere_uv = uv_mapping::functions(options.pipeline.labs).sphere_uv;
  const bool student_sphere_uv = sphere_uv != uv_mapping::functions(LabImpl::Reference).sphere_uv;
  std::vector<std::unique_ptr<Mesh>> lab_meshes;
  for (const Object* object : visible) {
    const Material& material = scene.materials[std::size_t(object->material)];
    const Mesh* mesh = object->mesh.get();
    const char* unfinished_step = nullptr;
    if (mesh->lecture_sphere) {
      auto copy = std::make_unique<Mesh>(*mesh);
      reset_placeholder();
      copy->uvs = lab_sphere_uvs(*mesh, sphere_uv);
      if (placeholder_hit()) unfinished_step = placeholder_step();
      reset_placeholder();
      if (student_sphere_uv) stats.resources_built.push_back("uvs " + mesh->name + " from the student's sphere_uv (L01.1)");
      mesh = lab_meshes.emplace_back(std::move(copy)).get();
    }
    if (unfinished_step) {
      shaders.push_back(std::make_unique<PlaceholderShader>(unfinished_step));
    } else if (options.output != FrameOutput::Color) {
      shaders.push_back(std::make_unique<DebugShader>(scene, material, options.output, scene.camera.eye, labs));
    } else if (material.model == MaterialModel::Unlit) {
      shaders.push_back(std::make_unique<UnlitShader>(scene, material, labs));
    } else {
      shaders.push_back(
          std::make_unique<BlinnPhongShader>(scene, material, shaded_lights, scene.camera.eye, labs));
    }
    DrawCall draw;
    draw.mesh = mesh;
    draw.model = object->transform;
    draw.shader = shaders.back().get();
    draw.cull = material.cull;
    draw.blend = options.output == FrameOutput::Color ? material.blend : BlendMode::Opaque;
    draw.depth_write = draw.blend == BlendMode::Opaque;
    draw.needs_tangents = wants_normal_map(material) && object->mesh->tangents.size() == object->mesh->positions.size();
    set_periodic_axes(scene, material, draw);
    main_pass.draws.push_back(draw);
  }
  // The pass clears every tile itself (in its tile buffers), so the target needs no fill
  // first: depth comes from this thread's buffer of the last frame (kept, so a stream of frames
  // allocates no depth buffer; the pass does not store to it), and the color buffer becomes the
  // frame's image without a copy (what color_image() would return).
  thread_local std::vector<float> depth_buffer;
  RenderTarget target;
  target.width = std::max(width, 0);
  target.height = std::max(height, 0);
  const std::size_t pixels = std::size_t(target.width) * std::size_t(target.height);
  // Every pixel is overwritten by its tile's clear, so a recycled buffer of the right size is
  // used as it is (a resize would zero-fill 16 bytes per pixel on one thread first).
  target.color = std::move(previous.image.pixels);
  target.color.resize(pixels);
  depth_buffer.resize(pixels);
  target.depth.swap(depth_buffer);
  stats.passes_ran.push_back(run_pass(target, main_pass, options.pipeline));
  target.depth.swap(depth_buffer);
  frame.image.width = target.width;
  frame.image.height = target.height;
  frame.image.pixels = std::move(target.color);

  report_textures(scene, visible_materials, pyramids_built_before, stats);
  stats.milliseconds = std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count();
  return frame;
}

}  // namespace texel
