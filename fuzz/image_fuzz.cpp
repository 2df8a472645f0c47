// libFuzzer target: image files (PNG, JPEG, BMP, TGA, HDR, ...) through load_image
// (framework/image/image_io.hpp), decoded both as sRGB and as linear data. Undecodable files
// must end in InputError naming the path; a decoded image must have width * height pixels,
// all finite.
#include <stb_image.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "framework/core/error.hpp"
#include "framework/image/image_io.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = texel::fuzz::write_input("image", data, size);
  // load_image takes up to 2^26 pixels; decoding that many takes seconds under ASan, which
  // would slow the search to a crawl. Headers claiming 2^22 to 2^26 pixels are skipped; above
  // 2^26 the loader must refuse them from the header alone, which is fast and still tested.
  int width = 0, height = 0, channels = 0;
  if (stbi_info(path.c_str(), &width, &height, &channels)) {
    const long long pixels = (long long)width * height;
    if (pixels > (1LL << 22) && pixels <= (1LL << 26) && width <= 16384 && height <= 16384) return 0;
  }
  for (const texel::ColorEncoding encoding : {texel::ColorEncoding::Srgb, texel::ColorEncoding::Linear}) {
    try {
      const texel::Image image = texel::load_image(path, encoding);
      if (image.width <= 0 || image.height <= 0 ||
          image.pixels.size() != std::size_t(image.width) * std::size_t(image.height)) {
        __builtin_trap();
      }
      for (const texel::vec4& p : image.pixels) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(p.w)) __builtin_trap();
      }
    } catch (const texel::InputError&) {
    }
  }
  return 0;
}
