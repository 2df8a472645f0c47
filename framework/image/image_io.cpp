#include "framework/image/image_io.hpp"

// Debian's libstb ships the compiled implementations, so only the declarations are included
// here (no STB_IMAGE_IMPLEMENTATION).
#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <system_error>
#include <thread>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/image/color.hpp"

namespace texel {
namespace {

namespace fs = std::filesystem;

struct StbFree {
  void operator()(void* pixels) const { stbi_image_free(pixels); }
};

std::string failure_reason() {
  const char* reason = stbi_failure_reason();
  return reason ? reason : "unknown reason";
}

void require_existing_file(const std::string& path) {
  std::error_code error;
  const auto status = fs::status(path, error);
  if (error || !fs::exists(status)) throw InputError(path + ": file not found");
  if (fs::is_directory(status)) throw InputError(path + ": is a directory, not an image file");
}

// The largest image taken: 16384 a side (the usual GL_MAX_TEXTURE_SIZE) and 2^26 pixels (1 GiB
// as linear floats). A 75-byte GIF header can claim 14000 x 12000 pixels, and stb allocates the
// whole canvas before it reads a single pixel; the size is checked on the header first.
constexpr int kMaxImageSide = 16384;
constexpr long long kMaxImagePixels = 1LL << 26;

// stb accepts some headers with a zero width or height (a PNM "2 0"): no texture can use that.
void require_pixels(const std::string& path, int width, int height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0) throw InputError(path + ": the image has no pixels (" + size + ")");
  if (width > kMaxImageSide || height > kMaxImageSide || (long long)width * height > kMaxImagePixels) {
    throw InputError(path + ": the image is " + size + " pixels; at most " + std::to_string(kMaxImageSide) +
                     " a side and " + std::to_string(kMaxImagePixels) + " pixels are taken");
  }
}

// stb_image also decodes PNM, GIF, PSD and PIC, which texel does not document or need, and
// Debian's build of those decoders reads out of bounds on some malformed files (a 21-byte
// 16-bit PGM crashes it: fuzz/corpus/image/finding-pgm-16bit-overread.pgm). They are refused
// by their magic bytes before stb sees them (TGA, which has none, stays accepted).
void refuse_undocumented_formats(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  char magic[4] = {0, 0, 0, 0};
  file.read(magic, sizeof magic);
  const auto starts = [&](const char* prefix, std::size_t n) { return std::equal(prefix, prefix + n, magic); };
  const char* format = nullptr;
  if (magic[0] == 'P' && magic[1] >= '1' && magic[1] <= '7') format = "PNM";
  else if (starts("GIF8", 4)) format = "GIF";
  else if (starts("8BPS", 4)) format = "PSD";
  else if (starts("\x53\x80\xF6\x34", 4)) format = "PIC";
  if (format != nullptr) {
    throw InputError(path + ": " + format + " images are not supported (use PNG, JPEG, BMP, TGA or Radiance HDR)");
  }
}

Image load_hdr(const std::string& path) {
  int width = 0, height = 0, channels = 0;
  std::unique_ptr<float, StbFree> data(stbi_loadf(path.c_str(), &width, &height, &channels, 4));
  if (!data) throw InputError(path + ": cannot decode image (" + failure_reason() + ")");
  require_pixels(path, width, height);
  Image image(width, height);
  const float* source = data.get();
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    vec4 texel(source[4 * i], source[4 * i + 1], source[4 * i + 2], source[4 * i + 3]);
    // Radiance files can carry values no float holds; keep every texel finite.
    for (int c = 0; c < 4; ++c) {
      if (!std::isfinite(texel[c])) texel[c] = 0.0f;
    }
    image.pixels[i] = texel;
  }
  return image;
}

Image load_8bit(const std::string& path, ColorEncoding encoding) {
  int width = 0, height = 0, channels = 0;
  std::unique_ptr<stbi_uc, StbFree> data(stbi_load(path.c_str(), &width, &height, &channels, 4));
  if (!data) throw InputError(path + ": cannot decode image (" + failure_reason() + ")");
  require_pixels(path, width, height);
  Image image(width, height);
  const stbi_uc* source = data.get();
  const bool decode = encoding == ColorEncoding::Srgb;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    vec4 texel;
    for (int c = 0; c < 3; ++c) {
      const stbi_uc value = source[4 * i + std::size_t(c)];
      texel[c] = decode ? srgb8_to_linear(value) : float(value) / 255.0f;
    }
    texel.a = float(source[4 * i + 3]) / 255.0f;  // alpha is linear in every file
    image.pixels[i] = texel;
  }
  return image;
}

// A name beside `path` that no other writer (thread or process) picks at the same time.
fs::path temporary_name_for(const fs::path& path) {
  static std::atomic<std::uint64_t> counter{0};
  const auto stamp = std::uint64_t(std::chrono::steady_clock::now().time_since_epoch().count());
  const auto thread = std::uint64_t(std::hash<std::thread::id>{}(std::this_thread::get_id()));
  fs::path name = path;
  name += ".partial-" + std::to_string(stamp ^ thread) + "-" + std::to_string(counter.fetch_add(1));
  return name;
}

void append_bytes(void* context, void* data, int size) {
  auto& bytes = *static_cast<std::vector<unsigned char>*>(context);
  const auto* begin = static_cast<const unsigned char*>(data);
  bytes.insert(bytes.end(), begin, begin + size);
}

}  // namespace

unsigned char quantize_unorm8(float value) {
  // `!(value > 0)` also catches NaN, which must never reach the rounding below.
  if (!(value > 0.0f)) return 0;
  if (value >= 1.0f) return 255;
  return static_cast<unsigned char>(std::lround(value * 255.0f));
}

Image load_image(const std::string& path, ColorEncoding encoding) {
  require_existing_file(path);
  refuse_undocumented_formats(path);
  int width = 0, height = 0, channels = 0;
  if (stbi_info(path.c_str(), &width, &height, &channels)) require_pixels(path, width, height);
  if (stbi_is_hdr(path.c_str())) return load_hdr(path);
  return load_8bit(path, encoding);
}

void write_png(const std::string& path, const Image& image, ColorEncoding encoding) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != std::size_t(image.width) * std::size_t(image.height)) {
    throw InputError(path + ": cannot write an image of " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " pixels with " + std::to_string(image.pixels.size()) +
                     " values");
  }

  std::vector<unsigned char> rgba(image.pixels.size() * 4);
  const bool encode = encoding == ColorEncoding::Srgb;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const vec4& pixel = image.pixels[i];
    for (int c = 0; c < 3; ++c) {
      float value = pixel[c];
      // Encode only inside [0, 1]; outside, quantization clamps anyway.
      if (encode && value > 0.0f && value < 1.0f) value = linear_to_srgb(value);
      rgba[4 * i + std::size_t(c)] = quantize_unorm8(value);
    }
    rgba[4 * i + 3] = quantize_unorm8(pixel.a);
  }

  std::vector<unsigned char> png;
  if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 4, rgba.data(), image.width * 4) ||
      png.empty()) {
    throw InputError(path + ": cannot encode PNG");
  }

  const fs::path target(path);
  const fs::path temporary = temporary_name_for(target);
  auto fail = [&](const std::string& what) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw InputError(path + ": " + what);
  };
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) fail("cannot create file (does the folder exist and is it writable?)");
    out.write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    out.close();
    if (!out) fail("write failed (disk full?)");
  }
  std::error_code error;
  fs::rename(temporary, target, error);
  if (error) fail("cannot replace file: " + error.message());
}

}  // namespace texel
