#include "framework/scene/scene_writer.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/scene/json_reader.hpp"
#include "framework/scene/scene_loader.hpp"

namespace texel {
namespace {

namespace fs = std::filesystem;
using json::Json;

// ---- numbers -----------------------------------------------------------------------------

// The shortest decimal that reads back (as a double, then cast to float, as the loader does)
// to exactly `value`; the double of the float itself when the short form would round twice.
Json number(float value) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (error == std::errc()) {
    *end = '\0';
    const double parsed = std::strtod(buffer, nullptr);
    if (float(parsed) == value) return Json(parsed);
  }
  return Json(double(value));
}

Json vector_json(vec3 v) { return Json::array({number(v.x), number(v.y), number(v.z)}); }
Json color_json(vec4 c) { return Json::array({number(c.r), number(c.g), number(c.b), number(c.a)}); }

// ---- paths -------------------------------------------------------------------------------

std::string rebased(const std::string& file, const SceneRecipe& recipe, const fs::path& output_dir) {
  const fs::path original(file);
  std::error_code error;
  const fs::path absolute =
      fs::absolute(original.is_absolute() ? original : fs::path(recipe.base_dir) / original, error).lexically_normal();
  if (error) return file;
  const fs::path out = fs::absolute(output_dir.empty() ? fs::path(".") : output_dir, error).lexically_normal();
  if (error) return absolute.generic_string();
  const fs::path relative = absolute.lexically_relative(out);
  return relative.empty() ? absolute.generic_string() : relative.generic_string();
}

void rebase_paths(Json& document, const SceneRecipe& recipe, const fs::path& output_dir) {
  if (Json* textures = document.contains("textures") ? &document["textures"] : nullptr; textures && textures->is_object()) {
    for (auto& item : textures->items()) {
      Json& texture = item.value();
      if (texture.is_object() && texture.contains("file") && texture["file"].is_string()) {
        texture["file"] = rebased(texture["file"].get<std::string>(), recipe, output_dir);
      }
    }
  }
  if (Json* objects = document.contains("objects") ? &document["objects"] : nullptr; objects && objects->is_array()) {
    for (Json& object : *objects) {
      if (!object.is_object() || !object.contains("mesh")) continue;
      Json& mesh = object["mesh"];
      if (mesh.is_object() && mesh.contains("obj") && mesh["obj"].is_string()) {
        mesh["obj"] = rebased(mesh["obj"].get<std::string>(), recipe, output_dir);
      }
    }
  }
}

// ---- the parts written from the Scene ------------------------------------------------------

Json camera_json(const Camera& camera) {
  Json out = Json::object();
  out["eye"] = vector_json(camera.eye);
  out["target"] = vector_json(camera.target);
  out["up"] = vector_json(camera.up);
  out["fov_y_degrees"] = number(camera.fov_y_degrees);
  out["near"] = number(camera.near);
  out["far"] = number(camera.far);
  return out;
}

Json sampler_json(const Sampler& s) {
  Json out = Json::object();
  out["mag_filter"] = to_string(s.mag_filter);
  out["min_filter"] = to_string(s.min_filter);
  out["mip_mode"] = to_string(s.mip_mode);
  out["wrap_u"] = to_string(s.wrap.u);
  out["wrap_v"] = to_string(s.wrap.v);
  out["border_color"] = color_json(s.wrap.border_color);
  // Written only when not the default, so that files written before the key existed still match.
  if (s.footprint != FootprintFilter::Probes) out["footprint"] = to_string(s.footprint);
  out["max_anisotropy"] = number(s.max_anisotropy);
  out["lod_bias"] = number(s.lod_bias);
  out["min_lod"] = number(s.min_lod);
  out["max_lod"] = number(s.max_lod);
  return out;
}

// The loader gives "default" index 0 and every other name the next index in file order.
std::vector<std::string> sampler_names(const Json& document, std::size_t count) {
  std::vector<std::string> names{"default"};
  if (document.contains("samplers") && document["samplers"].is_object()) {
    for (const auto& item : document["samplers"].items()) {
      if (item.key() != "default") names.push_back(item.key());
    }
  }
  // Samplers the recipe does not name (none in practice; kept so nothing is dropped).
  for (std::size_t i = names.size(); i < count; ++i) names.push_back("sampler_" + std::to_string(i));
  return names;
}

// ---- comparison --------------------------------------------------------------------------

std::string show(float v) { return number(v).dump(); }
std::string show(int v) { return std::to_string(v); }
std::string show(const std::string& v) { return "\"" + v + "\""; }
std::string show(bool v) { return v ? "true" : "false"; }

class Differ {
 public:
  template <class T>
  bool same(const std::string& path, const T& a, const T& b) {
    if (!first_.empty()) return false;
    if (a == b) return true;
    first_ = path + ": " + show(a) + " vs " + show(b);
    return false;
  }
  bool same(const std::string& path, vec2 a, vec2 b) { return same(path + "/0", a.x, b.x) && same(path + "/1", a.y, b.y); }
  bool same(const std::string& path, vec3 a, vec3 b) {
    return same(path + "/0", a.x, b.x) && same(path + "/1", a.y, b.y) && same(path + "/2", a.z, b.z);
  }
  bool same(const std::string& path, vec4 a, vec4 b) {
    return same(path + "/0", a.x, b.x) && same(path + "/1", a.y, b.y) && same(path + "/2", a.z, b.z) &&
           same(path + "/3", a.w, b.w);
  }
  bool same(const std::string& path, const mat4& a, const mat4& b) {
    for (int c = 0; c < 4; ++c) {
      if (!same(path + "/column " + std::to_string(c), a[c], b[c])) return false;
    }
    return true;
  }
  template <class T>
  bool same_vector(const std::string& path, const std::vector<T>& a, const std::vector<T>& b) {
    if (!same(path + " count", int(a.size()), int(b.size()))) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!(a[i] == b[i])) return same(path + "/" + std::to_string(i), a[i], b[i]);
    }
    return true;
  }
  bool same_indices(const std::string& path, const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
    if (!same(path + " count", int(a.size()), int(b.size()))) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i] != b[i]) return same(path + "/" + std::to_string(i), int(a[i]), int(b[i]));
    }
    return true;
  }
  const std::string& first() const { return first_; }

 private:
  std::string first_;
};

void compare_sampler(Differ& d, const std::string& p, const Sampler& a, const Sampler& b) {
  d.same(p + "/mag_filter", std::string(to_string(a.mag_filter)), std::string(to_string(b.mag_filter)));
  d.same(p + "/min_filter", std::string(to_string(a.min_filter)), std::string(to_string(b.min_filter)));
  d.same(p + "/mip_mode", std::string(to_string(a.mip_mode)), std::string(to_string(b.mip_mode)));
  d.same(p + "/wrap_u", std::string(to_string(a.wrap.u)), std::string(to_string(b.wrap.u)));
  d.same(p + "/wrap_v", std::string(to_string(a.wrap.v)), std::string(to_string(b.wrap.v)));
  d.same(p + "/border_color", a.wrap.border_color, b.wrap.border_color);
  d.same(p + "/footprint", std::string(to_string(a.footprint)), std::string(to_string(b.footprint)));
  d.same(p + "/max_anisotropy", a.max_anisotropy, b.max_anisotropy);
  d.same(p + "/lod_bias", a.lod_bias, b.lod_bias);
  d.same(p + "/min_lod", a.min_lod, b.min_lod);
  d.same(p + "/max_lod", a.max_lod, b.max_lod);
}

void compare_binding(Differ& d, const std::string& p, const TextureBinding& a, const TextureBinding& b) {
  d.same(p + "/texture", a.texture, b.texture);
  d.same(p + "/sampler", a.sampler, b.sampler);
}

void compare_mesh(Differ& d, const std::string& p, const Mesh& a, const Mesh& b) {
  d.same(p + "/name", a.name, b.name);
  d.same_vector(p + "/positions", a.positions, b.positions);
  d.same_vector(p + "/normals", a.normals, b.normals);
  d.same_vector(p + "/uvs", a.uvs, b.uvs);
  d.same_indices(p + "/indices", a.indices, b.indices);
}

void compare_texture(Differ& d, const std::string& p, const Texture2D& a, const Texture2D& b) {
  d.same(p + "/name", a.name(), b.name());
  d.same(p + "/width", a.width(), b.width());
  d.same(p + "/height", a.height(), b.height());
  d.same_vector(p + "/texels", a.base().texels, b.base().texels);
}

}  // namespace

SceneRecipe SceneRecipe::from_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the scene file to copy its textures, meshes and lights from");
  std::ostringstream text;
  text << in.rdbuf();
  return {text.str(), path, fs::path(path).parent_path().string()};
}

std::string scene_to_json(const Scene& scene, const SceneRecipe& recipe, const std::string& output_dir,
                          const std::string& description) {
  Json document = json::parse_document(recipe.text, recipe.source);
  if (!document.is_object()) throw InputError(recipe.source + ": /: expected a scene (a JSON object)");
  rebase_paths(document, recipe, fs::path(output_dir));

  Json out = Json::object();
  out["description"] = description.empty() && document.contains("description") ? document["description"] : Json(description);
  out["width"] = scene.width;
  out["height"] = scene.height;
  out["background"] = color_json(scene.background);
  out["color_conversion"] = scene.color_conversion;
  out["camera"] = camera_json(scene.camera);
  if (document.contains("textures")) out["textures"] = document["textures"];
  const std::vector<std::string> names = sampler_names(document, scene.samplers.size());
  Json samplers = Json::object();
  for (std::size_t i = 0; i < scene.samplers.size(); ++i) samplers[names[i]] = sampler_json(scene.samplers[i]);
  out["samplers"] = samplers;
  for (const char* key : {"materials", "objects", "lights"}) {
    if (document.contains(key)) out[key] = document[key];
  }
  return out.dump(2) + "\n";
}

void write_scene(const std::string& path, const Scene& scene, const SceneRecipe& recipe, const std::string& description) {
  const fs::path target(path);
  const std::string text = scene_to_json(scene, recipe, target.parent_path().string(), description);
  std::error_code error;
  if (!target.parent_path().empty()) fs::create_directories(target.parent_path(), error);
  const fs::path temporary = target.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) {
      fs::remove(temporary, error);
      throw InputError(path + ": cannot write the scene file");
    }
  }
  fs::rename(temporary, target, error);
  if (error) {
    fs::remove(temporary, error);
    throw InputError(path + ": cannot write the scene file: " + error.message());
  }
  std::string difference;
  try {
    difference = scene_difference(scene, load_scene(path));
  } catch (const InputError& e) {
    difference = std::string("it does not load: ") + e.what();
  }
  if (!difference.empty()) {
    fs::remove(target, error);
    throw InputError(path + ": the saved scene would not reproduce this one (" + difference + "), so it was not kept");
  }
}

std::string scene_difference(const Scene& a, const Scene& b) {
  Differ d;
  d.same("width", a.width, b.width);
  d.same("height", a.height, b.height);
  d.same("background", a.background, b.background);
  d.same("color_conversion", a.color_conversion, b.color_conversion);
  d.same("camera/eye", a.camera.eye, b.camera.eye);
  d.same("camera/target", a.camera.target, b.camera.target);
  d.same("camera/up", a.camera.up, b.camera.up);
  d.same("camera/fov_y_degrees", a.camera.fov_y_degrees, b.camera.fov_y_degrees);
  d.same("camera/near", a.camera.near, b.camera.near);
  d.same("camera/far", a.camera.far, b.camera.far);

  d.same("samplers count", int(a.samplers.size()), int(b.samplers.size()));
  for (std::size_t i = 0; i < a.samplers.size() && d.first().empty(); ++i) {
    compare_sampler(d, "samplers/" + std::to_string(i), a.samplers[i], b.samplers[i]);
  }
  d.same("textures count", int(a.textures.size()), int(b.textures.size()));
  for (std::size_t i = 0; i < a.textures.size() && d.first().empty(); ++i) {
    if (!a.textures[i] || !b.textures[i]) {
      d.same("textures/" + std::to_string(i) + " present", bool(a.textures[i]), bool(b.textures[i]));
      continue;
    }
    compare_texture(d, "textures/" + std::to_string(i), *a.textures[i], *b.textures[i]);
  }
  d.same("materials count", int(a.materials.size()), int(b.materials.size()));
  for (std::size_t i = 0; i < a.materials.size() && d.first().empty(); ++i) {
    const Material &x = a.materials[i], &y = b.materials[i];
    const std::string p = "materials/" + std::to_string(i);
    d.same(p + "/name", x.name, y.name);
    d.same(p + "/model", int(x.model), int(y.model));
    d.same(p + "/base_color", x.base_color, y.base_color);
    compare_binding(d, p + "/base_texture", x.base_texture, y.base_texture);
    compare_binding(d, p + "/specular_texture", x.specular_texture, y.specular_texture);
    compare_binding(d, p + "/normal_texture", x.normal_texture, y.normal_texture);
    d.same(p + "/ambient", x.ambient, y.ambient);
    d.same(p + "/specular_color", x.specular_color, y.specular_color);
    d.same(p + "/shininess", x.shininess, y.shininess);
    d.same(p + "/cull", int(x.cull), int(y.cull));
    d.same(p + "/blend", int(x.blend), int(y.blend));
  }
  d.same("objects count", int(a.objects.size()), int(b.objects.size()));
  for (std::size_t i = 0; i < a.objects.size() && d.first().empty(); ++i) {
    const Object &x = a.objects[i], &y = b.objects[i];
    const std::string p = "objects/" + std::to_string(i);
    d.same(p + "/name", x.name, y.name);
    d.same(p + "/transform", x.transform, y.transform);
    d.same(p + "/material", x.material, y.material);
    if (!x.mesh || !y.mesh) {
      d.same(p + "/mesh present", bool(x.mesh), bool(y.mesh));
      continue;
    }
    if (x.mesh != y.mesh) compare_mesh(d, p + "/mesh", *x.mesh, *y.mesh);
  }
  d.same("lights count", int(a.lights.size()), int(b.lights.size()));
  for (std::size_t i = 0; i < a.lights.size() && d.first().empty(); ++i) {
    const Light &x = a.lights[i], &y = b.lights[i];
    const std::string p = "lights/" + std::to_string(i);
    d.same(p + "/name", x.name, y.name);
    d.same(p + "/type", int(x.type), int(y.type));
    d.same(p + "/direction", x.direction, y.direction);
    d.same(p + "/position", x.position, y.position);
    d.same(p + "/color", x.color, y.color);
    d.same(p + "/intensity", x.intensity, y.intensity);
    d.same(p + "/casts_shadows", x.casts_shadows, y.casts_shadows);
    d.same(p + "/shadow_map_size", x.shadow_map_size, y.shadow_map_size);
    d.same(p + "/shadow_bias", x.shadow_bias, y.shadow_bias);
    d.same(p + "/shadow_slope_bias", x.shadow_slope_bias, y.shadow_slope_bias);
  }
  return d.first();
}

}  // namespace texel
