// report.html opened in headless Chromium (Debian's `chromium`, installed by scripts/setup.sh):
// the page renders (a non-blank screenshot), its text names the suite and the false-positive
// count, and its inline sort script ran (?sort= in the address sorts a table on load). The run
// and comparison folders are made from hand-made view records through the real report writers.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>

#include "doorsim/reports/compare_writer.h"
#include "file_bytes.h"
#include "hand_made_run.h"

namespace doorsim::reports {
namespace {
namespace fs = std::filesystem;

struct Output {
  int status = -1;
  std::string out;
};

Output shell(const std::string& cmd) {
  Output r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  r.status = pclose(pipe);
  return r;
}

// The flags of DESIGN's headless-Chromium note: no sandbox (root), no GPU, nothing from the network.
std::string chromium(const fs::path& profile) {
  return "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-background-networking "
         "--disable-component-update --disable-sync --no-first-run --user-data-dir=" + profile.string() + " ";
}

class ReportInChromium : public ::testing::Test {
 protected:
  void SetUp() override {
    if (shell("command -v chromium >/dev/null 2>&1; echo $?").out.rfind("0", 0) != 0) {
      FAIL() << "chromium is not installed: scripts/setup.sh installs it (apt-get install chromium)";
    }
    dir_ = fs::temp_directory_path() / "doorsim_report_browser";
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "profile");
  }
  // DOORSIM_KEEP_BROWSER_TEST=1 keeps the pages and screenshots to look at.
  void TearDown() override {
    if (!std::getenv("DOORSIM_KEEP_BROWSER_TEST")) fs::remove_all(dir_);
  }

  // A screenshot's grey-level standard deviation (0 for a blank page).
  double screenshot_spread(const std::string& url, const fs::path& png) {
    const Output o = shell(chromium(dir_ / "profile") + "--screenshot=" + png.string() + " --window-size=1280,2000 '" + url +
                           "' 2>&1");
    EXPECT_TRUE(fs::exists(png)) << o.out;
    const cv::Mat img = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
    if (img.empty()) return 0;
    EXPECT_EQ(img.cols, 1280);
    cv::Scalar mean, stddev;
    cv::meanStdDev(img, mean, stddev);
    return stddev[0];
  }
  std::string dom(const std::string& url) { return shell(chromium(dir_ / "profile") + "--dump-dom '" + url + "' 2>/dev/null").out; }

  fs::path dir_;
};

TEST_F(ReportInChromium, RunReportRendersWithSuiteNameFalsePositivesAndSortedTables) {
  const auto suite = testing::hand_made_suite("browser_suite");
  // Door views 0, 1 and wall view 11 with a false positive; sweep view 6 misses its handle.
  testing::write_hand_made_run(dir_ / "run", suite, testing::hand_made_views({0, 1, 11}, {6}));
  const fs::path html = fs::absolute(dir_ / "run" / "report.html");
  ASSERT_TRUE(fs::exists(html));
  const std::string page = testing::file_bytes(html);
  EXPECT_EQ(page.find("http://"), std::string::npos);  // self-contained: nothing from the network
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_NE(page.find("data:image/png;base64,"), std::string::npos);

  const double spread = screenshot_spread("file://" + html.string(), dir_ / "run.png");
  EXPECT_GT(spread, 8.0) << "the screenshot looks blank";

  // Sorted by the FP-views column (3), descending, by the page's own script.
  const std::string d = dom("file://" + html.string() + "?sort=scenarios:3:desc");
  EXPECT_NE(d.find("browser_suite"), std::string::npos);
  EXPECT_NE(d.find("<b id=\"fp-views\">3</b>"), std::string::npos) << d.substr(0, 2000);
  // The sweep's heat maps and the gallery's cards (3 false positives, 1 miss).
  EXPECT_NE(d.find("heatmap_sweep_recall.png"), std::string::npos);
  std::size_t cards = 0;
  for (std::size_t at = 0; (at = d.find("class=\"card\"", at)) != std::string::npos; ++at) ++cards;
  EXPECT_EQ(cards, 4u);
  EXPECT_NE(d.find("doorsim detect --scene oak_door"), std::string::npos);
  // The wall scenario has no handle: "–" for recall, grasp error and side.
  const std::regex wall_row(R"(<tr><td>wall</td>.*?</tr>)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(d, m, wall_row));
  const std::string row = m.str();
  int dashes = 0;
  for (std::size_t at = 0; (at = row.find("<td>–</td>", at)) != std::string::npos; ++at) ++dashes;
  EXPECT_EQ(dashes, 5) << row;  // recall, its lower bound, grasp median and p95, side
  // Rows in the order the script gave them: door (2 FP views), wall (1), sweep (0).
  const auto door = d.find("<tr><td>door</td>"), wall = d.find("<tr><td>wall</td>"), sweep = d.find("<tr><td>sweep</td>");
  ASSERT_NE(door, std::string::npos);
  EXPECT_LT(door, wall);
  EXPECT_LT(wall, sweep);
  EXPECT_NE(d.find("data-dir=\"desc\""), std::string::npos);  // the sorted column marked
  // Unsorted, the suite's own order: door, sweep, wall.
  const std::string plain = dom("file://" + html.string());
  EXPECT_LT(plain.find("<tr><td>sweep</td>"), plain.find("<tr><td>wall</td>"));
}

TEST_F(ReportInChromium, CompareReportRenders) {
  const auto suite = testing::hand_made_suite("browser_suite");
  testing::write_hand_made_run(dir_ / "base", suite, testing::hand_made_views({1}, {}), {40, 160, 40});
  testing::write_hand_made_run(dir_ / "new", suite, testing::hand_made_views({0, 1}, {6}));
  const RunFolder base = load_run_folder(dir_ / "base"), now = load_run_folder(dir_ / "new");
  write_comparison(compare_runs(base, now, {}), base, now, dir_ / "cmp");
  const fs::path html = fs::absolute(dir_ / "cmp" / "report.html");
  EXPECT_GT(screenshot_spread("file://" + html.string(), dir_ / "cmp.png"), 8.0);
  const std::string d = dom("file://" + html.string());
  EXPECT_NE(d.find("browser_suite"), std::string::npos);
  EXPECT_NE(d.find("<b id=\"gained-fp\">1</b>"), std::string::npos);
  EXPECT_NE(d.find("<b id=\"worse-views\">2</b>"), std::string::npos);
}

}  // namespace
}  // namespace doorsim::reports
