// frame_stats_json: the statistics of a frame as JSON (the `texel render --stats` output).
#include <nlohmann/json.hpp>

#include "framework/render/renderer.hpp"

namespace texel {

namespace {

nlohmann::json pass_json(const PassStats& pass) {
  return {
      {"name", pass.name},
      {"milliseconds", pass.milliseconds},
      {"triangles", {{"in", pass.triangles_in},
                     {"clipped", pass.triangles_clipped},
                     {"culled", pass.triangles_culled},
                     {"rasterized", pass.triangles_rasterized}}},
      {"fragments", {{"shaded", pass.fragments_shaded}, {"depth_rejected", pass.fragments_depth_rejected}}},
      {"texture_samples", pass.shading.texture_samples},
      {"texels_fetched", pass.shading.texels_fetched},
      {"shadow_lookups", pass.shading.shadow_lookups},
      {"pyramids_built", pass.shading.pyramids_built},
      {"mip_levels_built", pass.shading.mip_levels_built},
  };
}

}  // namespace

std::string frame_stats_json(const FrameStats& stats, const Scene& scene, const RenderOptions& options) {
  nlohmann::json ran = nlohmann::json::array();
  PassStats total;
  for (const PassStats& pass : stats.passes_ran) {
    ran.push_back(pass_json(pass));
    total.triangles_in += pass.triangles_in;
    total.triangles_clipped += pass.triangles_clipped;
    total.triangles_culled += pass.triangles_culled;
    total.triangles_rasterized += pass.triangles_rasterized;
    total.fragments_shaded += pass.fragments_shaded;
    total.fragments_depth_rejected += pass.fragments_depth_rejected;
    total.shading += pass.shading;
    total.milliseconds += pass.milliseconds;
  }
  total.name = "total";
  nlohmann::json skipped = nlohmann::json::array();
  for (const SkippedPass& pass : stats.passes_skipped) skipped.push_back({{"name", pass.name}, {"reason", pass.reason}});

  nlohmann::json labs;
  for (const std::string& lab : lab_names()) labs[lab] = to_string(options.pipeline.labs.lab(lab));
  for (const auto& [marker, impl] : options.pipeline.labs.steps) labs["steps"][marker] = to_string(impl);

  const nlohmann::json out = {
      {"scene", scene.source},
      {"width", options.width > 0 ? options.width : scene.width},
      {"height", options.height > 0 ? options.height : scene.height},
      {"labs", labs},
      {"frame_milliseconds", stats.milliseconds},
      {"passes_ran", ran},
      {"passes_skipped", skipped},
      {"resources_built", stats.resources_built},
      {"resources_skipped", stats.resources_skipped},
      {"total", pass_json(total)},
  };
  return out.dump(2);
}

}  // namespace texel
