// libFuzzer target: Wavefront OBJ files through load_obj (framework/mesh/obj_loader.hpp).
// Malformed files must end in InputError naming the file and line; nothing else may escape.
// The input is written to model.obj in a private directory, beside a fixed model.mtl, so
// "mtllib model.mtl" and material names are exercised too.
#include <cstdint>
#include <cstring>
#include <string>

#include "framework/core/error.hpp"
#include "framework/mesh/obj_loader.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool mtl_written = [] {
    const char mtl[] = "newmtl red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 32\nmap_Kd missing.png\n";
    texel::fuzz::write_input("model.mtl", reinterpret_cast<const std::uint8_t*>(mtl), std::strlen(mtl));
    return true;
  }();
  (void)mtl_written;
  const std::string path = texel::fuzz::write_input("model.obj", data, size);
  try {
    const texel::ObjModel model = texel::load_obj(path);
    // Every index must point at a vertex (the renderer trusts them).
    for (const std::uint32_t index : model.mesh.indices) {
      if (index >= model.mesh.positions.size()) __builtin_trap();
    }
  } catch (const texel::InputError&) {
  }
  return 0;
}
