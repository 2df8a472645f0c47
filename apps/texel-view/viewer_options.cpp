#include "apps/texel-view/viewer_options.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace texel::view {

namespace {

CLI::Validator size_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        int w = 0, h = 0;
        return parse_size(text, w, h) ? std::string() : "expected WIDTHxHEIGHT (1 to 16384 each), got " + text;
      },
      "WxH");
}

CLI::Validator pair_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double x = 0, y = 0;
        return parse_pair(text, x, y) ? std::string() : "expected two numbers X,Y, got " + text;
      },
      "X,Y");
}

CLI::Validator panes_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::size_t start = 0;
        while (start <= text.size()) {
          const std::size_t comma = std::min(text.find(',', start), text.size());
          const std::string name = text.substr(start, comma - start);
          if (name != "student" && name != "reference" && name != "difference") {
            return "expected a comma-separated list of student, reference, difference; got \"" + name + "\"";
          }
          start = comma + 1;
        }
        return "";
      },
      "LIST");
}

}  // namespace

bool parse_size(const std::string& text, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X')) return false;
  if (w < 1 || h < 1 || w > 16384 || h > 16384) return false;
  width = w;
  height = h;
  return true;
}

bool parse_pair(const std::string& text, double& x, double& y) {
  double a = 0, b = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf%c", &a, &b, &extra) != 2) return false;
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  x = a;
  y = b;
  return true;
}

void add_viewer_options(CLI::App& app, ViewerOptions& o) {
  app.add_option("scene,--scene", o.scene, "Scene file (JSON); none: the built-in demo");
  app.add_option("--root", o.root, "Project folder searched for scenes/**/*.json (default: this source tree)");
  app.add_option("--window-size", o.window_size, "Window size in pixels")->check(size_validator());
  app.add_option("--render-size", o.render_size, "Render size (default: the scene's)")->check(size_validator());
  app.add_option("--lab", o.labs, "The student pane's choice per lab: NAME=student|reference (repeatable)")
      ->type_name("NAME=IMPL");
  app.add_option("--mode", o.mode, "Difference mode")
      ->check(CLI::IsMember({"absolute", "signed", "normalized", "heatmap", "perceptual"}));
  app.add_option("--gain", o.gain, "Absolute and signed modes: multiply the difference")->check(CLI::Range(0.0, 255.0));
  app.add_option("--heat-max", o.heat_max, "Heatmap: code difference at the top of the scale")
      ->check(CLI::Range(1.0, 255.0));
  app.add_option("--delta-e-max", o.delta_e_max, "Perceptual: Delta E 2000 at the top of the scale")
      ->check(CLI::Range(0.1, 100.0));
  app.add_option("--view", o.view, "What the student and reference panes show")
      ->check(CLI::IsMember({"color", "uv", "lambda", "level", "normal", "depth"}));
  app.add_option("--derivatives", o.derivatives, "uv derivatives for level of detail")
      ->check(CLI::IsMember({"analytic", "quad"}));
  app.add_option("--interpolation", o.interpolation, "Attribute interpolation (lab 02's knob)")
      ->check(CLI::IsMember({"exact", "affine", "spans"}));
  app.add_option("--span", o.span, "Pixels per span with --interpolation spans")->check(CLI::Range(1, 4096));
  app.add_option("--sampler", o.sampler_edits,
                 "Edit a sampler: INDEX:KEY=VALUE, KEY one of mag_filter, min_filter, mip_mode, wrap_u, wrap_v, "
                 "footprint, max_anisotropy, lod_bias, min_lod, max_lod (repeatable)")
      ->type_name("I:KEY=VALUE");
  app.add_option("--orbit", o.orbit, "Turn the camera: AZIMUTH,ELEVATION degrees")->check(pair_validator());
  app.add_option("--dolly", o.dolly, "Multiply the camera's distance to its target")->check(CLI::Range(0.001, 1000.0));
  app.add_option("--zoom", o.zoom, "Image zoom (screen pixels per image pixel)")->check(CLI::Range(1.0 / 16, 128.0));
  app.add_option("--center", o.center, "Image point X,Y shown at the panes' center")->check(pair_validator());
  app.add_option("--inspect", o.inspect, "Pin the pixel inspector on pixel X,Y (opens it)")->check(pair_validator());
  app.add_option("--panes", o.panes, "Panes shown: any of student,reference,difference")->check(panes_validator());
  app.add_flag("--swap", o.swap, "Start with student and reference flipped (key R)");
  app.add_flag("--no-panel", o.no_panel, "Hide the side panel (key Tab)");
  app.add_flag("--inspector", o.inspector, "Show the pixel inspector (key Z)");
  app.add_flag("--help-window", o.help, "Show the keys window (key F1)");
  app.add_flag("--no-grid", o.no_grid, "No pixel grid when zoomed in");
  app.add_option("--frames", o.frames, "Draw at least N frames, wait for the renders, then finish (headless use)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--screenshot", o.screenshot, "With --frames: save the window as this PNG when finishing");
  app.add_option("--save-scene", o.save_scene, "With --frames: save the state as a scene file when finishing");
  app.add_option("--layout", o.layout, "With --frames: write the panes' screen rectangles as JSON when finishing");
  app.add_flag("--animate", o.animate, "Orbit the camera a little every frame (forces a render per frame)");
  app.add_flag("--report", o.report, "Print frame and render timings at exit");
  app.add_flag("--no-vsync", o.no_vsync, "Do not wait for the display between frames");
  app.add_option("--timeout", o.timeout, "With --frames: give up after this many seconds")->check(CLI::Range(1.0, 86400.0));
}

}  // namespace texel::view
