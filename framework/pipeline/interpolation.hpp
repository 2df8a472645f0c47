#pragma once
// How attributes are interpolated across a triangle: the knob of lab 02 that trades time for
// error (its steps compute the barycentrics each mode uses).

namespace texel {

enum class InterpolationMode {
  Exact,        // perspective-correct at every pixel
  Affine,       // screen-space barycentrics (wrong under perspective; for contrast)
  AffineSpans,  // perspective-correct every `span` pixels along a row, affine in between
};

struct InterpolationOptions {
  InterpolationMode mode = InterpolationMode::Exact;
  int span = 16;  // pixels per span in AffineSpans mode
};

}  // namespace texel
