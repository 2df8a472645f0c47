#include "apps/texel/bench_variants.hpp"

namespace texel::app {

namespace {

BenchVariant filter_variant(const char* name, Filter filter, const char* description) {
  BenchVariant v;
  v.lab = "uv_mapping";
  v.name = name;
  v.filter = filter;
  v.description = description;
  return v;
}

BenchVariant interpolation_variant(std::string name, perspective::InterpolationMode mode, int span,
                                   std::string description) {
  BenchVariant v;
  v.lab = "perspective";
  v.name = std::move(name);
  v.interpolation.mode = mode;
  v.interpolation.span = span;
  v.description = std::move(description);
  if (mode == perspective::InterpolationMode::AffineSpans) {
    v.gl_expressible = false;
    v.gl_note = "GL has no affine-span interpolation (only smooth and noperspective varyings)";
  }
  return v;
}

BenchVariant mip_variant(std::string name, MipMode mode, float anisotropy, std::string description) {
  BenchVariant v;
  v.lab = "mipmap";
  v.name = std::move(name);
  v.filter = Filter::Linear;
  v.mip_mode = mode;
  v.max_anisotropy = anisotropy;
  v.footprint = FootprintFilter::Probes;  // a scene's own EWA sampler would blur the comparison
  v.description = std::move(description);
  return v;
}

}  // namespace

std::vector<BenchVariant> bench_variants(const std::string& lab) {
  using perspective::InterpolationMode;
  std::vector<BenchVariant> variants;
  if (lab == "uv_mapping") {
    variants.push_back(filter_variant("nearest", Filter::Nearest, "nearest texel (mag and min), the scene's mip mode"));
    variants.push_back(filter_variant("bilinear", Filter::Linear, "bilinear (mag and min), the scene's mip mode"));
  } else if (lab == "perspective") {
    variants.push_back(interpolation_variant("affine", InterpolationMode::Affine, 16,
                                             "screen-space (affine) barycentrics everywhere"));
    for (int span : {32, 16, 8}) {
      variants.push_back(interpolation_variant("spans " + std::to_string(span), InterpolationMode::AffineSpans, span,
                                               "perspective-correct every " + std::to_string(span) +
                                                   " pixels along a row, affine between"));
    }
    variants.push_back(interpolation_variant("exact", InterpolationMode::Exact, 16, "perspective-correct at every pixel"));
  } else if (lab == "mipmap") {
    variants.push_back(mip_variant("none", MipMode::None, 1.0f, "bilinear on the base level only"));
    variants.push_back(mip_variant("nearest-mip", MipMode::Nearest, 1.0f, "bilinear in the nearest level"));
    variants.push_back(mip_variant("trilinear", MipMode::Linear, 1.0f, "bilinear in two levels, blended"));
    for (int n : {2, 4, 8, 16}) {
      variants.push_back(mip_variant("aniso " + std::to_string(n), MipMode::Linear, float(n),
                                     "trilinear probes along the major axis, at most " + std::to_string(n)));
    }
    // EWA with the same eccentricity limit as the strongest probes, 16 (framework/sampling/ewa_filter.hpp).
    BenchVariant ewa = mip_variant("ewa", MipMode::Linear, 16.0f,
                                   "elliptical weighted average (Gaussian), major/minor at most 16, two levels blended");
    ewa.footprint = FootprintFilter::Ewa;
    ewa.gl_expressible = false;
    ewa.gl_note = "GL has no EWA filter (its anisotropic filtering is the probes variants)";
    variants.push_back(ewa);
    for (int k : {2, 4}) {
      BenchVariant ss = mip_variant("ss " + std::to_string(k) + "x" + std::to_string(k), MipMode::Linear, 1.0f,
                                    "trilinear at " + std::to_string(k) + "x" + std::to_string(k) +
                                        " the size, box-filtered down");
      ss.supersample = k;
      ss.gl_expressible = false;
      ss.gl_note = "supersampling is not compared with GL";
      variants.push_back(ss);
    }
  }
  return variants;
}

Scene apply_variant(const Scene& scene, const BenchVariant& variant) {
  Scene changed = scene;  // textures and meshes are shared, samplers copied
  for (Sampler& sampler : changed.samplers) {
    if (variant.filter) sampler.mag_filter = sampler.min_filter = *variant.filter;
    if (variant.mip_mode) sampler.mip_mode = *variant.mip_mode;
    if (variant.max_anisotropy) sampler.max_anisotropy = *variant.max_anisotropy;
    if (variant.footprint) sampler.footprint = *variant.footprint;
  }
  return changed;
}

RenderOptions variant_render_options(const BenchVariant& variant, int width, int height, const PipelineOptions& base) {
  RenderOptions options;
  options.width = width * variant.supersample;
  options.height = height * variant.supersample;
  options.pipeline = base;
  options.pipeline.interpolation = variant.interpolation;
  return options;
}

}  // namespace texel::app
