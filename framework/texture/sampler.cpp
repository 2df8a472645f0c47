#include "framework/texture/sampler.hpp"

namespace texel {

const char* to_string(Wrap wrap) {
  switch (wrap) {
    case Wrap::Repeat: return "repeat";
    case Wrap::MirroredRepeat: return "mirrored_repeat";
    case Wrap::ClampToEdge: return "clamp_to_edge";
    case Wrap::ClampToBorder: return "clamp_to_border";
  }
  return "unknown";
}

const char* to_string(Filter filter) {
  switch (filter) {
    case Filter::Nearest: return "nearest";
    case Filter::Linear: return "linear";
  }
  return "unknown";
}

const char* to_string(MipMode mode) {
  switch (mode) {
    case MipMode::None: return "none";
    case MipMode::Nearest: return "nearest";
    case MipMode::Linear: return "linear";
  }
  return "unknown";
}

const char* to_string(FootprintFilter footprint) {
  switch (footprint) {
    case FootprintFilter::Probes: return "probes";
    case FootprintFilter::Ewa: return "ewa";
  }
  return "unknown";
}

// Each parser tries every value of its enum against to_string, so the names live in one place.
bool parse_wrap(const std::string& name, Wrap& out) {
  for (Wrap wrap : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder}) {
    if (name == to_string(wrap)) {
      out = wrap;
      return true;
    }
  }
  return false;
}

bool parse_filter(const std::string& name, Filter& out) {
  for (Filter filter : {Filter::Nearest, Filter::Linear}) {
    if (name == to_string(filter)) {
      out = filter;
      return true;
    }
  }
  return false;
}

bool parse_mip_mode(const std::string& name, MipMode& out) {
  for (MipMode mode : {MipMode::None, MipMode::Nearest, MipMode::Linear}) {
    if (name == to_string(mode)) {
      out = mode;
      return true;
    }
  }
  return false;
}

bool parse_footprint(const std::string& name, FootprintFilter& out) {
  for (FootprintFilter footprint : {FootprintFilter::Probes, FootprintFilter::Ewa}) {
    if (name == to_string(footprint)) {
      out = footprint;
      return true;
    }
  }
  return false;
}

}  // namespace texel
