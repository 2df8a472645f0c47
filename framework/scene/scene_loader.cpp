#include "framework/scene/scene_loader.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <glm/gtc/matrix_inverse.hpp>

#include "framework/core/error.hpp"
#include "framework/image/image_io.hpp"
#include "framework/mesh/obj_loader.hpp"
#include "framework/mesh/primitives.hpp"
#include "framework/scene/json_reader.hpp"
#include "framework/scene/transform.hpp"
#include "framework/texture/procedural.hpp"

namespace texel {
namespace {

namespace fs = std::filesystem;
using json::Json;
using json::Location;
using json::ObjectReader;

constexpr int max_output_size = 16384;
constexpr int max_texture_size = 8192;  // procedural textures, per side
// World positions beyond this carry no float precision worth having, and keeping them small
// keeps every product in the pipeline (view, projection, clipping) far from overflow.
constexpr double max_coordinate = 1e9;

std::string format(double value);

// A position (eye, target, light) within the world's coordinate range.
vec3 read_position(const Json& value, const Location& where) {
  const vec3 p = json::read_vec3(value, where);
  for (int i = 0; i < 3; ++i) {
    if (std::abs(p[i]) > max_coordinate) {
      where.child(std::size_t(i)).fail("coordinates are limited to +-1e9 (float precision), got " +
                                       json::describe(value[std::size_t(i)]));
    }
  }
  return p;
}

std::string joined_names(const std::map<std::string, int>& names) {
  std::string text;
  for (const auto& [name, index] : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none defined" : text;
}

std::string format(double value) { return Json(value).dump(); }

// A mesh and the material it is drawn with, for objects that expand into several parts
// (an OBJ with several MTL materials).
struct MeshPart {
  std::shared_ptr<Mesh> mesh;
  int material = 0;
  std::string suffix;  // appended to the object's name when there are several parts
};

class SceneReader {
 public:
  SceneReader(std::string source, fs::path base_dir) : source_(std::move(source)), base_dir_(std::move(base_dir)) {}

  Scene read(const Json& document) {
    const Location root{&source_, ""};
    ObjectReader top(document, root,
                     {"description", "width", "height", "background", "color_conversion", "camera", "textures",
                      "samplers", "materials", "objects", "lights"},
                     "a scene");
    scene_.source = source_;
    scene_.materials[0].name = "default";
    sampler_names_["default"] = 0;
    material_names_["default"] = 0;

    if (const Json* v = top.find("description")) json::read_string(*v, top.at("description"));
    if (const Json* v = top.find("width")) scene_.width = json::read_int(*v, top.at("width"), 1, max_output_size);
    if (const Json* v = top.find("height")) scene_.height = json::read_int(*v, top.at("height"), 1, max_output_size);
    if (const Json* v = top.find("background")) scene_.background = json::read_color(*v, top.at("background"));
    // Read before the textures: it decides how their files are decoded.
    if (const Json* v = top.find("color_conversion")) {
      scene_.color_conversion = json::read_bool(*v, top.at("color_conversion"));
    }
    if (const Json* v = top.find("camera")) scene_.camera = read_camera(*v, top.at("camera"));
    if (const Json* v = top.find("textures")) read_named(*v, top.at("textures"), "textures", &SceneReader::read_texture);
    if (const Json* v = top.find("samplers")) read_named(*v, top.at("samplers"), "samplers", &SceneReader::read_sampler);
    if (const Json* v = top.find("materials")) {
      read_named(*v, top.at("materials"), "materials", &SceneReader::read_material);
    }
    if (const Json* v = top.find("objects")) {
      json::require_array(*v, top.at("objects"));
      for (std::size_t i = 0; i < v->size(); ++i) read_object((*v)[i], top.at("objects").child(i), i);
    }
    if (const Json* v = top.find("lights")) {
      json::require_array(*v, top.at("lights"));
      for (std::size_t i = 0; i < v->size(); ++i) read_light((*v)[i], top.at("lights").child(i), i);
    }
    return std::move(scene_);
  }

 private:
  using NamedReader = void (SceneReader::*)(const std::string& name, const Json& value, const Location& where);

  void read_named(const Json& value, const Location& where, const char* what, NamedReader reader) {
    if (!value.is_object()) {
      where.fail(std::string("expected an object of named ") + what + " ({\"name\": {...}}), got " +
                 json::describe(value));
    }
    for (const auto& item : value.items()) {
      const Location at = where.child(item.key());
      if (item.key().empty()) at.fail("a name must not be empty");
      (this->*reader)(item.key(), item.value(), at);
    }
  }

  fs::path resolve(const std::string& relative) const {
    const fs::path path(relative);
    return (path.is_absolute() ? path : base_dir_ / path).lexically_normal();
  }

  // ---- camera -------------------------------------------------------------------------------

  Camera read_camera(const Json& value, const Location& where) {
    ObjectReader r(value, where, {"eye", "target", "up", "fov_y_degrees", "near", "far"}, "a camera");
    Camera camera;
    if (const Json* v = r.find("eye")) camera.eye = read_position(*v, r.at("eye"));
    if (const Json* v = r.find("target")) camera.target = read_position(*v, r.at("target"));
    if (const Json* v = r.find("up")) camera.up = json::read_vec3(*v, r.at("up"));
    if (const Json* v = r.find("fov_y_degrees")) {
      camera.fov_y_degrees = json::read_float(*v, r.at("fov_y_degrees"));
      if (!(camera.fov_y_degrees > 0.0f && camera.fov_y_degrees < 180.0f)) {
        r.at("fov_y_degrees").fail("the field of view must lie strictly between 0 and 180 degrees, got " +
                                   json::describe(*v));
      }
    }
    if (const Json* v = r.find("near")) camera.near = json::read_positive_float(*v, r.at("near"));
    if (const Json* v = r.find("far")) {
      camera.far = json::read_positive_float(*v, r.at("far"));
      if (camera.far > max_coordinate) r.at("far").fail("far is limited to 1e9 (float precision)");
    }
    if (!(camera.near < camera.far)) {
      r.at(r.has("far") ? "far" : "near")
          .fail("near (" + format(camera.near) + ") must be less than far (" + format(camera.far) + ")");
    }
    const dvec3 view = dvec3(camera.target) - dvec3(camera.eye);
    const double distance = glm::length(view);
    if (!(distance > 0.0) || !std::isfinite(distance)) {
      r.at(r.has("target") ? "target" : "eye").fail("the target must differ from the eye");
    }
    const double up_length = glm::length(dvec3(camera.up));
    if (!(up_length > 0.0) || !std::isfinite(up_length)) r.at("up").fail("up must not be the zero vector");
    const double sine = glm::length(glm::cross(view / distance, dvec3(camera.up) / up_length));
    if (!(sine > 1e-6)) r.at("up").fail("up is parallel to the view direction (eye to target)");
    return camera;
  }

  // ---- textures -----------------------------------------------------------------------------

  int add_texture(const std::string& name, TextureLevel level) {
    scene_.textures.push_back(std::make_shared<Texture2D>(name, std::move(level)));
    return int(scene_.textures.size()) - 1;
  }

  ColorEncoding file_encoding(bool is_color) const {
    return is_color && scene_.color_conversion ? ColorEncoding::Srgb : ColorEncoding::Linear;
  }

  // Loads an image file as a texture; errors are reported at `where`.
  int load_texture_file(const std::string& name, const fs::path& resolved, bool is_color, const Location& where) {
    std::error_code error;
    if (!fs::exists(resolved, error)) where.fail("file not found: " + resolved.string());
    if (!fs::is_regular_file(resolved, error)) where.fail("not a regular file: " + resolved.string());
    Image image;
    try {
      image = load_image(resolved.string(), file_encoding(is_color));
    } catch (const InputError& e) {
      where.fail(e.what());
    }
    return add_texture(name, level_from_image(image));
  }

  void read_texture(const std::string& name, const Json& value, const Location& where) {
    if (!value.is_object()) where.fail("expected a texture (a JSON object), got " + json::describe(value));
    const bool from_file = value.contains("file");
    const bool procedural = value.contains("procedural");
    if (from_file == procedural) {
      where.fail("a texture needs exactly one of \"file\" (an image) or \"procedural\" (checker, grid, noise)");
    }
    int index = -1;
    if (from_file) {
      ObjectReader r(value, where, {"file", "encoding"}, "a file texture");
      const std::string file = json::read_name(r.require("file"), r.at("file"));
      bool is_color = true;
      if (const Json* v = r.find("encoding")) {
        is_color = json::read_choice<bool>(*v, r.at("encoding"), {{"srgb", true}, {"linear", false}});
      }
      index = load_texture_file(name, resolve(file), is_color, r.at("file"));
    } else {
      enum class Kind { Checker, Grid, Noise };
      const Kind kind = json::read_choice<Kind>(value["procedural"], where.child("procedural"),
                                                {{"checker", Kind::Checker}, {"grid", Kind::Grid}, {"noise", Kind::Noise}});
      std::vector<std::string> keys{"procedural", "size"};
      if (kind == Kind::Checker) keys.insert(keys.end(), {"cells", "color_a", "color_b"});
      if (kind == Kind::Grid) keys.insert(keys.end(), {"spacing", "line_width", "line_color", "background"});
      if (kind == Kind::Noise) keys.insert(keys.end(), {"cells", "octaves", "seed", "color_a", "color_b"});
      const char* what = kind == Kind::Checker ? "a checker texture" : kind == Kind::Grid ? "a grid texture" : "a noise texture";
      ObjectReader r(value, where, keys, what);

      ivec2 size(256);
      if (const Json* v = r.find("size")) size = json::read_int_pair(*v, r.at("size"), 1, max_texture_size);
      const int longest = std::max(size.x, size.y);
      auto color = [&](const char* key, vec4 fallback) {
        const Json* v = r.find(key);
        return v ? json::read_color(*v, r.at(key)) : fallback;
      };
      const vec4 white(1.0f), black(0.0f, 0.0f, 0.0f, 1.0f);
      TextureLevel level;
      if (kind == Kind::Checker) {
        ivec2 cells(8);
        if (const Json* v = r.find("cells")) {
          cells = json::read_int_pair(*v, r.at("cells"), 1, max_texture_size);
          if (cells.x > size.x || cells.y > size.y) r.at("cells").fail("more cells than texels along an axis");
        }
        level = make_checker(size.x, size.y, cells.x, cells.y, color("color_a", white), color("color_b", black));
      } else if (kind == Kind::Grid) {
        int spacing = 32, line_width = 2;
        if (const Json* v = r.find("spacing")) spacing = json::read_int(*v, r.at("spacing"), 1, longest);
        if (const Json* v = r.find("line_width")) line_width = json::read_int(*v, r.at("line_width"), 1, spacing);
        if (line_width > spacing) r.at("spacing").fail("the spacing must be at least the line width");
        level = make_grid(size.x, size.y, spacing, line_width, color("line_color", white), color("background", black));
      } else {
        int cells = 8, octaves = 4, seed = 1;
        if (const Json* v = r.find("cells")) cells = json::read_int(*v, r.at("cells"), 1, longest);
        if (const Json* v = r.find("octaves")) octaves = json::read_int(*v, r.at("octaves"), 1, 16);
        if (const Json* v = r.find("seed")) seed = json::read_int(*v, r.at("seed"), 0, 2147483647);
        level = make_noise(size.x, size.y, cells, octaves, std::uint32_t(seed), color("color_a", black),
                           color("color_b", white));
      }
      index = add_texture(name, std::move(level));
    }
    texture_names_[name] = index;
  }

  // ---- samplers -----------------------------------------------------------------------------

  template <class Enum>
  static Enum read_parsed(const Json& value, const Location& where, bool (*parse)(const std::string&, Enum&),
                          const char* known) {
    const std::string name = json::read_string(value, where);
    Enum result{};
    if (!parse(name, result)) where.fail(std::string("expected one of ") + known + ", got \"" + name + "\"");
    return result;
  }

  void read_sampler(const std::string& name, const Json& value, const Location& where) {
    ObjectReader r(value, where,
                   {"mag_filter", "min_filter", "mip_mode", "wrap_u", "wrap_v", "border_color", "footprint",
                    "max_anisotropy", "lod_bias", "min_lod", "max_lod"},
                   "a sampler");
    Sampler s;
    const char* filters = "nearest, linear";
    const char* wraps = "repeat, mirrored_repeat, clamp_to_edge, clamp_to_border";
    if (const Json* v = r.find("mag_filter")) s.mag_filter = read_parsed(*v, r.at("mag_filter"), &parse_filter, filters);
    if (const Json* v = r.find("min_filter")) s.min_filter = read_parsed(*v, r.at("min_filter"), &parse_filter, filters);
    if (const Json* v = r.find("mip_mode")) {
      s.mip_mode = read_parsed(*v, r.at("mip_mode"), &parse_mip_mode, "none, nearest, linear");
    }
    if (const Json* v = r.find("wrap_u")) s.wrap.u = read_parsed(*v, r.at("wrap_u"), &parse_wrap, wraps);
    if (const Json* v = r.find("wrap_v")) s.wrap.v = read_parsed(*v, r.at("wrap_v"), &parse_wrap, wraps);
    if (const Json* v = r.find("border_color")) s.wrap.border_color = json::read_color(*v, r.at("border_color"));
    if (const Json* v = r.find("footprint")) {
      s.footprint = read_parsed(*v, r.at("footprint"), &parse_footprint, "probes, ewa");
    }
    if (const Json* v = r.find("max_anisotropy")) s.max_anisotropy = json::read_float(*v, r.at("max_anisotropy"), 1.0, 16.0);
    if (const Json* v = r.find("lod_bias")) s.lod_bias = json::read_float(*v, r.at("lod_bias"), -16.0, 16.0);
    if (const Json* v = r.find("min_lod")) s.min_lod = json::read_float(*v, r.at("min_lod"), -1000.0, 1000.0);
    if (const Json* v = r.find("max_lod")) s.max_lod = json::read_float(*v, r.at("max_lod"), -1000.0, 1000.0);
    if (!(s.min_lod <= s.max_lod)) {
      r.at(r.has("max_lod") ? "max_lod" : "min_lod")
          .fail("min_lod (" + format(s.min_lod) + ") must not exceed max_lod (" + format(s.max_lod) + ")");
    }
    if (name == "default") {
      scene_.samplers[0] = s;
    } else {
      scene_.samplers.push_back(s);
      sampler_names_[name] = int(scene_.samplers.size()) - 1;
    }
  }

  // ---- materials ----------------------------------------------------------------------------

  int find_name(const std::map<std::string, int>& names, const Json& value, const Location& where, const char* what) {
    const std::string name = json::read_name(value, where);
    const auto it = names.find(name);
    if (it == names.end()) {
      where.fail(std::string("unknown ") + what + " \"" + name + "\" (" + what + "s: " + joined_names(names) + ")");
    }
    return it->second;
  }

  // "name" (default sampler) or {"texture": "name", "sampler": "name"}.
  TextureBinding read_binding(const Json& value, const Location& where) {
    TextureBinding binding;
    if (value.is_string()) {
      binding.texture = find_name(texture_names_, value, where, "texture");
      return binding;
    }
    ObjectReader r(value, where, {"texture", "sampler"}, "a texture binding (or a texture name)");
    binding.texture = find_name(texture_names_, r.require("texture"), r.at("texture"), "texture");
    if (const Json* v = r.find("sampler")) binding.sampler = find_name(sampler_names_, *v, r.at("sampler"), "sampler");
    return binding;
  }

  void read_material(const std::string& name, const Json& value, const Location& where) {
    if (!value.is_object()) where.fail("expected a material (a JSON object), got " + json::describe(value));
    Material m;
    m.name = name;
    if (value.contains("model")) {
      m.model = json::read_choice<MaterialModel>(value["model"], where.child("model"),
                                                 {{"unlit", MaterialModel::Unlit}, {"blinn_phong", MaterialModel::BlinnPhong}});
    }
    std::vector<std::string> keys{"model", "base_color", "base_texture", "cull", "blend"};
    if (m.model == MaterialModel::BlinnPhong) {
      keys.insert(keys.end(), {"specular_texture", "normal_texture", "ambient", "specular_color", "shininess"});
    }
    ObjectReader r(value, where, keys, m.model == MaterialModel::Unlit ? "an unlit material" : "a blinn_phong material");
    if (const Json* v = r.find("base_color")) m.base_color = json::read_color(*v, r.at("base_color"));
    if (const Json* v = r.find("base_texture")) m.base_texture = read_binding(*v, r.at("base_texture"));
    if (const Json* v = r.find("specular_texture")) m.specular_texture = read_binding(*v, r.at("specular_texture"));
    if (const Json* v = r.find("normal_texture")) m.normal_texture = read_binding(*v, r.at("normal_texture"));
    if (const Json* v = r.find("ambient")) m.ambient = json::read_rgb(*v, r.at("ambient"));
    if (const Json* v = r.find("specular_color")) m.specular_color = json::read_rgb(*v, r.at("specular_color"));
    if (const Json* v = r.find("shininess")) m.shininess = json::read_float(*v, r.at("shininess"), 0.0, 100000.0);
    if (const Json* v = r.find("cull")) {
      m.cull = json::read_choice<CullMode>(*v, r.at("cull"),
                                           {{"none", CullMode::None}, {"back", CullMode::Back}, {"front", CullMode::Front}});
    }
    if (const Json* v = r.find("blend")) {
      m.blend = json::read_choice<BlendMode>(
          *v, r.at("blend"), {{"opaque", BlendMode::Opaque}, {"alpha", BlendMode::Alpha}, {"additive", BlendMode::Additive}});
    }
    if (name == "default") {
      scene_.materials[0] = m;
    } else {
      scene_.materials.push_back(m);
      material_names_[name] = int(scene_.materials.size()) - 1;
    }
  }

  // ---- meshes -------------------------------------------------------------------------------

  struct UvTransform {
    vec2 scale{1.0f};
    vec2 offset{0.0f};
    bool identity() const { return scale == vec2(1.0f) && offset == vec2(0.0f); }
  };

  static UvTransform read_uv_transform(const ObjectReader& r) {
    UvTransform uv;
    if (const Json* v = r.find("uv_scale")) {
      uv.scale = v->is_number() ? vec2(json::read_float(*v, r.at("uv_scale"))) : json::read_vec2(*v, r.at("uv_scale"));
    }
    if (const Json* v = r.find("uv_offset")) uv.offset = json::read_vec2(*v, r.at("uv_offset"));
    return uv;
  }

  static void apply(const UvTransform& uv, Mesh& mesh) {
    if (uv.identity()) return;
    for (vec2& coordinate : mesh.uvs) coordinate = coordinate * uv.scale + uv.offset;
    // Transformed uvs are no longer the sphere parametrization lab 01's sphere_uv computes, so
    // the renderer keeps them as they are.
    mesh.lecture_sphere = false;
  }

  std::shared_ptr<Mesh> read_primitive(const Json& value, const Location& where) {
    enum class Kind { Plane, Quad, Cube, Sphere, Torus };
    const Kind kind = json::read_choice<Kind>(
        value["primitive"], where.child("primitive"),
        {{"plane", Kind::Plane}, {"quad", Kind::Quad}, {"cube", Kind::Cube}, {"sphere", Kind::Sphere}, {"torus", Kind::Torus}});
    std::vector<std::string> keys{"primitive", "uv_scale", "uv_offset"};
    if (kind == Kind::Plane) keys.insert(keys.end(), {"half_size", "segments"});
    if (kind == Kind::Sphere) keys.insert(keys.end(), {"radius", "slices", "stacks"});
    if (kind == Kind::Torus) keys.insert(keys.end(), {"major_radius", "minor_radius", "major_segments", "minor_segments"});
    ObjectReader r(value, where, keys, "a " + value["primitive"].get<std::string>() + " mesh");
    UvTransform uv = read_uv_transform(r);

    const std::string key = value.dump();
    if (const auto it = mesh_cache_.find(key); it != mesh_cache_.end()) return it->second;

    auto positive = [&](const char* name, float fallback) {
      const Json* v = r.find(name);
      return v ? json::read_positive_float(*v, r.at(name)) : fallback;
    };
    auto count = [&](const char* name, int fallback, int min, int max) {
      const Json* v = r.find(name);
      return v ? json::read_int(*v, r.at(name), min, max) : fallback;
    };
    Mesh mesh;
    switch (kind) {
      case Kind::Plane: {
        // A uniform uv scale is make_plane's own parameter (the same uvs as in code).
        const float plane_scale = uv.scale.x == uv.scale.y ? uv.scale.x : 1.0f;
        if (uv.scale.x == uv.scale.y) uv.scale = vec2(1.0f);
        mesh = make_plane(positive("half_size", 1.0f), plane_scale, count("segments", 1, 1, 1024));
        break;
      }
      case Kind::Quad: mesh = make_quad(); break;
      case Kind::Cube: mesh = make_cube(); break;
      case Kind::Sphere:
        mesh = make_uv_sphere(positive("radius", 1.0f), count("slices", 32, 3, 2048), count("stacks", 16, 2, 1024));
        break;
      case Kind::Torus:
        mesh = make_torus(positive("major_radius", 1.0f), positive("minor_radius", 0.25f),
                          count("major_segments", 48, 3, 2048), count("minor_segments", 24, 3, 1024));
        break;
    }
    apply(uv, mesh);
    auto shared = std::make_shared<Mesh>(std::move(mesh));
    mesh_cache_[key] = shared;
    return shared;
  }

  // The OBJ's MTL materials as scene materials (once per file).
  const std::vector<int>& obj_materials(const std::string& file_key, const ObjModel& model, const Location& where) {
    if (const auto it = obj_material_cache_.find(file_key); it != obj_material_cache_.end()) return it->second;
    std::vector<int> indices;
    for (const ObjMaterial& source : model.materials) {
      Material m;
      m.name = model.mesh.name + "/" + source.name;
      m.model = MaterialModel::BlinnPhong;
      m.base_color = vec4(source.diffuse, 1.0f);
      m.specular_color = source.specular;
      m.shininess = source.shininess;
      if (!source.diffuse_texture.empty()) {
        m.base_texture.texture = load_texture_file(m.name + "/map_Kd", source.diffuse_texture, true, where);
      }
      if (!source.normal_texture.empty()) {
        m.normal_texture.texture = load_texture_file(m.name + "/normal", source.normal_texture, false, where);
      }
      scene_.materials.push_back(m);
      indices.push_back(int(scene_.materials.size()) - 1);
    }
    return obj_material_cache_[file_key] = indices;
  }

  std::vector<MeshPart> read_obj(const Json& value, const Location& where, bool material_given) {
    ObjectReader r(value, where, {"obj", "uv_scale", "uv_offset"}, "an OBJ mesh");
    const std::string file = json::read_name(r.require("obj"), r.at("obj"));
    const UvTransform uv = read_uv_transform(r);
    const fs::path resolved = resolve(file);
    std::error_code error;
    if (!fs::exists(resolved, error)) r.at("obj").fail("file not found: " + resolved.string());

    const std::string key = resolved.string() + (material_given ? " whole " : " parts ") + value.dump();
    if (const auto it = obj_cache_.find(key); it != obj_cache_.end()) return it->second;

    ObjModel model;
    try {
      model = load_obj(resolved.string());
    } catch (const InputError& e) {
      r.at("obj").fail(e.what());
    }
    apply(uv, model.mesh);

    std::vector<MeshPart> parts;
    if (material_given || model.materials.empty()) {
      parts.push_back({std::make_shared<Mesh>(std::move(model.mesh)), 0, ""});
    } else {
      const std::vector<int>& materials = obj_materials(resolved.string(), model, r.at("obj"));
      // One part per material used, in material order; triangles without one come last.
      for (int m = 0; m <= int(model.materials.size()); ++m) {
        const int id = m < int(model.materials.size()) ? m : -1;
        Mesh part;
        part.name = model.mesh.name + "/" + (id >= 0 ? model.materials[std::size_t(id)].name : "default");
        std::vector<std::uint32_t> remap(model.mesh.positions.size(), UINT32_MAX);
        for (std::size_t t = 0; t < model.triangle_material.size(); ++t) {
          if (model.triangle_material[t] != id) continue;
          for (int k = 0; k < 3; ++k) {
            const std::uint32_t source = model.mesh.indices[3 * t + std::size_t(k)];
            if (remap[source] == UINT32_MAX) {
              remap[source] = std::uint32_t(part.positions.size());
              part.positions.push_back(model.mesh.positions[source]);
              if (!model.mesh.normals.empty()) part.normals.push_back(model.mesh.normals[source]);
              if (!model.mesh.uvs.empty()) part.uvs.push_back(model.mesh.uvs[source]);
            }
            part.indices.push_back(remap[source]);
          }
        }
        if (part.indices.empty()) continue;
        const std::string suffix = id >= 0 ? model.materials[std::size_t(id)].name : "default";
        parts.push_back({std::make_shared<Mesh>(std::move(part)), id >= 0 ? materials[std::size_t(id)] : 0, suffix});
      }
    }
    obj_cache_[key] = parts;
    return parts;
  }

  std::vector<MeshPart> read_mesh(const Json& value, const Location& where, bool material_given) {
    if (!value.is_object()) {
      where.fail("expected a mesh ({\"primitive\": ...} or {\"obj\": ...}), got " + json::describe(value));
    }
    const bool primitive = value.contains("primitive");
    const bool obj = value.contains("obj");
    if (primitive == obj) where.fail("a mesh needs exactly one of \"primitive\" or \"obj\"");
    if (primitive) return {{read_primitive(value, where), 0, ""}};
    return read_obj(value, where, material_given);
  }

  // ---- transforms ---------------------------------------------------------------------------

  static mat4 read_matrix(const Json& value, const Location& where) {
    // 16 numbers, or 4 rows of 4; row-major as written on paper.
    double rows[4][4] = {};
    if (value.is_array() && value.size() == 16) {
      for (std::size_t i = 0; i < 16; ++i) rows[i / 4][i % 4] = json::read_float(value[i], where.child(i));
    } else if (value.is_array() && value.size() == 4) {
      for (std::size_t i = 0; i < 4; ++i) {
        json::require_array(value[i], where.child(i), 4);
        for (std::size_t j = 0; j < 4; ++j) rows[i][j] = json::read_float(value[i][j], where.child(i).child(j));
      }
    } else {
      where.fail("expected 16 numbers or 4 rows of 4 numbers (row-major), got " + json::describe(value));
    }
    if (std::abs(rows[3][0]) > 1e-6 || std::abs(rows[3][1]) > 1e-6 || std::abs(rows[3][2]) > 1e-6 ||
        std::abs(rows[3][3] - 1.0) > 1e-6) {
      where.fail("the last row must be [0, 0, 0, 1] (an affine transform)");
    }
    mat4 m(1.0f);
    for (int row = 0; row < 3; ++row) {
      for (int column = 0; column < 4; ++column) m[column][row] = float(rows[row][column]);
    }
    return m;
  }

  // Rejects what the renderer could not use: non-finite entries, or a linear part so close
  // to singular that the normal matrix (inverse transpose) is undefined or overflows.
  static void check_transform(const mat4& m, const Location& where) {
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        if (!std::isfinite(m[c][r])) where.fail("the transform has a non-finite entry");
      }
    }
    const glm::dmat3 linear{glm::dmat4(m)};
    const double det = glm::determinant(linear);
    const double scale = glm::length(linear[0]) * glm::length(linear[1]) * glm::length(linear[2]);
    if (!(std::abs(det) > 1e-9 * scale) || scale == 0.0) {
      where.fail("the transform is singular (determinant " + format(det) +
                 ", e.g. a scale of 0): its normals would be undefined");
    }
    const mat3 normal_matrix = glm::inverseTranspose(mat3(m));
    const float normal_det = glm::determinant(normal_matrix);
    bool finite = std::isfinite(normal_det) && normal_det != 0.0f;
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) finite = finite && std::isfinite(normal_matrix[c][r]);
    }
    if (!finite) where.fail("the transform's scale is too extreme for float normals (determinant " + format(det) + ")");
  }

  static mat4 read_transform(const Json& value, const Location& where) {
    if (!value.is_object()) where.fail("expected a transform (a JSON object), got " + json::describe(value));
    mat4 m(1.0f);
    if (value.contains("matrix")) {
      ObjectReader r(value, where, {"matrix"},
                     "a matrix transform (\"matrix\" replaces translate, rotate_degrees and scale)");
      m = read_matrix(r.require("matrix"), r.at("matrix"));
    } else {
      ObjectReader r(value, where, {"translate", "rotate_degrees", "scale"}, "a transform");
      vec3 translate(0.0f), rotate(0.0f), scale(1.0f);
      if (const Json* v = r.find("translate")) translate = json::read_vec3(*v, r.at("translate"));
      if (const Json* v = r.find("rotate_degrees")) rotate = json::read_vec3(*v, r.at("rotate_degrees"));
      if (const Json* v = r.find("scale")) {
        scale = v->is_number() ? vec3(json::read_float(*v, r.at("scale"))) : json::read_vec3(*v, r.at("scale"));
      }
      m = compose_transform(translate, rotate, scale);
    }
    check_transform(m, where);
    return m;
  }

  // ---- objects and lights -------------------------------------------------------------------

  // The mesh's corners in world space (in double, so the check itself cannot overflow).
  static void check_world_bounds(const Mesh& mesh, const mat4& transform, const Location& where) {
    if (mesh.positions.empty()) return;
    dvec3 lo(mesh.positions[0]), hi(mesh.positions[0]);
    for (const vec3& p : mesh.positions) {
      lo = glm::min(lo, dvec3(p));
      hi = glm::max(hi, dvec3(p));
    }
    const dmat4 m(transform);
    for (int corner = 0; corner < 8; ++corner) {
      const dvec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
      const dvec3 world(m * dvec4(p, 1.0));
      const double extent = std::max({std::abs(world.x), std::abs(world.y), std::abs(world.z)});
      if (!(extent <= max_coordinate)) {
        where.fail("the object reaches " + format(extent) +
                   " in world space; coordinates are limited to +-1e9 (float precision)");
      }
    }
  }

  void read_object(const Json& value, const Location& where, std::size_t index) {
    ObjectReader r(value, where, {"name", "mesh", "transform", "material"}, "an object");
    std::string name = "object " + std::to_string(index);
    if (const Json* v = r.find("name")) name = json::read_name(*v, r.at("name"));
    mat4 transform(1.0f);
    if (const Json* v = r.find("transform")) transform = read_transform(*v, r.at("transform"));
    const Json* material = r.find("material");
    int material_index = 0;
    if (material) material_index = find_name(material_names_, *material, r.at("material"), "material");
    const std::vector<MeshPart> parts = read_mesh(r.require("mesh"), r.at("mesh"), material != nullptr);
    for (const MeshPart& part : parts) {
      check_world_bounds(*part.mesh, transform, r.has("transform") ? r.at("transform") : r.at("mesh"));
      Object object;
      object.name = parts.size() > 1 ? name + "/" + part.suffix : name;
      object.mesh = part.mesh;
      object.transform = transform;
      object.material = material ? material_index : part.material;
      scene_.objects.push_back(std::move(object));
    }
  }

  void read_light(const Json& value, const Location& where, std::size_t index) {
    if (!value.is_object()) where.fail("expected a light (a JSON object), got " + json::describe(value));
    Light light;
    light.name = "light " + std::to_string(index);
    if (value.contains("type")) {
      light.type = json::read_choice<LightType>(value["type"], where.child("type"),
                                                {{"directional", LightType::Directional}, {"point", LightType::Point}});
    }
    std::vector<std::string> keys{"type", "name", "color", "intensity", "casts_shadows", "shadow_map_size",
                                  "shadow_bias", "shadow_slope_bias"};
    keys.push_back(light.type == LightType::Directional ? "direction" : "position");
    ObjectReader r(value, where, keys, light.type == LightType::Directional ? "a directional light" : "a point light");
    if (const Json* v = r.find("name")) light.name = json::read_name(*v, r.at("name"));
    if (const Json* v = r.find("direction")) {
      const dvec3 direction(json::read_vec3(*v, r.at("direction")));
      const double length = glm::length(direction);
      if (!(length > 0.0) || !std::isfinite(length)) r.at("direction").fail("the direction must not be the zero vector");
      light.direction = vec3(direction / length);
    }
    if (const Json* v = r.find("position")) light.position = read_position(*v, r.at("position"));
    if (const Json* v = r.find("color")) light.color = json::read_rgb(*v, r.at("color"));
    if (const Json* v = r.find("intensity")) light.intensity = json::read_float(*v, r.at("intensity"), 0.0, FLT_MAX);
    if (const Json* v = r.find("casts_shadows")) light.casts_shadows = json::read_bool(*v, r.at("casts_shadows"));
    if (const Json* v = r.find("shadow_map_size")) {
      light.shadow_map_size = json::read_int(*v, r.at("shadow_map_size"), 16, max_output_size);
    }
    if (const Json* v = r.find("shadow_bias")) light.shadow_bias = json::read_float(*v, r.at("shadow_bias"), 0.0, 1.0);
    if (const Json* v = r.find("shadow_slope_bias")) {
      light.shadow_slope_bias = json::read_float(*v, r.at("shadow_slope_bias"), 0.0, 1000.0);
    }
    scene_.lights.push_back(light);
  }

  std::string source_;
  fs::path base_dir_;
  Scene scene_;
  std::map<std::string, int> texture_names_, sampler_names_, material_names_;
  std::map<std::string, std::shared_ptr<Mesh>> mesh_cache_;
  std::map<std::string, std::vector<MeshPart>> obj_cache_;
  std::map<std::string, std::vector<int>> obj_material_cache_;
};

}  // namespace

Scene parse_scene(const std::string& text, const std::string& source, const std::string& base_dir) {
  const Json document = json::parse_document(text, source);
  return SceneReader(source, fs::path(base_dir)).read(document);
}

Scene load_scene(const std::string& path) {
  std::error_code error;
  if (!fs::exists(path, error)) throw InputError(path + ": file not found");
  if (fs::is_directory(path, error)) throw InputError(path + ": is a directory, not a scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path, fs::path(path).parent_path().string());
}

}  // namespace texel
