#include "apps/texel-view/side_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui_stdlib.h>

namespace texel::view {

namespace {

const ImVec4 kErrorColor(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kInfoColor(0.55f, 0.85f, 0.55f, 1.0f);
const ImVec4 kDimColor(0.65f, 0.67f, 0.72f, 1.0f);

// A combo over an enum's values, labelled by `name_of`; true when changed.
template <class Enum, class NameOf>
bool enum_combo(const char* label, Enum& value, std::initializer_list<Enum> values, NameOf name_of) {
  bool changed = false;
  if (ImGui::BeginCombo(label, name_of(value))) {
    for (Enum option : values) {
      const bool selected = option == value;
      if (ImGui::Selectable(name_of(option), selected) && !selected) {
        value = option;
        changed = true;
      }
      if (selected) ImGui::SetItemDefaultFocus();
    }
    ImGui::EndCombo();
  }
  return changed;
}

const char* interpolation_name(perspective::InterpolationMode mode) {
  switch (mode) {
    case perspective::InterpolationMode::Exact: return "exact (perspective-correct)";
    case perspective::InterpolationMode::Affine: return "affine (screen space)";
    case perspective::InterpolationMode::AffineSpans: return "affine spans";
  }
  return "?";
}

const char* derivative_name(DerivativeMode mode) {
  return mode == DerivativeMode::Analytic ? "analytic (exact)" : "2x2 quad differences";
}

void messages_section(AppState& state) {
  const Messages& m = state.messages;
  if (!m.scene_error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
    ImGui::TextWrapped("Scene not loaded: %s", m.scene_error.c_str());
    ImGui::PopStyleColor();
  }
  if (!m.action_error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
    ImGui::TextWrapped("%s", m.action_error.c_str());
    ImGui::PopStyleColor();
  }
  if (!m.info.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kInfoColor);
    ImGui::TextWrapped("%s", m.info.c_str());
    ImGui::PopStyleColor();
  }
}

void scene_section(AppState& state) {
  if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const std::string current = state.scene_loaded ? state.scene.label : "(none)";
  if (ImGui::BeginCombo("scene", current.c_str(), ImGuiComboFlags_HeightLarge)) {
    for (const SceneEntry& entry : state.catalog) {
      const bool selected = state.scene_loaded && entry.path == state.scene.path;
      if (ImGui::Selectable(entry.label.c_str(), selected)) load_scene_into(state, entry.path);
    }
    ImGui::EndCombo();
  }
  if (ImGui::Button("Reload")) load_scene_into(state, state.scene.path);
  ImGui::SameLine();
  if (ImGui::Button("Rescan folder")) state.catalog = find_scenes(state.scene_root);
  ImGui::SameLine();
  ImGui::TextColored(kDimColor, "%zu scenes", state.catalog.size());
  if (state.scene_loaded) {
    const Scene& s = state.scene.working;
    ImGui::TextColored(kDimColor, "%d x %d, %zu objects, %zu textures, %zu lights", s.width, s.height, s.objects.size(),
                       s.textures.size(), s.lights.size());
  }
}

void labs_section(AppState& state) {
  if (!ImGui::CollapsingHeader("Labs (student pane)", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::PushStyleColor(ImGuiCol_Text, kDimColor);
  ImGui::TextWrapped("The reference pane always runs every lab's reference.");
  ImGui::PopStyleColor();
  const std::vector<std::string>& names = lab_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    ImGui::PushID(int(i));
    LabImpl impl = i < state.lab_choices.size() ? state.lab_choices[i] : LabImpl::Reference;
    ImGui::AlignTextToFramePadding();
    ImGui::Text("%-12s", names[i].c_str());
    ImGui::SameLine(120);
    if (ImGui::RadioButton("reference", impl == LabImpl::Reference)) set_lab(state, i, LabImpl::Reference);
    ImGui::SameLine();
    if (ImGui::RadioButton("student", impl == LabImpl::Student)) set_lab(state, i, LabImpl::Student);
    ImGui::PopID();
  }
}

// Which materials read a sampler, to tell the samplers apart.
std::string sampler_users(const Scene& scene, int index) {
  std::string users;
  for (const Material& material : scene.materials) {
    for (const auto& [binding, slot] : {std::pair{&material.base_texture, "base"}, std::pair{&material.specular_texture, "specular"},
                                        std::pair{&material.normal_texture, "normal"}}) {
      if (!binding->bound() || binding->sampler != index) continue;
      std::string texture = scene.textures[std::size_t(binding->texture)]->name();
      users += (users.empty() ? "" : ", ") + material.name + "." + slot + " (" + texture + ")";
    }
  }
  return users.empty() ? "not used" : users;
}

bool sampler_editor(Sampler& s) {
  bool changed = false;
  const auto filter_name = [](Filter f) { return to_string(f); };
  const auto mip_name = [](MipMode m) { return to_string(m); };
  const auto wrap_name = [](Wrap w) { return to_string(w); };
  const auto footprint_name = [](FootprintFilter f) { return to_string(f); };
  changed |= enum_combo("mag filter", s.mag_filter, {Filter::Nearest, Filter::Linear}, filter_name);
  changed |= enum_combo("min filter", s.min_filter, {Filter::Nearest, Filter::Linear}, filter_name);
  changed |= enum_combo("mip mode", s.mip_mode, {MipMode::None, MipMode::Nearest, MipMode::Linear}, mip_name);
  const std::initializer_list<Wrap> wraps = {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder};
  changed |= enum_combo("wrap u", s.wrap.u, wraps, wrap_name);
  changed |= enum_combo("wrap v", s.wrap.v, wraps, wrap_name);
  if (s.wrap.u == Wrap::ClampToBorder || s.wrap.v == Wrap::ClampToBorder) {
    changed |= ImGui::ColorEdit4("border", &s.wrap.border_color.x, ImGuiColorEditFlags_Float);
  }
  // EWA chooses and blends its own levels: min filter and mip mode are then not used.
  changed |= enum_combo("footprint", s.footprint, {FootprintFilter::Probes, FootprintFilter::Ewa}, footprint_name);
  changed |= ImGui::SliderFloat("anisotropy", &s.max_anisotropy, 1.0f, 16.0f, "%.0f");
  changed |= ImGui::SliderFloat("lod bias", &s.lod_bias, -4.0f, 4.0f, "%.2f");
  changed |= ImGui::DragFloatRange2("min/max lod", &s.min_lod, &s.max_lod, 0.05f, -1000.0f, 1000.0f, "%.2f", "%.2f",
                                    ImGuiSliderFlags_AlwaysClamp);
  if (changed) {
    // What the scene format accepts (and the loader checks), so a saved scene always loads.
    s.max_anisotropy = std::clamp(std::isfinite(s.max_anisotropy) ? s.max_anisotropy : 1.0f, 1.0f, 16.0f);
    s.lod_bias = std::clamp(std::isfinite(s.lod_bias) ? s.lod_bias : 0.0f, -16.0f, 16.0f);
    s.min_lod = std::clamp(std::isfinite(s.min_lod) ? s.min_lod : -1000.0f, -1000.0f, 1000.0f);
    s.max_lod = std::clamp(std::isfinite(s.max_lod) ? s.max_lod : 1000.0f, s.min_lod, 1000.0f);
    for (int c = 0; c < 4; ++c) {
      float& v = s.wrap.border_color[c];
      v = std::isfinite(v) ? std::clamp(v, 0.0f, c == 3 ? 1.0f : 1e6f) : 0.0f;
    }
  }
  return changed;
}

void samplers_section(AppState& state) {
  if (!ImGui::CollapsingHeader("Samplers", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (!state.scene_loaded) return;
  Scene& scene = state.scene.working;
  for (std::size_t i = 0; i < scene.samplers.size(); ++i) {
    ImGui::PushID(int(i));
    const std::string users = sampler_users(scene, int(i));
    const ImGuiTreeNodeFlags flags = users == "not used" ? 0 : ImGuiTreeNodeFlags_DefaultOpen;
    if (ImGui::TreeNodeEx("sampler", flags, "sampler %zu", i)) {
      ImGui::PushStyleColor(ImGuiCol_Text, kDimColor);
      ImGui::TextWrapped("used by %s", users.c_str());
      ImGui::PopStyleColor();
      if (sampler_editor(scene.samplers[i])) state.scene_changed();
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (ImGui::Button("Reset samplers to the scene's")) reset_samplers(state);
}

void pipeline_section(AppState& state) {
  if (!ImGui::CollapsingHeader("Pipeline", ImGuiTreeNodeFlags_DefaultOpen)) return;
  using perspective::InterpolationMode;
  bool changed = enum_combo("interpolation", state.pipeline.interpolation.mode,
                            {InterpolationMode::Exact, InterpolationMode::Affine, InterpolationMode::AffineSpans},
                            interpolation_name);
  if (state.pipeline.interpolation.mode == InterpolationMode::AffineSpans) {
    changed |= ImGui::SliderInt("span (pixels)", &state.pipeline.interpolation.span, 1, 256);
    state.pipeline.interpolation.span = std::clamp(state.pipeline.interpolation.span, 1, 4096);
  }
  changed |= enum_combo("derivatives", state.pipeline.derivatives,
                        {DerivativeMode::Analytic, DerivativeMode::QuadDifferences}, derivative_name);
  bool scene_size = state.render_size.x <= 0;
  const ivec2 size = state.effective_render_size();
  char label[64];
  std::snprintf(label, sizeof label, "scene's size (%d x %d)", state.scene.working.width, state.scene.working.height);
  if (ImGui::Checkbox(label, &scene_size)) {
    state.render_size = scene_size ? ivec2(0) : size;
    changed = true;
  }
  if (!scene_size) {
    int wh[2] = {state.render_size.x, state.render_size.y};
    if (ImGui::InputInt2("render size", wh, ImGuiInputTextFlags_EnterReturnsTrue)) {
      state.render_size = ivec2(std::clamp(wh[0], 1, kMaxRenderSide), std::clamp(wh[1], 1, kMaxRenderSide));
      changed = true;
    }
  }
  if (changed) state.scene_changed();
}

void camera_section(AppState& state) {
  if (!ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::PushStyleColor(ImGuiCol_Text, kDimColor);
  ImGui::TextWrapped("At 1:1, on a pane: left drag orbits, right or middle drag pans, the wheel dollies. "
                     "Ctrl + wheel zooms the image; zoomed in, the mouse zooms and pans the image.");
  ImGui::PopStyleColor();
  if (!state.scene_loaded) return;
  Camera camera = state.scene.working.camera;
  bool changed = false;
  changed |= ImGui::DragFloat3("eye", &camera.eye.x, 0.02f);
  changed |= ImGui::DragFloat3("target", &camera.target.x, 0.02f);
  changed |= ImGui::SliderFloat("fov y", &camera.fov_y_degrees, 5.0f, 150.0f, "%.1f deg");
  changed |= ImGui::DragFloatRange2("near/far", &camera.near, &camera.far, 0.01f, 0.001f, 100000.0f, "%.3f", "%.1f",
                                    ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
  if (changed) {
    // Only cameras the scene format accepts: eye != target, up not along the view, near < far.
    const dvec3 view = dvec3(camera.target) - dvec3(camera.eye);
    const double distance = glm::length(view);
    const bool finite = std::isfinite(distance) && std::isfinite(camera.fov_y_degrees);
    const bool up_ok = distance > 0.0 && glm::length(glm::cross(view / distance, glm::normalize(dvec3(camera.up)))) > 1e-6;
    if (finite && distance > 1e-6 && up_ok && camera.near > 0.0f && camera.near < camera.far) {
      camera.fov_y_degrees = std::clamp(camera.fov_y_degrees, 1.0f, 179.0f);
      state.scene.working.camera = camera;
      state.scene_changed();
    }
  }
  if (ImGui::Button("Reset camera (C)")) reset_camera(state);
}

void zoom_steps(AppState& state, const Layout& layout, int steps) {
  const dvec2 center(0.5 * layout.image_area_size.x, 0.5 * layout.image_area_size.y);
  state.view = zoom_about(state.view, next_zoom(state.view.zoom, steps), center);
}

void display_section(AppState& state, const Layout& layout) {
  if (!ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Checkbox("student (1)", &state.show.student_pane);
  ImGui::SameLine();
  ImGui::Checkbox("reference (2)", &state.show.reference_pane);
  ImGui::SameLine();
  ImGui::Checkbox("diff (3)", &state.show.difference_pane);
  ImGui::Checkbox("flip student/reference in place (R)", &state.swapped);
  enum_combo("panes show", state.display.view,
             {BufferView::Color, BufferView::Uv, BufferView::Lambda, BufferView::MipLevel, BufferView::Normal,
              BufferView::Depth},
             [](BufferView v) { return to_string(v); });
  ImGui::TextColored(kDimColor, "%s", describe(state.display.view));
  if (state.display.view == BufferView::Lambda) {
    ImGui::DragFloatRange2("lambda range", &state.display.buffers.lambda_min, &state.display.buffers.lambda_max, 0.05f,
                           -16.0f, 32.0f, "%.1f", "%.1f", ImGuiSliderFlags_AlwaysClamp);
  }
  DifferenceOptions& d = state.display.difference;
  enum_combo("difference (M)", d.mode,
             {DifferenceMode::Absolute, DifferenceMode::Signed, DifferenceMode::Normalized, DifferenceMode::Heatmap,
              DifferenceMode::Perceptual},
             [](DifferenceMode m) { return to_string(m); });
  if (d.mode == DifferenceMode::Absolute || d.mode == DifferenceMode::Signed) {
    ImGui::SliderFloat("gain", &d.gain, 1.0f, 64.0f, "x%.0f", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
  } else if (d.mode == DifferenceMode::Heatmap) {
    ImGui::SliderFloat("scale max", &d.heat_max, 1.0f, 255.0f, "%.0f codes",
                       ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
  } else if (d.mode == DifferenceMode::Perceptual) {
    ImGui::SliderFloat("scale max", &d.delta_e_max, 0.5f, 50.0f, "dE00 %.1f",
                       ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    ImGui::TextColored(kDimColor, "CIEDE2000 (CIE 142-2001, Sharma et al. 2005)");
  }
  ImGui::Checkbox("pixel grid", &state.show.pixel_grid);
  ImGui::SameLine();
  ImGui::Checkbox("legends", &state.show.legends);
  ImGui::SameLine();
  ImGui::Checkbox("inspector (Z)", &state.show.inspector);
  ImGui::Text("zoom %s%g", state.view.zoom < 1.0 ? "1/" : "", state.view.zoom < 1.0 ? 1.0 / state.view.zoom : state.view.zoom);
  ImGui::SameLine();
  if (ImGui::SmallButton("1:1 (Space)")) state.view_initialized = false;
  ImGui::SameLine();
  if (ImGui::SmallButton("-")) zoom_steps(state, layout, -1);
  ImGui::SameLine();
  if (ImGui::SmallButton("+")) zoom_steps(state, layout, +1);
}

void pass_table(const char* id, const Frame& frame) {
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable(id, 4, flags)) {
    ImGui::TableSetupColumn("pass ran");
    ImGui::TableSetupColumn("ms");
    ImGui::TableSetupColumn("triangles");
    ImGui::TableSetupColumn("fragments");
    ImGui::TableHeadersRow();
    for (const PassStats& pass : frame.stats.passes_ran) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(pass.name.c_str());
      ImGui::TableSetColumnIndex(1);
      ImGui::Text("%.2f", pass.milliseconds);
      ImGui::TableSetColumnIndex(2);
      ImGui::Text("%llu", (unsigned long long)pass.triangles_rasterized);
      ImGui::TableSetColumnIndex(3);
      ImGui::Text("%llu", (unsigned long long)pass.fragments_shaded);
    }
    ImGui::EndTable();
  }
  for (const SkippedPass& skipped : frame.stats.passes_skipped) {
    ImGui::TextColored(kDimColor, "skipped %s: %s", skipped.name.c_str(), skipped.reason.c_str());
  }
  for (const std::string& built : frame.stats.resources_built) ImGui::TextColored(kDimColor, "built %s", built.c_str());
  for (const std::string& skipped : frame.stats.resources_skipped) {
    ImGui::TextColored(kDimColor, "not built: %s", skipped.c_str());
  }
}

void stats_section(AppState& state) {
  if (!ImGui::CollapsingHeader("Timings and statistics", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const TimingLog& t = state.timings;
  const Summary ui = summarize(std::vector<double>(t.recent_ui_ms().begin(), t.recent_ui_ms().end()));
  ImGui::Text("%.1f fps   UI %.2f ms/frame (median of %zu)", t.frames_per_second(), ui.median, ui.count);
  if (!t.recent_frame_ms().empty()) {
    std::vector<float> values(t.recent_frame_ms().begin(), t.recent_frame_ms().end());
    ImGui::PlotLines("##frames", values.data(), int(values.size()), 0, "frame ms", 0.0f, 50.0f, ImVec2(-1, 36));
  }
  if (!state.result) return;
  const RenderResult& r = *state.result;
  ImGui::TextWrapped("last render job %.1f ms: color %.1f (both sides in parallel), buffers %.1f, pane images %.1f",
                     r.job_ms, r.color_wall_ms, r.buffers_wall_ms, r.display_ms);
  for (const auto& [side, name] : {std::pair{r.student.get(), "student"}, std::pair{r.reference.get(), "reference"}}) {
    if (side == nullptr) continue;
    ImGui::PushID(name);
    if (ImGui::TreeNodeEx(name, ImGuiTreeNodeFlags_DefaultOpen, "%s: frame %.2f ms", name, side->color_ms)) {
      if (side->color) pass_table("passes", *side->color);
      if (!side->error.empty()) ImGui::TextColored(kErrorColor, "%s", side->error.c_str());
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
}

void save_section(AppState& state) {
  if (!ImGui::CollapsingHeader("Save", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::InputText("##shot", &state.screenshot_path);
  ImGui::SameLine();
  if (ImGui::Button("Screenshot (S)")) state.screenshot_requested = true;
  ImGui::InputText("##scene", &state.save_scene_path);
  ImGui::SameLine();
  if (ImGui::Button("Save scene")) save_scene_file(state, state.save_scene_path);
  std::string command = reproduce_command(state, state.save_scene_path, "out.png");
  ImGui::TextColored(kDimColor, "The reference pane, from the saved scene:");
  ImGui::InputText("##command", &command, ImGuiInputTextFlags_ReadOnly);
}

}  // namespace

const char* key_help_text() {
  return "R        flip student and reference in place (blink to compare)\n"
         "D or 3   show or hide the difference pane\n"
         "1, 2     show or hide the student, reference pane\n"
         "M        next difference mode (Shift: previous)\n"
         "V        next buffer view (Shift: previous)\n"
         "Z        pixel inspector; click a pixel to pin it, X unpins\n"
         "Space    image back to 1:1, centered   F  fit the panes\n"
         "+ / -    zoom the image in / out (about the panes' center)\n"
         "G        pixel grid (from zoom 8 on)\n"
         "C        reset the camera\n"
         "S        screenshot   Ctrl+S  save the scene\n"
         "Tab      side panel   F1      this window   Esc  quit\n"
         "\n"
         "Mouse at 1:1: left drag orbits, right/middle drag pans, wheel dollies.\n"
         "Ctrl + wheel zooms the image; zoomed in, wheel zooms and drags pan it.";
}

void draw_side_panel(AppState& state, const Layout& layout) {
  if (!state.show.side_panel) return;
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(layout.panel_width, layout.display.y));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                 ImGuiWindowFlags_NoTitleBar;
  ImGui::Begin("texel-view", nullptr, flags);
  ImGui::PushItemWidth(-130.0f);
  ImGui::Text("texel-view");
  ImGui::SameLine();
  ImGui::TextColored(kDimColor, "  F1: keys");
  messages_section(state);
  scene_section(state);
  labs_section(state);
  samplers_section(state);
  pipeline_section(state);
  camera_section(state);
  display_section(state, layout);
  stats_section(state);
  save_section(state);
  ImGui::PopItemWidth();
  ImGui::End();
}

void draw_help_window(AppState& state) {
  if (!state.show.help) return;
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::Begin("Keys (F1)", &state.show.help, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::TextUnformatted(key_help_text());
  }
  ImGui::End();
}

}  // namespace texel::view
