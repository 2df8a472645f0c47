#pragma once
// The cube's faces solved for the direction, for tests that need a point of a face without
// going through the lookup under test: the table of OpenGL 4.6 §8.13 read backwards.
#include "framework/core/types.hpp"

namespace texel::testing {

// The point of face `face` (GL order +X, -X, +Y, -Y, +Z, -Z) at face coordinates (sc, tc) in
// [-1, 1], on the cube [-1, 1]^3 (e.g. +X has sc = -z, tc = -y, ma = x).
inline dvec3 face_point(int face, double sc, double tc) {
  switch (face) {
    case 0: return {1.0, -tc, -sc};
    case 1: return {-1.0, -tc, sc};
    case 2: return {sc, 1.0, tc};
    case 3: return {sc, -1.0, -tc};
    case 4: return {sc, -tc, 1.0};
    default: return {-sc, -tc, -1.0};
  }
}

}  // namespace texel::testing
