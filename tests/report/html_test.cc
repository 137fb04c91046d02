#include "obspace/report/html.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "obspace/report/plots.h"
#include "obspace/report/report.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

size_t Count(const std::string& haystack, const std::string& needle) {
  size_t n = 0;
  for (size_t i = haystack.find(needle); i != std::string::npos; i = haystack.find(needle, i + 1)) {
    ++n;
  }
  return n;
}

const std::vector<std::string> kTasks = {"hopper", "walker2d"};
const std::vector<std::string> kSpaces = {"base", "base+contacts", "full<state>"};

std::vector<RunCurve> SyntheticRuns() {
  std::vector<RunCurve> runs;
  for (size_t t = 0; t < kTasks.size(); ++t) {
    for (size_t s = 0; s < kSpaces.size(); ++s) {
      for (uint64_t seed = 0; seed < 3; ++seed) {
        RunCurve r{kTasks[t], kSpaces[s], seed, {}};
        for (int i = 0; i <= 10; ++i) {
          const double level = 100.0 * static_cast<double>(s + 1) * static_cast<double>(t + 1);
          r.points.push_back(
              {i * 10000, level * (1.0 - std::exp(-i / 3.0)) + 7.0 * static_cast<double>(seed)});
        }
        runs.push_back(std::move(r));
      }
    }
  }
  return runs;
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "obspace-report-test-XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // Writes the synthetic report into dir_/sub; skips without gnuplot.
  std::string Write(const std::string& sub = "out") {
    ReportOptions opt;
    opt.title = "obspace <report> & \"friends\"";
    opt.bootstrap_samples = 300;
    opt.seed = 11;
    return WriteReport(SyntheticRuns(), dir_ + "/" + sub, opt);
  }
  std::string dir_;
};

TEST(HtmlEscapeTest, EscapesMarkupCharacters) {
  EXPECT_EQ(HtmlEscape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(HtmlEscape("plain"), "plain");
}

TEST(Base64Test, Rfc4648Vectors) {
  EXPECT_EQ(Base64Encode(""), "");
  EXPECT_EQ(Base64Encode("f"), "Zg==");
  EXPECT_EQ(Base64Encode("fo"), "Zm8=");
  EXPECT_EQ(Base64Encode("foo"), "Zm9v");
  EXPECT_EQ(Base64Encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64Encode(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(InlineSvgTest, StripsPrologNamespacesTitlesAndPrefixesIds) {
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" "
      "\"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\">\n"
      "<svg width=\"10\"\n xmlns=\"http://www.w3.org/2000/svg\"\n"
      " xmlns:xlink=\"http://www.w3.org/1999/xlink\">\n<title>Gnuplot</title>"
      "<defs><path id='gpPt0' d='M0,0'/></defs><use xlink:href='#gpPt0'/>"
      "<g clip-path=\"url(#clip1)\"><text>id='x' &lt;b></text></g></svg>\ntrailing";
  const std::string out = InlineSvg(svg, "t3_");
  EXPECT_EQ(out.rfind("<svg width=\"10\"", 0), 0u) << out;
  EXPECT_EQ(out.find("http"), std::string::npos) << out;
  EXPECT_EQ(out.find("<title>"), std::string::npos);
  EXPECT_NE(out.find("id='t3_gpPt0'"), std::string::npos);
  EXPECT_NE(out.find("xlink:href='#t3_gpPt0'"), std::string::npos);
  EXPECT_NE(out.find("url(#t3_clip1)"), std::string::npos);
  EXPECT_NE(out.find("<text>id='x' &lt;b></text>"), std::string::npos);  // text untouched
  EXPECT_TRUE(out.ends_with("</svg>"));
  EXPECT_THROW(InlineSvg("<html></html>", "x"), std::invalid_argument);
}

TEST(RenderTest, CsvHasOneColumnCountAndQuotes) {
  CellStats c;
  c.task = "hop,per";
  c.space = "a\"b";
  c.n_seeds = 3;
  SpaceAggregate a;
  a.space = "a\"b";
  a.n_tasks = 1;
  a.n_runs = 3;
  const std::string csv = RenderCsv({c}, {a});
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(Count(line, ","), 16u);  // 17 columns
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("cell,\"hop,per\",\"a\"\"b\",1,3,", 0), 0u) << line;
  EXPECT_EQ(Count(line, ","), 17u);  // one comma is inside the quoted task
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("aggregate,,\"a\"\"b\",1,3,", 0), 0u) << line;
  EXPECT_EQ(Count(line, ","), 16u);
}

TEST(RenderTest, MarkdownEscapesPipes) {
  CellStats c;
  c.task = "t";
  c.space = "a|b";
  const std::string md = RenderMarkdown("T", {c}, {});
  EXPECT_NE(md.find("| a\\|b |"), std::string::npos) << md;
}

// Three seeds or fewer cannot carry a 95% interval: the cell says it shows
// the seeds' range, one seed shows no interval, four and more as before.
TEST(RenderTest, FewSeedsSayWhatTheirIntervalIs) {
  std::vector<CellStats> cells;
  for (int n : {1, 3, 4}) {
    CellStats c;
    c.task = "t";
    c.space = "s" + std::to_string(n);
    c.n_seeds = n;
    c.final_mean = c.final_iqm = c.auc_mean = {5.0, 1.0, 9.0};
    cells.push_back(c);
  }
  const std::string md = RenderMarkdown("T", cells, {});
  EXPECT_NE(md.find("| s1 | 1 | 5.00 (1 seed) | 5.00 (1 seed) | 5.00 (1 seed) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| s3 | 3 | 5.00 [1.00, 9.00] (range) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| s4 | 4 | 5.00 [1.00, 9.00] | 5.00 [1.00, 9.00] | 5.00 [1.00, 9.00] |"), std::string::npos) << md;
  EXPECT_NE(md.find("not a 95% interval"), std::string::npos);
}

// A search's answer opens the page; one task has no aggregate across tasks,
// two have; a long space name carries the key its figure's legend uses.
TEST(RenderTest, AnswerFirstAndNoOneTaskAggregate) {
  HtmlPage page;
  page.title = "T";
  const std::string long_space(60, 'x');
  page.all_spaces = {"a", long_space};
  for (const std::string& space : page.all_spaces) {
    CellStats c;
    c.task = "t";
    c.space = space;
    c.n_seeds = 1;
    page.cells.push_back(c);
    SpaceAggregate a;
    a.space = space;
    page.aggregates.push_back(a);
  }
  page.answers = {"search:s on t, seed 0: the selected space is a"};
  std::string html = RenderHtml(page);
  const size_t answer = html.find("<h2>The answer</h2>");
  ASSERT_NE(answer, std::string::npos);
  EXPECT_LT(answer, html.find("<table"));
  EXPECT_NE(html.find("the selected space is a"), std::string::npos);
  EXPECT_EQ(html.find("Aggregate across tasks"), std::string::npos);
  page.cells[1].task = "u";
  html = RenderHtml(page);
  EXPECT_NE(html.find("Aggregate across tasks"), std::string::npos);
  EXPECT_NE(html.find("</span>S2: " + long_space), std::string::npos);
  page.answers.clear();
  EXPECT_EQ(RenderHtml(page).find("The answer"), std::string::npos);
}

// The glossary names what the spaces are made of: a preset's channels, each
// channel's meaning and whether hardware measures it, sensor channels once;
// labels that are no space text (a search's) are left out.
TEST_F(ReportTest, GlossaryOfThePresetsAndChannels) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  std::vector<RunCurve> runs;
  for (const std::string space : {"rs", "sensor:imu_gyro,z", "search:metric_half", "oai"}) {
    RunCurve r{"hopper", space, 0, {}};
    for (int i = 0; i <= 4; ++i) r.points.push_back({i * 1000, 10.0 * i});
    runs.push_back(r);
  }
  ReportOptions opt;
  opt.bootstrap_samples = 50;
  const std::string html = ReadAll(WriteReport(runs, dir_ + "/g", opt));
  const size_t at = html.find("<h2>Glossary</h2>");
  ASSERT_NE(at, std::string::npos);
  const std::string g = html.substr(at, html.find("</section>", at) - at);
  EXPECT_NE(g.find("<code>rs</code></dt><dd>preset: q_jt, q_jt_dot, theta, theta_dot, c1_ddot</dd>"), std::string::npos) << g;
  EXPECT_NE(g.find("<code>c1_ddot</code></dt><dd>C_1 ddot:"), std::string::npos) << g;
  EXPECT_NE(g.find("<code>z</code></dt><dd>z: root height (needs state estimation)"), std::string::npos) << g;
  EXPECT_NE(g.find("<code>sensor:&lt;name&gt;</code>"), std::string::npos) << g;
  EXPECT_NE(g.find("<code>oai</code></dt><dd>OAI:"), std::string::npos) << g;  // a channel, not "preset: oai"
  EXPECT_EQ(g.find("preset: oai"), std::string::npos) << g;
  EXPECT_EQ(g.find("metric_half"), std::string::npos) << g;
}

TEST_F(ReportTest, RejectsBadInput) {
  ReportOptions opt;
  EXPECT_THROW(WriteReport({}, dir_, opt), std::invalid_argument);
  std::vector<RunCurve> runs = SyntheticRuns();
  runs.push_back(runs.front());
  EXPECT_THROW(WriteReport(runs, dir_, opt), std::invalid_argument);
  runs.pop_back();
  runs.front().points.clear();
  EXPECT_THROW(WriteReport(runs, dir_, opt), std::invalid_argument);
}

TEST_F(ReportTest, WritesEveryFigureAndTableSelfContained) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  const std::string html_path = Write();
  EXPECT_EQ(html_path, dir_ + "/out/report.html");
  for (const std::string& task : kTasks) {
    EXPECT_TRUE(fs::exists(dir_ + "/out/curves_" + task + ".png")) << task;
    EXPECT_TRUE(fs::exists(dir_ + "/out/curves_" + task + ".svg")) << task;
  }
  const std::string html = ReadAll(html_path);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(Count(html, "<svg"), kTasks.size());
  EXPECT_EQ(Count(html, "</svg>"), kTasks.size());
  EXPECT_EQ(Count(html, "<table"), kTasks.size() + 1);  // one per task + aggregate
  for (const std::string& task : kTasks) {
    EXPECT_NE(html.find("<h2>" + task + "</h2>"), std::string::npos) << task;
  }
  // Each space in each task table plus the aggregate table, escaped.
  EXPECT_EQ(Count(html, "full&lt;state&gt;</td>"), kTasks.size() + 1);
  EXPECT_EQ(html.find("full<state>"), std::string::npos);
  EXPECT_NE(html.find("<h1>obspace &lt;report&gt; &amp; &quot;friends&quot;</h1>"),
            std::string::npos);
  // Self-contained: no URL of any scheme but data:, no external resource.
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_EQ(Count(html, " src=\""), Count(html, " src=\"data:"));

  const std::string md = ReadAll(dir_ + "/out/table.md");
  for (const std::string& task : kTasks) EXPECT_NE(md.find("## " + task), std::string::npos);
  EXPECT_NE(md.find("## Aggregate across tasks"), std::string::npos);
  const std::string csv = ReadAll(dir_ + "/out/table.csv");
  EXPECT_EQ(Count(csv, "\ncell,"), kTasks.size() * kSpaces.size());
  EXPECT_EQ(Count(csv, "\naggregate,"), kSpaces.size());
}

TEST_F(ReportTest, PanelsTablesAndPicturesJoinTheReport) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  ReportOptions opt;
  opt.bootstrap_samples = 50;
  opt.panels = {{"(a) two spaces", {kSpaces[0], kSpaces[1]}}, {"none here", {"no-such-space"}}};
  opt.tables = {{"Table 3 <x>", "counts | per group", {"seed", "C_1"}, {{"all", "2"}, {"0", "x"}}}};
  // A picture made elsewhere: reuse one of the report's own SVGs.
  WriteReport(SyntheticRuns(), dir_ + "/first", ReportOptions{});
  const std::string svg = dir_ + "/first/curves_" + kTasks[0] + ".svg";
  opt.images = {{"Figure 3 heat", "caption & more", svg, ""}};
  const std::string html = ReadAll(WriteReport(SyntheticRuns(), dir_ + "/out", opt));
  // One panel figure per task (the panel with no matching space is skipped).
  for (const std::string& task : kTasks) {
    EXPECT_TRUE(fs::exists(dir_ + "/out/curves_" + task + "__a__two_spaces.png")) << task;
    EXPECT_FALSE(fs::exists(dir_ + "/out/curves_" + task + "_none_here.png")) << task;
  }
  EXPECT_EQ(Count(html, "<svg"), 2 * kTasks.size() + 1);
  EXPECT_NE(html.find("<h2>Table 3 &lt;x&gt;</h2>"), std::string::npos);
  EXPECT_NE(html.find("<td>x</td>"), std::string::npos);
  EXPECT_NE(html.find("<h2>Figure 3 heat</h2>"), std::string::npos);
  EXPECT_NE(html.find("caption &amp; more"), std::string::npos);
  const std::string md = ReadAll(dir_ + "/out/table.md");
  EXPECT_NE(md.find("## Table 3 &lt;x>"), std::string::npos);
  EXPECT_NE(md.find("counts \\| per group"), std::string::npos);
  EXPECT_NE(md.find("| all | 2 |"), std::string::npos);
  // A row that does not match its header is refused.
  opt.tables[0].rows.push_back({"only one"});
  EXPECT_THROW(WriteReport(SyntheticRuns(), dir_ + "/bad", opt), std::invalid_argument);
  // Tables alone (no runs) make a report; nothing at all does not.
  ReportOptions only;
  only.tables = {{"t", "", {"a"}, {{"1"}}}};
  EXPECT_NO_THROW(WriteReport({}, dir_ + "/only", only));
  EXPECT_THROW(WriteReport({}, dir_ + "/none", ReportOptions{}), std::invalid_argument);
}

TEST_F(ReportTest, SameSeedSameTables) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  Write("a");
  Write("b");
  EXPECT_EQ(ReadAll(dir_ + "/a/table.csv"), ReadAll(dir_ + "/b/table.csv"));
  EXPECT_EQ(ReadAll(dir_ + "/a/table.md"), ReadAll(dir_ + "/b/table.md"));
}

// Runs `cmd`, returns its standard output.
std::string Capture(const std::string& cmd) {
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return "";
  std::string out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  pclose(pipe);
  return out;
}

TEST_F(ReportTest, HeadlessChromiumRendersFiguresAndTables) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  std::string chromium = FindProgram("chromium");
  if (chromium.empty()) chromium = FindProgram("chromium-browser");
  if (chromium.empty()) GTEST_SKIP() << "chromium not installed (Debian package chromium)";
  const std::string html_path = Write();
  // Network off: a page that tried to load anything would still render, but
  // nothing here may reach out.
  const std::string cmd = "timeout 60 '" + chromium +
                          "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                          "--disable-background-networking --disable-component-update "
                          "--disable-sync --user-data-dir='" +
                          dir_ +
                          "/chromium-profile' "
                          "--dump-dom 'file://" +
                          html_path + "' 2>/dev/null";
  const std::string dom = Capture(cmd);
  ASSERT_NE(dom.find("</html>"), std::string::npos) << "no DOM from: " << cmd;
  EXPECT_EQ(Count(dom, "<svg"), kTasks.size());
  EXPECT_EQ(Count(dom, "<img"), 0u);
  EXPECT_EQ(Count(dom, "<table"), kTasks.size() + 1);
  EXPECT_EQ(Count(dom, "<figure>"), kTasks.size());
  // Parsed as SVG content, the gnuplot paths and legend texts survive.
  EXPECT_GE(Count(dom, "<path"), kTasks.size());
  EXPECT_NE(dom.find("full&lt;state&gt; (n=3)"), std::string::npos);
  EXPECT_EQ(dom.find("<script"), std::string::npos);
}

}  // namespace
}  // namespace obspace

namespace obspace {
namespace {

// A newcomer's page at 1400 px: seven spaces of 150-character sensor lists
// (split figures, long legends, a wide table, a clip) and nothing wider than
// the window, as headless Chromium lays it out.
TEST_F(ReportTest, NothingOverflowsAt1400Pixels) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  std::string chromium = FindProgram("chromium");
  if (chromium.empty()) chromium = FindProgram("chromium-browser");
  if (chromium.empty()) GTEST_SKIP() << "chromium not installed (Debian package chromium)";
  std::vector<RunCurve> runs;
  std::string sensors;
  for (int k = 0; k < 12; ++k) sensors += (k ? "," : "") + std::string("sensor:encoder_") + std::to_string(k);
  for (int s = 0; s < 7; ++s) {
    for (uint64_t seed = 0; seed < 2; ++seed) {
      RunCurve r{"crawler", sensors + ",extra_" + std::to_string(s), seed, {}};
      for (int i = 0; i <= 10; ++i) r.points.push_back({i * 10000, 10.0 * s * i + static_cast<double>(seed)});
      runs.push_back(std::move(r));
    }
  }
  ReportOptions opt;
  opt.bootstrap_samples = 100;
  opt.answers = {"search:search on crawler, seed 0: the selected space is " + sensors + ", score 12.5"};
  opt.tables = {{"decisions", "", {"step", "candidate space", "score (All)"}, {{"1", sensors + sensors, "1.0"}}}};
  opt.clips = {{"crawler", runs[0].space, "seed 0, return 10 in 5 steps", std::string(64, 'x'), "video/webm"}};
  const std::string html_path = WriteReport(runs, dir_ + "/wide", opt);
  std::string html = ReadAll(html_path);
  // Measured in the page itself: every element's right edge against the window.
  html += "<script>const w = window.innerWidth; const wide = [];"
          "for (const e of document.querySelectorAll('body *')) { const r = e.getBoundingClientRect();"
          " if (r.right > w + 1) wide.push(e.tagName + ':' + Math.round(r.right)); }"
          "document.body.setAttribute('data-wide', wide.length ? wide.slice(0, 5).join(' ') : 'none');</script>";
  const std::string probe = dir_ + "/wide/probe.html";
  std::ofstream(probe) << html;
  const std::string dom = Capture("timeout 60 '" + chromium +
                                  "' --headless --no-sandbox --disable-gpu --no-first-run --window-size=1400,900 "
                                  "--disable-background-networking --user-data-dir='" +
                                  dir_ + "/chromium-profile' --dump-dom 'file://" + probe + "' 2>/dev/null");
  ASSERT_NE(dom.find("data-wide="), std::string::npos) << "the page's script did not run";
  EXPECT_NE(dom.find("data-wide=\"none\""), std::string::npos) << dom.substr(dom.find("data-wide="), 200);
  EXPECT_EQ(Count(dom, "<figure>"), 2u);  // the 5 best, then the other 2 in a panel
}

}  // namespace
}  // namespace obspace
