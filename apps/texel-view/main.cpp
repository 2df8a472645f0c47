// texel-view: the student's image beside the reference and their difference, with the
// intermediate buffers, a pixel inspector and every knob of the labs. Dear ImGui + GLFW +
// OpenGL 3.3 core; the images come from the software rasterizer (render_scene), drawn 1:1.
//
// Index of this file
//   [SECTION] command line -> initial state
//   [SECTION] setup: GLFW window, OpenGL 3.3 core context, Dear ImGui
//   [SECTION] keys
//   [SECTION] render results -> pane textures
//   [SECTION] finishing a headless run: screenshot, saved scene, layout, report
//   [SECTION] main: setup -> loop -> cleanup
//
// The other files, one idea each: app_state (what the viewer knows), render_worker (rendering
// off the UI thread), panes (layout, zoom, mouse), difference (metrics), buffer_views and
// color_scales (false color), inspector / inspector_data, side_panel, gl_texture, screenshot,
// camera_control, view_transform, scene_catalog, timing_report, viewer_options.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "apps/texel-view/app_state.hpp"
#include "apps/texel-view/camera_control.hpp"
#include "apps/texel-view/inspector.hpp"
#include "apps/texel-view/panes.hpp"
#include "apps/texel-view/screenshot.hpp"
#include "apps/texel-view/side_panel.hpp"
#include "apps/texel-view/viewer_options.hpp"
#include "framework/core/error.hpp"

namespace {

using namespace texel;
using namespace texel::view;
using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// Problems with the starting state are shown in the window and echoed on stderr.
void note_error(AppState& state, const std::string& message) {
  std::cerr << "texel-view: " << message << "\n";
  state.messages.action_error += (state.messages.action_error.empty() ? "" : "\n") + message;
}

//-----------------------------------------------------------------------------
// [SECTION] command line -> initial state
//-----------------------------------------------------------------------------

// What can only be applied once the first layout is known.
struct PendingView {
  double zoom = 1.0;
  bool has_center = false;
  dvec2 center{0.0};
};

void apply_lab_flags(AppState& state, const std::vector<std::string>& labs) {
  const std::vector<std::string>& names = lab_names();
  for (const std::string& assignment : labs) {
    const std::size_t equals = assignment.find('=');
    const std::string name = assignment.substr(0, equals);
    const std::string impl_text = equals == std::string::npos ? "" : assignment.substr(equals + 1);
    try {
      LabSelection check;
      apply_lab_choice(check, assignment);  // the framework's own validation and message
    } catch (const std::exception& error) {
      note_error(state, error.what());
      continue;
    }
    if (name != "all" && std::find(names.begin(), names.end(), name) == names.end()) {
      note_error(state, "--lab " + assignment + ": the viewer chooses whole labs (use texel render for one step)");
      continue;
    }
    const LabImpl impl = impl_text == "student" ? LabImpl::Student : LabImpl::Reference;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (name == "all" || names[i] == name) set_lab(state, i, impl);
    }
  }
}

PendingView initial_state(AppState& state, const ViewerOptions& o) {
  state.scene_root = o.root.empty() ? default_scene_root() : o.root;
  state.catalog = find_scenes(state.scene_root);
  if (!load_scene_into(state, o.scene)) {
    std::cerr << "texel-view: " << state.messages.scene_error << "\n";
    // Something to look at meanwhile; the error stays on screen until a scene loads.
    const std::string error = state.messages.scene_error;
    load_scene_into(state, "");
    state.messages.scene_error = error + " (showing the built-in demo)";
  }

  apply_lab_flags(state, o.labs);
  parse_difference_mode(o.mode, state.display.difference.mode);
  state.display.difference.gain = o.gain;
  state.display.difference.heat_max = o.heat_max;
  state.display.difference.delta_e_max = o.delta_e_max;
  parse_buffer_view(o.view, state.display.view);
  state.pipeline.derivatives = o.derivatives == "quad" ? DerivativeMode::QuadDifferences : DerivativeMode::Analytic;
  if (o.interpolation == "affine") state.pipeline.interpolation.mode = perspective::InterpolationMode::Affine;
  if (o.interpolation == "spans") state.pipeline.interpolation.mode = perspective::InterpolationMode::AffineSpans;
  state.pipeline.interpolation.span = o.span;
  int w = 0, h = 0;
  if (!o.render_size.empty() && parse_size(o.render_size, w, h)) state.render_size = ivec2(std::min(w, kMaxRenderSide), std::min(h, kMaxRenderSide));

  if (state.scene_loaded) {
    for (const std::string& edit : o.sampler_edits) {
      if (std::string error = apply_sampler_edit(state, edit); !error.empty()) note_error(state, error);
    }
    double azimuth = 0, elevation = 0;
    if (!o.orbit.empty() && parse_pair(o.orbit, azimuth, elevation)) {
      state.scene.working.camera = orbit(state.scene.working.camera, azimuth, elevation);
    }
    if (o.dolly != 1.0) state.scene.working.camera = dolly(state.scene.working.camera, o.dolly);
    state.scene_changed();
  }

  state.show.student_pane = o.panes.find("student") != std::string::npos;
  state.show.reference_pane = o.panes.find("reference") != std::string::npos;
  state.show.difference_pane = o.panes.find("difference") != std::string::npos;
  state.swapped = o.swap;
  state.show.side_panel = !o.no_panel;
  state.show.inspector = o.inspector;
  state.show.help = o.help;
  state.show.pixel_grid = !o.no_grid;
  double x = 0, y = 0;
  if (!o.inspect.empty() && parse_pair(o.inspect, x, y)) {
    state.pinned_pixel = ivec2(int(std::floor(x)), int(std::floor(y)));
    state.show.inspector = true;
  }
  if (!o.screenshot.empty()) state.screenshot_path = o.screenshot;
  if (!o.save_scene.empty()) state.save_scene_path = o.save_scene;

  PendingView pending;
  pending.zoom = next_zoom(o.zoom, 0);
  if (!o.center.empty() && parse_pair(o.center, x, y)) {
    pending.has_center = true;
    pending.center = dvec2(x, y);
  }
  return pending;
}

void apply_pending_view(AppState& state, const Layout& layout, const PendingView& pending) {
  const dvec2 pane(layout.image_area_size.x, layout.image_area_size.y);
  const ivec2 size = state.effective_render_size();
  const dvec2 center = pending.has_center ? pending.center : dvec2(size) * 0.5;
  state.view.zoom = pending.zoom;
  state.view.offset = glm::floor(pane * 0.5 - center * pending.zoom);
  if (!pending.has_center && pending.zoom == 1.0) state.view = centered_1to1(size, pane);
}

//-----------------------------------------------------------------------------
// [SECTION] setup: GLFW window, OpenGL 3.3 core context, Dear ImGui
//-----------------------------------------------------------------------------

void glfw_error(int code, const char* description) { std::cerr << "texel-view: GLFW error " << code << ": " << description << "\n"; }

GLFWwindow* create_window(int width, int height, bool vsync) {
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) return nullptr;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // 1:1 pixels: no multisampling, no sRGB framebuffer conversion of the 8-bit pane images.
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(width, height, "texel-view", nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(vsync ? 1 : 0);
  return window;
}

void setup_imgui(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the same layout every start (and no files written by tests)
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.FrameRounding = 2.0f;
  style.ItemSpacing = ImVec2(6, 4);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

//-----------------------------------------------------------------------------
// [SECTION] keys
//-----------------------------------------------------------------------------

template <class Enum>
Enum cycle(const std::vector<Enum>& values, Enum current, int step) {
  std::size_t index = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] == current) index = i;
  }
  const long n = long(values.size());
  return values[std::size_t(((long(index) + step) % n + n) % n)];
}

void handle_keys(AppState& state, const Layout& layout, GLFWwindow* window) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  const int step = io.KeyShift ? -1 : 1;
  if (pressed(GLFW_KEY_R)) state.swapped = !state.swapped;
  if (pressed(GLFW_KEY_D) || pressed(GLFW_KEY_3)) state.show.difference_pane = !state.show.difference_pane;
  if (pressed(GLFW_KEY_1)) state.show.student_pane = !state.show.student_pane;
  if (pressed(GLFW_KEY_2)) state.show.reference_pane = !state.show.reference_pane;
  if (pressed(GLFW_KEY_M)) state.display.difference.mode = cycle(difference_modes(), state.display.difference.mode, step);
  if (pressed(GLFW_KEY_V)) state.display.view = cycle(buffer_views(), state.display.view, step);
  if (pressed(GLFW_KEY_Z)) state.show.inspector = !state.show.inspector;
  if (pressed(GLFW_KEY_X)) state.pinned_pixel.reset();
  if (pressed(GLFW_KEY_G)) state.show.pixel_grid = !state.show.pixel_grid;
  if (pressed(GLFW_KEY_SPACE)) state.view_initialized = false;
  if (pressed(GLFW_KEY_F)) {
    state.view = fit_to_pane(state.effective_render_size(),
                             dvec2(layout.image_area_size.x, layout.image_area_size.y));
  }
  const dvec2 center(0.5 * layout.image_area_size.x, 0.5 * layout.image_area_size.y);
  if (pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD)) {
    state.view = zoom_about(state.view, next_zoom(state.view.zoom, 1), center);
  }
  if (pressed(GLFW_KEY_MINUS) || pressed(GLFW_KEY_KP_SUBTRACT)) {
    state.view = zoom_about(state.view, next_zoom(state.view.zoom, -1), center);
  }
  if (pressed(GLFW_KEY_C) && state.scene_loaded) reset_camera(state);
  if (pressed(GLFW_KEY_S)) {
    if (io.KeyCtrl) {
      save_scene_file(state, state.save_scene_path);
    } else {
      state.screenshot_requested = true;
    }
  }
  if (pressed(GLFW_KEY_TAB)) state.show.side_panel = !state.show.side_panel;
  if (pressed(GLFW_KEY_F1)) state.show.help = !state.show.help;
  if (pressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window, GLFW_TRUE);
}

//-----------------------------------------------------------------------------
// [SECTION] render results -> pane textures
//-----------------------------------------------------------------------------

void receive_result(AppState& state, PaneTextures& textures, RenderResult result) {
  textures.student.upload(result.student_image);
  textures.reference.upload(result.reference_image);
  textures.difference.upload(result.difference_image);
  JobTiming timing;
  timing.student_ms = result.rendered_student ? result.student->color_ms : 0.0;
  timing.reference_ms = result.rendered_reference ? result.reference->color_ms : 0.0;
  timing.color_wall_ms = result.color_wall_ms;
  timing.buffers_wall_ms = result.buffers_wall_ms;
  timing.display_ms = result.display_ms;
  timing.job_ms = result.job_ms;
  timing.both_rendered = result.rendered_student && result.rendered_reference;
  state.timings.add_job(timing);
  state.result = std::move(result);
  ++state.results_received;
}

void wake_event_loop() { glfwPostEmptyEvent(); }

//-----------------------------------------------------------------------------
// [SECTION] finishing a headless run: screenshot, saved scene, layout, report
//-----------------------------------------------------------------------------

bool take_screenshot(AppState& state, const std::string& path, int width, int height) {
  try {
    write_screenshot(path, read_framebuffer(width, height));
    state.messages.info = "wrote " + path;
    state.messages.action_error.clear();
    return true;
  } catch (const std::exception& error) {
    state.messages.action_error = error.what();
    std::cerr << "texel-view: " << error.what() << "\n";
    return false;
  }
}

bool write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  return bool(out.flush());
}

// Returns the exit code of a headless run.
int finish_headless(AppState& state, const ViewerOptions& o, const Layout& layout, int fb_width, int fb_height,
                    bool timed_out) {
  int code = 0;
  if (timed_out) {
    std::cerr << "texel-view: gave up waiting for the renders after " << o.timeout << " s\n";
    code = 3;
  }
  if (!o.screenshot.empty() && !take_screenshot(state, o.screenshot, fb_width, fb_height)) code = 1;
  if (!o.save_scene.empty()) {
    if (save_scene_file(state, o.save_scene)) {
      std::cerr << "texel-view: " << state.messages.info << "\n";
    } else {
      std::cerr << "texel-view: " << state.messages.action_error << "\n";
      code = 1;
    }
  }
  if (!o.layout.empty() && !write_text_file(o.layout, layout_json(state, layout))) {
    std::cerr << "texel-view: cannot write " << o.layout << "\n";
    code = 1;
  }
  // Errors the window showed, for whoever runs it without looking.
  if (state.result) {
    for (const auto* side : {state.result->student.get(), state.result->reference.get()}) {
      if (side != nullptr && !side->error.empty()) std::cerr << "texel-view: shown in the window: " << side->error << "\n";
    }
  }
  if (!state.messages.scene_error.empty()) {
    std::cerr << "texel-view: shown in the window: " << state.messages.scene_error << "\n";
  }
  return code;
}

}  // namespace

//-----------------------------------------------------------------------------
// [SECTION] main: setup -> loop -> cleanup
//-----------------------------------------------------------------------------

int main(int argc, char** argv) {
  CLI::App app{"texel-view: student | reference | difference, side by side"};
  ViewerOptions options;
  add_viewer_options(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  }
  int window_width = 1600, window_height = 900;
  parse_size(options.window_size, window_width, window_height);
  const bool headless = options.frames > 0;

  // ---- setup -------------------------------------------------------------------------------
  GLFWwindow* window = create_window(window_width, window_height, !options.no_vsync && !headless);
  if (window == nullptr) {
    std::cerr << "texel-view: cannot open an OpenGL 3.3 core window (no display? try xvfb-run)\n";
    return 1;
  }
  setup_imgui(window);

  int exit_code = 0;
  {
    AppState state;
    PaneTextures textures;
    const PendingView pending = initial_state(state, options);
    bool pending_applied = false;
    HeadlessRun run(options.frames, options.timeout);
    Layout previous_layout;
    bool have_previous = false;
    const auto start = Clock::now();
    auto last_frame = start;

    // ---- loop --------------------------------------------------------------------------------
    while (!glfwWindowShouldClose(window)) {
      const bool busy = state.worker.busy();
      if (headless || options.animate) {
        glfwPollEvents();
      } else if (busy) {
        glfwWaitEventsTimeout(0.01);  // the job's end also posts an event
      } else {
        glfwWaitEventsTimeout(0.5);
      }
      const auto frame_start = Clock::now();

      if (auto finished = state.worker.poll()) receive_result(state, textures, std::move(*finished));
      if (state.scene_loaded && !state.worker.busy() && !state.result_is_current()) {
        state.worker.start(state.make_request(), &wake_event_loop);
      }

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      const Layout layout = compute_layout(state, ImGui::GetIO().DisplaySize);
      update_view_for_layout(state, layout, have_previous ? &previous_layout : nullptr);
      if (!pending_applied && layout.image_area_size.x > 0) {
        apply_pending_view(state, layout, pending);
        pending_applied = true;
      }
      handle_keys(state, layout, window);
      draw_panes(state, textures, layout);
      draw_side_panel(state, layout);
      draw_inspector(state, layout);
      draw_help_window(state);
      ImGui::Render();

      int fb_width = 0, fb_height = 0;
      glfwGetFramebufferSize(window, &fb_width, &fb_height);
      glViewport(0, 0, fb_width, fb_height);
      glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      const auto drawn = Clock::now();

      if (state.screenshot_requested) {
        state.screenshot_requested = false;
        take_screenshot(state, state.screenshot_path, fb_width, fb_height);
      }
      if (headless) {
        const bool settled = !state.worker.busy() && (!state.scene_loaded || state.result_is_current());
        const double elapsed = ms_between(start, Clock::now()) / 1000.0;
        const bool done = options.animate ? run.frame_done(true, elapsed) && !state.worker.busy()
                                          : run.frame_done(settled, elapsed);
        if (done) {
          exit_code = finish_headless(state, options, layout, fb_width, fb_height, run.timed_out());
          glfwSetWindowShouldClose(window, GLFW_TRUE);
        }
      }
      glfwSwapBuffers(window);

      const auto frame_end = Clock::now();
      state.timings.add_frame(ms_between(frame_start, drawn), ms_between(last_frame, frame_end));
      last_frame = frame_end;
      previous_layout = layout;
      have_previous = true;
      // --animate: a small orbit whenever the last job is done, so every job renders both sides.
      if (options.animate && state.scene_loaded && !state.worker.busy() && state.result_is_current()) {
        state.scene.working.camera = orbit(state.scene.working.camera, 1.0, 0.0);
        state.scene_changed();
      }
    }
    if (auto finished = state.worker.wait()) receive_result(state, textures, std::move(*finished));
    if (options.report) {
      const ivec2 size = state.effective_render_size();
      std::ostringstream title;
      title << (state.scene_loaded ? state.scene.label : "(no scene)") << " at " << size.x << "x" << size.y << ", "
            << student_labs_text(state) << ", " << std::thread::hardware_concurrency() << " cores";
      std::cout << state.timings.report(title.str()) << std::flush;
    }
    // ---- cleanup (textures first, while the context exists) --------------------------------------
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return exit_code;
}
