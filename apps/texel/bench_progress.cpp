#include "apps/texel/bench_progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace texel::app {

ProgressLine::ProgressLine(int total_steps, bool enabled)
    : total_(total_steps), enabled_(enabled), tty_(isatty(STDERR_FILENO) != 0) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::step(const std::string& what) {
  if (!enabled_) return;
  ++done_;
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on the + chain.
  std::string text = "[";
  text += std::to_string(done_);
  text += '/';
  text += std::to_string(total_);
  text += "] ";
  text += what;
  if (tty_) {
    // Pad over the rest of a longer previous line.
    const std::string padding(last_length_ > text.size() ? last_length_ - text.size() : 0, ' ');
    std::fprintf(stderr, "\r%s%s", text.c_str(), padding.c_str());
    last_length_ = text.size();
  } else {
    std::fprintf(stderr, "%s\n", text.c_str());
  }
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (enabled_ && tty_ && last_length_ > 0) {
    std::fprintf(stderr, "\r%s\r", std::string(last_length_, ' ').c_str());
    std::fflush(stderr);
    last_length_ = 0;
  }
}

}  // namespace texel::app
