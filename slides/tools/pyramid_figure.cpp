// mipmap_pyramid_figure: the MIP pyramid of a scene's texture, built by lab 03's downsample
// (the reference's, or yours with --lab mipmap=student), drawn level by level with its size.
// Lab 03's "pyramid levels" figure, and the way to look at step L03.1 before any other step
// is done (the renderer needs steps L03.2 to L03.5 as well to show a level).
//
//   mipmap_pyramid_figure SCENE.json -o OUT.png [--lab mipmap=student] [--texture NAME]
//                         [--layout same|true] [--size PIXELS]
//   --layout same: every level enlarged to the base level's size (see the blur grow);
//   --layout true: every level at its true size relative to the base (the classic picture).
#include <algorithm>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "framework/core/error.hpp"
#include "framework/image/image_io.hpp"
#include "framework/labs/placeholder.hpp"
#include "framework/scene/scene_loader.hpp"
#include "labs/03_mipmap/mipmap.hpp"
#include "slides/tools/mipmap_figure_canvas.hpp"

namespace {

using namespace texel;
using figures::Canvas;

// Draws `level` (row 0 = v = 0 at the bottom) into the w x h box at (x, y), nearest texel.
void draw_level(Canvas& canvas, const TextureLevel& level, int x, int y, int w, int h, bool encode) {
  for (int j = 0; j < h; ++j) {
    const int row = level.height - 1 - std::min(level.height - 1, j * level.height / h);  // top of the box = last row
    for (int i = 0; i < w; ++i) {
      const int column = std::min(level.width - 1, i * level.width / w);
      vec4 c = glm::clamp(level.at(column, row), vec4(0.0f), vec4(1.0f));
      if (encode) c = linear_to_srgb(c);
      c.a = 1.0f;
      if (x + i >= 0 && x + i < canvas.image.width && y + j >= 0 && y + j < canvas.image.height) {
        canvas.image.at(x + i, y + j) = c;
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Lab 03 figure: the MIP pyramid of a scene's texture"};
  std::string scene_path, output = "out/pyramid.png", texture_name, layout = "same";
  std::vector<std::string> lab_choices;
  int size = 160;
  app.add_option("scene", scene_path, "Scene file (JSON) with the texture")->required();
  app.add_option("-o,--output", output, "Output PNG");
  app.add_option("--lab", lab_choices, "Which body a lab runs: NAME=student|reference (repeatable)");
  app.add_option("--texture", texture_name, "The texture's name in the scene (default: the first)");
  app.add_option("--layout", layout, "same: levels enlarged to one size; true: true relative sizes")
      ->check(CLI::IsMember({"same", "true"}));
  app.add_option("--size", size, "Height in pixels of the base level's box")->check(CLI::Range(16, 2048));
  CLI11_PARSE(app, argc, argv);

  try {
    LabSelection labs;
    for (const std::string& choice : lab_choices) apply_lab_choice(labs, choice);
    const Scene scene = load_scene(scene_path);
    if (scene.textures.empty()) throw InputError(scene_path + ": the scene has no texture");
    const Texture2D* source = scene.textures.front().get();
    if (!texture_name.empty()) {
      source = nullptr;
      for (const auto& t : scene.textures) source = t->name() == texture_name ? t.get() : source;
      if (!source) throw InputError(scene_path + ": no texture named \"" + texture_name + "\"");
    }

    Texture2D texture(source->name(), source->base());
    reset_placeholder();
    texture.ensure_pyramid(mipmap::functions(labs).downsample);
    const bool stub = placeholder_hit();

    // Box sizes: the base level's box is `size` pixels high with the texture's aspect.
    const int levels = texture.level_count();
    const float aspect = float(texture.width()) / float(texture.height());
    const int base_w = std::max(1, int(std::round(float(size) * aspect))), base_h = size;
    const int gap = 14, label_height = 34;
    std::vector<std::pair<int, int>> boxes;
    int total_w = gap;
    for (int k = 0; k < levels; ++k) {
      int w = base_w, h = base_h;
      if (layout == "true") {
        w = std::max(1, int(std::round(float(base_w) * float(texture.level(k).width) / float(texture.width()))));
        h = std::max(1, int(std::round(float(base_h) * float(texture.level(k).height) / float(texture.height()))));
      }
      boxes.push_back({w, h});
      total_w += std::max(w, Canvas::text_width(std::to_string(texture.level(k).width) + "x" +
                                                std::to_string(texture.level(k).height))) + gap;
    }
    Canvas canvas(total_w, gap + base_h + label_height, figures::kPaper);
    int x = gap;
    for (int k = 0; k < levels; ++k) {
      const auto [w, h] = boxes[std::size_t(k)];
      const TextureLevel& level = texture.level(k);
      draw_level(canvas, level, x, gap + base_h - h, w, h, scene.color_conversion);
      const std::string size_label = std::to_string(level.width) + "x" + std::to_string(level.height);
      canvas.text(x, gap + base_h + 6, std::to_string(k), figures::kInk);
      canvas.text(x, gap + base_h + 20, size_label, figures::kInk);
      x += std::max(w, Canvas::text_width(size_label)) + gap;
    }

    const std::filesystem::path parent = std::filesystem::path(output).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    write_png(output, canvas.image, ColorEncoding::Linear);  // display colors already
    std::cout << "wrote " << output << " (" << levels << " levels of " << texture.name() << ", built by the "
              << to_string(labs.step("L03.1")) << " downsample)\n";
    if (stub) std::cout << "L03.1 downsample is still a stub: its levels are magenta\n";
    return 0;
  } catch (const InputError& error) {
    std::cerr << "mipmap_pyramid_figure: " << error.what() << "\n";
    return 1;
  }
}
