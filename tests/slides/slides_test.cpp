// The slide decks (slides/CMakeLists.txt) as a lecturer gets them: one HTML file per deck that
// carries its figures and fetches nothing, and that a browser draws. The deck is built by the
// fixture test slides.build_deck (tests/slides/CMakeLists.txt); the browser is Debian's
// headless Chromium, which scripts/install-deps.sh installs. Without it these tests fail and
// say so: a slides check that passes without a browser would prove nothing.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stb_image.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "texel_build_paths.hpp"  // this build tree's paths (cmake/build_paths.cmake)

namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 1280;  // a projector's 720p
constexpr int kHeight = 720;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c + 32 : c); });
  return text;
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t count = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++count;
  return count;
}

// The deck, read once; a missing deck fails with what to do about it.
const std::string& deck_html() {
  static const std::string html = [] {
    if (!fs::is_regular_file(TEXEL_SLIDE_DECK)) return std::string();
    return read_file(TEXEL_SLIDE_DECK);
  }();
  return html;
}

#define REQUIRE_DECK()                                                                                       \
  do {                                                                                                       \
    if (deck_html().empty()) {                                                                               \
      FAIL() << TEXEL_SLIDE_DECK << " is missing. " << (TEXEL_HAVE_PANDOC[0] == '1'                          \
                 ? "The fixture test slides.build_deck builds it (ctest -L slides runs it first)."           \
                 : "pandoc was not found when this build was configured: run scripts/install-deps.sh, "      \
                   "then configure again.");                                                                 \
    }                                                                                                        \
  } while (false)

// Chromium on PATH (Debian's package installs /usr/bin/chromium).
std::optional<fs::path> find_chromium() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    for (const char* name : {"chromium", "chromium-browser"}) {
      const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
  }
  return std::nullopt;
}

#define REQUIRE_CHROMIUM(variable)                                                                    \
  const std::optional<fs::path> variable = find_chromium();                                          \
  if (!variable) {                                                                                    \
    FAIL() << "chromium is not installed (not on PATH), so no deck can be opened. Install Debian's " \
              "package: run scripts/install-deps.sh (as root), or apt-get install chromium.";        \
  }

struct BrowserRun {
  bool finished = false;  // false: killed at the time limit
  int exit_code = -1;
  std::string log;        // stdout and stderr
};

// Runs chromium headless (no display, no GPU, no sandbox, which fails for root) with a profile
// and a home of its own in `scratch`, and `extra` flags; stops it after `limit`.
BrowserRun run_chromium(const fs::path& chromium, const fs::path& scratch, const std::vector<std::string>& extra,
                 const fs::path& stdout_file, std::chrono::seconds limit = std::chrono::seconds(40)) {
  fs::create_directories(scratch / "home");
  const fs::path log_file = scratch / "chromium.log";
  std::vector<std::string> args = {chromium.string(),
                                   "--headless",
                                   "--no-sandbox",
                                   "--disable-gpu",
                                   "--disable-dev-shm-usage",
                                   "--no-first-run",
                                   "--no-default-browser-check",
                                   "--disable-extensions",
                                   "--hide-scrollbars",
                                   "--user-data-dir=" + (scratch / "profile").string(),
                                   "--window-size=" + std::to_string(kWidth) + "," + std::to_string(kHeight),
                                   // run the deck's scripts and its slide transition to the end
                                   "--virtual-time-budget=3000"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);

  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);  // chromium's own helper processes join this group: one kill stops them all
    const int out = ::open(stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0) ::_exit(126);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::setenv("HOME", (scratch / "home").c_str(), 1);
    ::setenv("XDG_CONFIG_HOME", (scratch / "home" / ".config").c_str(), 1);
    ::setenv("XDG_CACHE_HOME", (scratch / "home" / ".cache").c_str(), 1);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  BrowserRun run;
  if (pid < 0) return run;
  ::setpgid(pid, pid);
  const auto deadline = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (true) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      run.finished = true;
      run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      break;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(-pid, SIGKILL);  // helpers that outlived the browser, if any
  run.log = read_file(log_file);
  return run;
}

std::string describe(const BrowserRun& run) {
  std::string text = run.finished ? "chromium exited with " + std::to_string(run.exit_code)
                                  : std::string("chromium did not finish in time and was killed");
  const std::string& log = run.log;
  return text + "; the end of its log:\n" + log.substr(log.size() > 3000 ? log.size() - 3000 : 0);
}

struct Pixels {
  int width = 0;
  int height = 0;
  std::vector<std::array<int, 3>> rgb;
};

std::optional<Pixels> load_png(const fs::path& path) {
  int width = 0, height = 0, channels = 0;
  std::unique_ptr<unsigned char, void (*)(void*)> data(stbi_load(path.c_str(), &width, &height, &channels, 3),
                                                        stbi_image_free);
  if (!data) return std::nullopt;
  Pixels pixels{width, height, {}};
  pixels.rgb.resize(static_cast<std::size_t>(width) * height);
  for (std::size_t i = 0; i < pixels.rgb.size(); ++i) {
    for (int c = 0; c < 3; ++c) pixels.rgb[i][c] = data.get()[3 * i + c];
  }
  return pixels;
}

int distance(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

// The 1-based number of the first slide (<section>) that holds an image.
int first_slide_with_a_figure(const std::string& html) {
  const std::size_t image = html.find("<img");
  if (image == std::string::npos) return 0;
  return static_cast<int>(count_of(html.substr(0, image), "<section"));
}

class SlideDeckInChromium : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    scratch_ = fs::path(TEXEL_SLIDES_SCRATCH) / info->name();
    fs::remove_all(scratch_);
    fs::create_directories(scratch_);
  }
  fs::path scratch_;
};

}  // namespace

// Every figure the Markdown shows is an <img> whose pixels are inside the file (a data: URI),
// so a deck copied to a lecture-hall PC has all of its figures.
TEST(SlideDeck, EmbedsEveryFigureOfTheMarkdown) {
  REQUIRE_DECK();
  const std::string html = deck_html();
  const std::size_t figures_in_markdown = count_of(read_file(TEXEL_SLIDE_SOURCE), "![");
  ASSERT_GT(figures_in_markdown, 0u) << TEXEL_SLIDE_SOURCE << " shows no figure; the test needs a deck that does";
  EXPECT_EQ(count_of(html, "<img"), figures_in_markdown) << "every ![](...) of the deck should be one <img>";
  std::size_t at = 0, index = 0;
  while ((at = html.find("<img", at)) != std::string::npos) {
    const std::size_t end = html.find('>', at);
    const std::string tag = html.substr(at, std::min<std::size_t>(end - at, 80));
    EXPECT_NE(tag.find(" src=\"data:image/"), std::string::npos)
        << "image " << index << " of the deck is not embedded: " << tag << "...";
    at = end;
    ++index;
  }
}

// Nothing in the deck loads from elsewhere: no remote or relative script, style sheet, image or
// font (a comment's URL is not a fetch, so only what the browser would load is looked at).
TEST(SlideDeck, LoadsNothingFromOutsideTheFile) {
  REQUIRE_DECK();
  const std::string html = lower(deck_html());
  std::vector<std::string> fetches;
  // src= and srcset= of any tag, href= of <link>, url(...) and @import in styles.
  for (const char* attribute : {" src=", " srcset=", " poster=", " data="}) {
    for (std::size_t at = html.find(attribute); at != std::string::npos; at = html.find(attribute, at + 1)) {
      std::size_t value = at + std::string(attribute).size();
      while (value < html.size() && (html[value] == '"' || html[value] == '\'' || html[value] == ' ')) ++value;
      if (html.compare(value, 5, "data:") != 0) fetches.push_back(html.substr(at, 60));
    }
  }
  for (std::size_t at = html.find("<link"); at != std::string::npos; at = html.find("<link", at + 1)) {
    const std::string tag = html.substr(at, html.find('>', at) - at);
    if (tag.find("href=") != std::string::npos) fetches.push_back(tag.substr(0, 80));
  }
  for (std::size_t at = html.find("url("); at != std::string::npos; at = html.find("url(", at + 1)) {
    std::size_t value = at + 4;
    while (value < html.size() && (html[value] == '"' || html[value] == '\'' || html[value] == ' ')) ++value;
    if (html.compare(value, 5, "data:") != 0) fetches.push_back(html.substr(at, 60));
  }
  if (html.find("@import") != std::string::npos) fetches.push_back("@import");
  EXPECT_TRUE(fetches.empty()) << fetches.size() << " resource(s) outside the deck, the first: " << fetches.front();
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
}

// The deck's first slide with a figure, as headless Chromium draws it at 1280 x 720: not blank
// (neither one color nor all white, and two clearly different colors over a good part of it),
// and the figure is drawn: the same slide with its images left out differs over a good part.
TEST_F(SlideDeckInChromium, DrawsTheFirstFigureSlideOfTheDeck) {
  REQUIRE_DECK();
  REQUIRE_CHROMIUM(chromium);
  const int slide = first_slide_with_a_figure(deck_html());
  ASSERT_GT(slide, 0) << "no slide of " << TEXEL_SLIDE_DECK << " holds an image";
  // dzslides opens the slide that the URL's fragment names.
  const std::string url = "file://" + fs::absolute(TEXEL_SLIDE_DECK).string() + "#" + std::to_string(slide);

  const fs::path with_figure = scratch_ / "slide.png";
  const BrowserRun run = run_chromium(*chromium, scratch_, {"--screenshot=" + with_figure.string(), url}, scratch_ / "out.txt");
  ASSERT_TRUE(run.finished && run.exit_code == 0 && fs::is_regular_file(with_figure)) << describe(run);
  const std::optional<Pixels> shot = load_png(with_figure);
  ASSERT_TRUE(shot) << with_figure << " is not a PNG: " << stbi_failure_reason();
  ASSERT_EQ(shot->width, kWidth);
  ASSERT_EQ(shot->height, kHeight);

  // Colors to 4 bits per channel; the share of the most common and how many pixels are white.
  const double pixels = static_cast<double>(shot->rgb.size());
  std::map<int, std::size_t> histogram;
  std::size_t white = 0;
  for (const auto& p : shot->rgb) {
    ++histogram[(p[0] >> 4) << 8 | (p[1] >> 4) << 4 | (p[2] >> 4)];
    if (p[0] > 240 && p[1] > 240 && p[2] > 240) ++white;
  }
  std::vector<std::pair<std::size_t, int>> by_count;
  for (const auto& [color, count] : histogram) by_count.emplace_back(count, color);
  std::sort(by_count.rbegin(), by_count.rend());
  const auto unpack = [](int color) {
    return std::array<int, 3>{(color >> 8 & 15) * 16 + 8, (color >> 4 & 15) * 16 + 8, (color & 15) * 16 + 8};
  };
  EXPECT_LT(white / pixels, 0.9) << "the screenshot (" << with_figure << ") is nearly all white";
  EXPECT_LT(by_count.front().first / pixels, 0.8) << "the screenshot (" << with_figure << ") is nearly one color";
  // A second color, at least 5 % of the picture, clearly unlike the most common one.
  bool second_color = false;
  for (const auto& [count, color] : by_count) {
    if (count / pixels < 0.05) break;
    if (distance(unpack(color), unpack(by_count.front().second)) >= 150) second_color = true;
  }
  EXPECT_TRUE(second_color) << "no second color covers 5 % of the screenshot (" << with_figure << ")";

  // The same slide without its images: the figure is what differs.
  const fs::path without_html = scratch_ / "without_figures.html";
  {
    std::string html = deck_html();
    for (std::size_t at = html.find("<img src="); at != std::string::npos; at = html.find("<img src=", at)) {
      html.replace(at, 9, "<img data-left-out=");
    }
    std::ofstream(without_html, std::ios::binary) << html;
  }
  const fs::path without_figure = scratch_ / "slide_without_figures.png";
  const BrowserRun bare = run_chromium(*chromium, scratch_,
                                {"--screenshot=" + without_figure.string(), "file://" + without_html.string() + "#" +
                                                                              std::to_string(slide)},
                                scratch_ / "out.txt");
  ASSERT_TRUE(bare.finished && bare.exit_code == 0 && fs::is_regular_file(without_figure)) << describe(bare);
  const std::optional<Pixels> bare_shot = load_png(without_figure);
  ASSERT_TRUE(bare_shot && bare_shot->rgb.size() == shot->rgb.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < shot->rgb.size(); ++i) {
    if (distance(shot->rgb[i], bare_shot->rgb[i]) > 48) ++differ;
  }
  std::printf("slides screenshot | slide %d | most common color %.1f %% | white %.1f %% | changed by the figure %.1f %%\n",
              slide, 100.0 * by_count.front().first / pixels, 100.0 * white / pixels, 100.0 * differ / pixels);
  EXPECT_GT(differ / pixels, 0.05) << "slide " << slide << " looks the same with and without its figure ("
                                   << with_figure << ", " << without_figure << "): the figure is not drawn";
}

// Every slide's content fits its slide: the deck's fitting script (slides/deck-fit.html) ran,
// and left no slide whose bottom is cut off.
TEST_F(SlideDeckInChromium, FitsTheContentOfEverySlide) {
  REQUIRE_DECK();
  REQUIRE_CHROMIUM(chromium);
  const fs::path dom = scratch_ / "dom.html";
  const BrowserRun run = run_chromium(*chromium, scratch_, {"--dump-dom", "file://" + fs::absolute(TEXEL_SLIDE_DECK).string()}, dom);
  ASSERT_TRUE(run.finished && run.exit_code == 0) << describe(run);
  const std::string text = read_file(dom);
  const std::size_t body = text.find("<body");
  ASSERT_NE(body, std::string::npos) << "chromium printed no page (" << dom << ")";
  const std::string tag = text.substr(body, text.find('>', body) - body);
  EXPECT_NE(tag.find("data-slides-shrunk="), std::string::npos)
      << "the fitting script did not run: " << tag;
  EXPECT_NE(tag.find("data-slides-cut=\"0\""), std::string::npos)
      << "a slide does not fit even at half size: " << tag;
}
