#include "apps/texel-view/app_state.hpp"

#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <sstream>

#include "framework/core/error.hpp"

#include "framework/scene/scene_loader.hpp"
#include "framework/scene/scene_writer.hpp"

namespace texel::view {

namespace {

// The student side's scene: the working scene, with its own copies of the textures when the
// student's lab 03 builds the pyramids.
std::shared_ptr<const Scene> student_scene(LoadedScene& loaded, const LabSelection& labs) {
  auto scene = std::make_shared<Scene>(loaded.working);
  if (labs.lab("mipmap") == LabImpl::Student) {
    if (loaded.student_textures.size() != loaded.working.textures.size()) {
      loaded.student_textures.clear();
      for (const auto& texture : loaded.working.textures) {
        loaded.student_textures.push_back(texture ? std::make_shared<Texture2D>(texture->name(), texture->base())
                                                  : nullptr);
      }
    }
    scene->textures = loaded.student_textures;
  }
  return scene;
}

bool contains_all(const std::set<FrameOutput>& have, const std::set<FrameOutput>& want) {
  for (FrameOutput output : want) {
    if (!have.count(output)) return false;
  }
  return true;
}

}  // namespace

ivec2 AppState::effective_render_size() const {
  const ivec2 wanted(render_size.x > 0 ? render_size.x : scene.working.width,
                     render_size.y > 0 ? render_size.y : scene.working.height);
  // Each side keeps up to a dozen float images of this size (color and the inspector's
  // buffers): bounded so a huge size cannot exhaust memory.
  return glm::clamp(wanted, ivec2(1), ivec2(kMaxRenderSide));
}

std::set<FrameOutput> AppState::outputs_needed() const {
  std::set<FrameOutput> outputs;
  if (show.inspector) {
    outputs = {FrameOutput::Uv, FrameOutput::Derivatives, FrameOutput::Lod, FrameOutput::Normal, FrameOutput::Depth};
  }
  if (display.view != BufferView::Color) {
    outputs.insert(source_output(display.view));
    outputs.insert(FrameOutput::Uv);  // coverage
  }
  return outputs;
}

RenderRequest AppState::make_request() {
  RenderRequest request;
  request.student_key = student_version;
  request.reference_key = reference_version;
  request.student_scene = student_scene(scene, pipeline.labs);
  request.reference_scene = std::make_shared<const Scene>(scene.working);
  const ivec2 size = effective_render_size();
  request.student_options.width = request.reference_options.width = size.x;
  request.student_options.height = request.reference_options.height = size.y;
  request.student_options.pipeline = pipeline;
  request.reference_options.pipeline = pipeline;
  request.reference_options.pipeline.labs = LabSelection{};  // the reference pane: every lab's reference
  request.outputs = outputs_needed();
  request.display = display;
  request.srgb = scene.working.color_conversion;
  if (result) {
    request.student_cache = result->student;
    request.reference_cache = result->reference;
  }
  return request;
}

bool AppState::result_is_current() const {
  if (!result || !result->student || !result->reference) return false;
  return result->student->key == student_version && result->reference->key == reference_version &&
         contains_all(result->outputs, outputs_needed()) && result->display == display;
}

bool load_scene_into(AppState& state, const std::string& path) {
  try {
    Scene loaded = path.empty() ? make_demo_scene() : load_scene(path);
    LoadedScene entry;
    entry.path = path;
    entry.label = path.empty() ? "built-in demo" : path;
    for (const SceneEntry& known : state.catalog) {
      if (!path.empty() && known.path == path) entry.label = known.label;
    }
    entry.original = loaded;
    entry.working = std::move(loaded);
    state.scene = std::move(entry);
    state.scene_loaded = true;
    state.messages.scene_error.clear();
    state.view_initialized = false;
    state.pinned_pixel.reset();
    state.scene_changed();
    return true;
  } catch (const std::exception& error) {
    state.messages.scene_error = error.what();
    return false;
  }
}

std::string apply_sampler_edit(AppState& state, const std::string& edit) {
  const std::size_t colon = edit.find(':');
  const std::size_t equals = edit.find('=', colon == std::string::npos ? 0 : colon);
  if (colon == std::string::npos || equals == std::string::npos) return "--sampler " + edit + ": expected INDEX:KEY=VALUE";
  const std::string index_text = edit.substr(0, colon);
  const std::string key = edit.substr(colon + 1, equals - colon - 1);
  const std::string value = edit.substr(equals + 1);
  char* end = nullptr;
  const long index = std::strtol(index_text.c_str(), &end, 10);
  std::vector<Sampler>& samplers = state.scene.working.samplers;
  if (index_text.empty() || *end != '\0' || index < 0 || std::size_t(index) >= samplers.size()) {
    return "--sampler " + edit + ": the scene has samplers 0 to " + std::to_string(samplers.size() - 1);
  }
  Sampler& s = samplers[std::size_t(index)];
  auto number = [&](float min, float max, float& out) -> std::string {
    char* stop = nullptr;
    const double v = std::strtod(value.c_str(), &stop);
    if (value.empty() || *stop != '\0' || !std::isfinite(v) || v < min || v > max) {
      return "--sampler " + edit + ": expected a number from " + std::to_string(min) + " to " + std::to_string(max);
    }
    out = float(v);
    return "";
  };
  std::string error;
  if (key == "mag_filter" || key == "min_filter") {
    if (!parse_filter(value, key == "mag_filter" ? s.mag_filter : s.min_filter)) error = "expected nearest or linear";
  } else if (key == "mip_mode") {
    if (!parse_mip_mode(value, s.mip_mode)) error = "expected none, nearest or linear";
  } else if (key == "wrap_u" || key == "wrap_v") {
    if (!parse_wrap(value, key == "wrap_u" ? s.wrap.u : s.wrap.v)) {
      error = "expected repeat, mirrored_repeat, clamp_to_edge or clamp_to_border";
    }
  } else if (key == "footprint") {
    if (!parse_footprint(value, s.footprint)) error = "expected probes or ewa";
  } else if (key == "max_anisotropy") {
    if (std::string e = number(1.0f, 16.0f, s.max_anisotropy); !e.empty()) return e;
  } else if (key == "lod_bias") {
    if (std::string e = number(-16.0f, 16.0f, s.lod_bias); !e.empty()) return e;
  } else if (key == "min_lod" || key == "max_lod") {
    float v = 0.0f;
    if (std::string e = number(-1000.0f, 1000.0f, v); !e.empty()) return e;
    Sampler edited = s;
    (key == "min_lod" ? edited.min_lod : edited.max_lod) = v;
    if (edited.min_lod > edited.max_lod) return "--sampler " + edit + ": min_lod must not exceed max_lod";
    s = edited;
  } else {
    return "--sampler " + edit +
           ": unknown key (mag_filter, min_filter, mip_mode, wrap_u, wrap_v, footprint, max_anisotropy, lod_bias, "
           "min_lod, max_lod)";
  }
  if (!error.empty()) return "--sampler " + edit + ": " + error;
  state.scene_changed();
  return "";
}

void set_lab(AppState& state, std::size_t index, LabImpl impl) {
  const std::vector<std::string>& names = lab_names();
  if (index >= names.size()) return;
  state.lab_choices.resize(names.size(), LabImpl::Reference);
  if (state.lab_choices[index] == impl) return;
  state.lab_choices[index] = impl;
  LabSelection labs;
  for (std::size_t i = 0; i < names.size(); ++i) {
    apply_lab_choice(labs, names[i] + "=" + to_string(state.lab_choices[i]));
  }
  state.pipeline.labs = labs;
  state.labs_changed();
}

std::string student_labs_text(const AppState& state) {
  std::string students;
  const std::vector<std::string>& names = lab_names();
  for (std::size_t i = 0; i < names.size() && i < state.lab_choices.size(); ++i) {
    if (state.lab_choices[i] == LabImpl::Student) students += (students.empty() ? "" : ", ") + names[i];
  }
  return students.empty() ? "every lab: reference" : "student: " + students;
}

void reset_samplers(AppState& state) {
  state.scene.working.samplers = state.scene.original.samplers;
  state.scene_changed();
}

void reset_camera(AppState& state) {
  state.scene.working.camera = state.scene.original.camera;
  state.scene_changed();
}

bool save_scene_file(AppState& state, const std::string& path) {
  try {
    if (!state.scene_loaded) throw InputError("no scene is loaded");
    std::string recipe_path = state.scene.path;
    if (recipe_path.empty()) {
      recipe_path = (std::filesystem::path(state.scene_root) / "scenes" / "demo.json").string();
      std::error_code error;
      if (!std::filesystem::exists(recipe_path, error)) {
        throw InputError(path + ": the built-in demo is saved from its scene file " + recipe_path + ", which is missing");
      }
    }
    Scene scene = state.scene.working;
    const ivec2 size = state.effective_render_size();
    scene.width = size.x;
    scene.height = size.y;
    write_scene(path, scene, SceneRecipe::from_file(recipe_path), "saved by texel-view from " + state.scene.label);
    state.messages.action_error.clear();
    state.messages.info = "saved " + path + "; the reference pane is: " + reproduce_command(state, path, "out.png");
    return true;
  } catch (const std::exception& error) {
    state.messages.action_error = error.what();
    return false;
  }
}

std::string reproduce_command(const AppState& state, const std::string& scene_path, const std::string& output_path) {
  std::ostringstream command;
  command << "texel render " << scene_path << " -o " << output_path;
  if (state.pipeline.derivatives == DerivativeMode::QuadDifferences) command << " --derivatives quad";
  switch (state.pipeline.interpolation.mode) {
    case perspective::InterpolationMode::Exact: break;
    case perspective::InterpolationMode::Affine: command << " --interpolation affine"; break;
    case perspective::InterpolationMode::AffineSpans:
      command << " --interpolation spans --span " << state.pipeline.interpolation.span;
      break;
  }
  return command.str();
}

}  // namespace texel::view
