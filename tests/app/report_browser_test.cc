// The report of `ninatune run` opened in a real browser: headless Chromium (Debian's
// `chromium`) loads DIR/report/index.html from disk, takes a screenshot and dumps the DOM.
// The test fails when an <img> of the page is missing on disk, is not a PNG, does not load in
// the browser (checked by a copy of the page with a small load-time script that lists every
// image whose naturalWidth is 0), or when the page shows an error (Chromium's error page, a
// Python traceback). Skipped, with the reason, where /usr/bin/chromium is absent.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_runner.h"
#include "tests/file_text.h"

namespace ninatune {
namespace {

namespace fs = std::filesystem;
using testing::FreshDirectory;
using testing::SourcePath;

constexpr const char* kChromium = "/usr/bin/chromium";

using ninatune::testing::ReadAll;

void WriteTrimmedLog(const std::string& from, const fs::path& to, int rows) {
  std::ifstream in(from);
  std::ofstream out(to);
  std::string line;
  int data = -1;  // the header line
  while (std::getline(in, line) && data < rows) {
    out << line << "\n";
    if (line.empty() || line[0] != '#') ++data;
  }
}

// Runs a shell command, returning its exit code and combined output.
testing::CliResult Shell(const std::string& command) {
  testing::CliResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe) != nullptr) result.output += buffer;
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string ChromiumCommand(const fs::path& profile, const std::string& action,
                            const fs::path& page, const std::string& window = "1200,3000") {
  return std::string("timeout 120 ") + kChromium +
         " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
         " --disable-background-networking --disable-component-update --disable-sync"
         " --disable-default-apps --disable-extensions --mute-audio"
         " --user-data-dir=" +
         profile.string() + " --window-size=" + window + " --virtual-time-budget=10000 " + action +
         " file://" + page.string();
}

TEST(ReportBrowserTest, ReportRendersInHeadlessChromiumWithEveryImage) {
  if (!fs::exists(kChromium)) {
    GTEST_SKIP() << kChromium << " is not installed (apt-get install --no-install-recommends "
                 << "chromium); the browser check of the report is skipped";
  }
  const fs::path dir = FreshDirectory("report_browser");
  WriteTrimmedLog(SourcePath("configs/examples/rig_2kg_estimation.csv"), dir / "estimation.csv",
                  4000);
  WriteTrimmedLog(SourcePath("configs/examples/rig_2kg_validation.csv"), dir / "validation.csv",
                  3000);
  std::ofstream(dir / "pipeline.yaml")
      << "pipeline:\n  identify: {model: rig, logs: [estimation.csv], validate: [validation.csv]}\n"
      << "  tune: {problem: " << SourcePath("configs/pipeline/rig_tune_quick.yaml")
      << ", max_evals: 4}\n  export: {formats: [yaml, json, c-header, ros2]}\n";
  const fs::path out = dir / "out";
  const testing::CliResult run = testing::RunNinatune("run " + (dir / "pipeline.yaml").string() +
                                                      " --out " + out.string() + " --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const fs::path report = out / "report";
  const std::string page = ReadAll(report / "index.html");

  // Every <img> of the page exists beside it and is a PNG.
  const std::regex image(R"re(<img src="([^"]+)")re");
  std::vector<std::string> images;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), image);
       it != std::sregex_iterator(); ++it) {
    images.push_back((*it)[1]);
  }
  ASSERT_GE(images.size(), 5u);
  for (const std::string& name : images) {
    ASSERT_TRUE(fs::is_regular_file(report / name)) << "missing image " << name;
    EXPECT_EQ(ReadAll(report / name).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
  }

  // The screenshot.
  const fs::path shot = dir / "shot.png";
  const testing::CliResult screenshot =
      Shell("cd " + dir.string() + " && " +
            ChromiumCommand(dir / "profile_shot", "--screenshot=" + shot.string(),
                            report / "index.html"));
  ASSERT_EQ(screenshot.exit_code, 0) << screenshot.output;
  ASSERT_TRUE(fs::is_regular_file(shot)) << screenshot.output;
  EXPECT_GT(fs::file_size(shot), 20000u) << "a near-empty screenshot";

  // The rendered DOM of a copy of the page (beside the same images) whose script records
  // which images the browser could not load.
  const fs::path checked = report / "browser_check.html";
  std::string probe = page;
  const std::string script =
      "<script>window.addEventListener('load',function(){var bad=[];"
      "for(var i=0;i<document.images.length;i++){var m=document.images[i];"
      "if(!m.complete||m.naturalWidth===0)bad.push(m.getAttribute('src'));}"
      "var d=document.createElement('div');d.id='ninatune-image-check';"
      "d.textContent=bad.length?'IMAGES-MISSING: '+bad.join(' '):"
      "'IMAGES-LOADED: '+document.images.length;document.body.appendChild(d);});</script>";
  probe.insert(probe.rfind("</body>"), script);
  std::ofstream(checked) << probe;
  const testing::CliResult dom = Shell(ChromiumCommand(dir / "profile_dom", "--dump-dom", checked));
  fs::remove(checked);
  ASSERT_EQ(dom.exit_code, 0) << dom.output;
  EXPECT_NE(dom.output.find("<div id=\"ninatune-image-check\">IMAGES-LOADED: " +
                            std::to_string(images.size()) + "</div>"),
            std::string::npos)
      << dom.output.substr(dom.output.find("ninatune-image-check") == std::string::npos
                               ? 0
                               : dom.output.find("ninatune-image-check"),
                           2000);
  EXPECT_EQ(dom.output.find("<div id=\"ninatune-image-check\">IMAGES-MISSING"), std::string::npos);
  EXPECT_NE(dom.output.find("ninatune run report"), std::string::npos);
  for (const char* error : {"ERR_FILE_NOT_FOUND", "ERR_ACCESS_DENIED", "neterror", "Traceback"}) {
    EXPECT_EQ(dom.output.find(error), std::string::npos) << error;
  }

  // The first screen (a 1200 x 900 window) answers the user's question: the verdict, the
  // deployable gains, the rate they were verified at and the largest safe period, the tracking
  // error against the paper's 0.25 deg and the peak torque, with what to do next; the browser
  // reports which of these elements lie entirely inside the window, and their text.
  const fs::path first = report / "first_screen_check.html";
  std::string first_probe = page;
  first_probe.insert(
      first_probe.rfind("</body>"),
      "<script>window.addEventListener('load',function(){var ids=['verdict','deploy-gains',"
      "'rate','tracking','torque','answer'];var out=[];for(var i=0;i<ids.length;i++){"
      "var e=document.getElementById(ids[i]);out.push(ids[i]+'='+(e&&e.getBoundingClientRect()"
      ".bottom<=window.innerHeight?'in':'out'));}var d=document.createElement('pre');"
      "d.id='ninatune-first-screen';d.textContent='FIRST-SCREEN '+out.join(' ');"
      "document.body.appendChild(d);});</script>");
  std::ofstream(first) << first_probe;
  const testing::CliResult fit =
      Shell(ChromiumCommand(dir / "profile_first", "--dump-dom", first, "1200,900"));
  fs::remove(first);
  ASSERT_EQ(fit.exit_code, 0) << fit.output;
  EXPECT_NE(fit.output.find("FIRST-SCREEN verdict=in deploy-gains=in rate=in tracking=in torque=in "
                            "answer=in"),
            std::string::npos)
      << fit.output.substr(fit.output.find("FIRST-SCREEN") == std::string::npos
                               ? 0
                               : fit.output.find("FIRST-SCREEN"),
                           300);
  // What the first screen says is what the run's files say.
  const std::regex verdict(
      R"re(<p id="verdict" class="verdict good">Deploy: YES\. Theorem 2 holds)re");
  EXPECT_TRUE(std::regex_search(page, verdict)) << page.substr(0, 3000);
  const std::string verification = ReadAll(out / "verify" / "verification.json");
  std::smatch safe;
  ASSERT_TRUE(std::regex_search(verification, safe,
                                std::regex(R"re("max_safe_sample_time":([0-9.e+-]+))re")))
      << verification;
  const std::size_t rate = page.find("<p id=\"rate\">");
  ASSERT_NE(rate, std::string::npos);
  const std::string rate_text = page.substr(rate, page.find("</p>", rate) - rate);
  EXPECT_NE(
      rate_text.find("T_c = 0.001 s (1000 Hz), the sample_time of the gains file; verified as a "
                     "digital controller at T_c = 0.001 s"),
      std::string::npos)
      << rate_text;
  EXPECT_NE(rate_text.find(fmt::format("Largest safe period: {:.5g} s", std::stod(safe[1].str()))),
            std::string::npos)
      << rate_text << "\n"
      << safe[1];
  const std::size_t tracking = page.find("<table id=\"tracking\">");
  ASSERT_NE(tracking, std::string::npos);
  const std::string tracking_table =
      page.substr(tracking, page.find("</table>", tracking) - tracking);
  EXPECT_NE(tracking_table.find("paper Section 7: 0.25 deg"), std::string::npos) << tracking_table;
  EXPECT_NE(tracking_table.find("sampled T_c = 0.001 s"), std::string::npos) << tracking_table;
  EXPECT_NE(page.find("What to do next"), std::string::npos);
  // The identification section shows the plant file's channel delays and sensor offsets.
  EXPECT_NE(page.find("<table id=\"channel-delays\">"), std::string::npos);
  EXPECT_NE(page.find("<table id=\"sensor-offsets\">"), std::string::npos);
  // And a screenshot of just that first screen.
  const fs::path first_shot = dir / "first_screen.png";
  const testing::CliResult shot_first =
      Shell("cd " + dir.string() + " && " +
            ChromiumCommand(dir / "profile_first_shot", "--screenshot=" + first_shot.string(),
                            report / "index.html", "1200,900"));
  ASSERT_EQ(shot_first.exit_code, 0) << shot_first.output;
  EXPECT_GT(fs::file_size(first_shot), 20000u) << "a near-empty first screen";
}

}  // namespace
}  // namespace ninatune
