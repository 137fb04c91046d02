#include "obspace/report/report.h"

#include <fmt/core.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "obspace/obs/channel.h"
#include "obspace/obs/space.h"
#include "obspace/report/html.h"
#include "obspace/report/plots.h"
#include "obspace/report/stats.h"
#include "obspace/util/files.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("report: cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteFile(const std::string& path, const std::string& text) { WriteFileAtomic(path, text); }

std::string RunName(const RunCurve& r) {
  return "(task '" + r.task + "', space '" + r.space + "', seed " + std::to_string(r.seed) + ")";
}

// Rejects input that would give a silently wrong report.
void Validate(const std::vector<RunCurve>& runs, const ReportOptions& opt) {
  if (runs.empty() && opt.tables.empty() && opt.images.empty()) {
    throw std::invalid_argument("WriteReport: no runs (and no tables or pictures)");
  }
  if (opt.bootstrap_samples < 1) {
    throw std::invalid_argument("WriteReport: bootstrap_samples must be >= 1, got " +
                                std::to_string(opt.bootstrap_samples));
  }
  std::set<std::tuple<std::string, std::string, uint64_t>> seen;
  std::map<std::string, std::string> file_to_task;
  for (const RunCurve& r : runs) {
    if (r.task.empty() || r.space.empty()) {
      throw std::invalid_argument("WriteReport: empty task or space name in run " + RunName(r));
    }
    if (r.points.empty())
      throw std::invalid_argument("WriteReport: run " + RunName(r) + " has no points");
    if (!seen.emplace(r.task, r.space, r.seed).second) {
      throw std::invalid_argument("WriteReport: duplicate run " + RunName(r));
    }
    // Two tasks must not share a figure file.
    const auto [it, inserted] = file_to_task.try_emplace(SanitizeFileName(r.task), r.task);
    if (!inserted && it->second != r.task) {
      throw std::invalid_argument("WriteReport: tasks '" + it->second + "' and '" + r.task +
                                  "' map to the same file name curves_" + it->first);
    }
  }
}

// The presets and channels that the report's space labels name, each with
// what it is: a preset its channels, a channel its paper term, description
// and whether a robot measures it directly. Labels that are not space texts
// (a search's "search:<name>", a task file's own preset) are left out.
std::vector<std::pair<std::string, std::string>> Glossary(const std::vector<std::string>& spaces) {
  std::map<std::string, std::string> presets, channels;
  bool sensors = false;
  for (const std::string& label : spaces) {
    SpaceSpec spec;
    try {
      spec = ParseSpaceSpec(label);
    } catch (const std::exception&) {
      continue;
    }
    std::vector<std::string> names;
    for (const ChannelRequest& c : spec.channels) {
      names.push_back(c.name);
      if (c.name.rfind(kSensorPrefix, 0) == 0) {
        sensors = true;
        continue;
      }
      if (const ChannelDef* def = FindChannel(c.name)) {
        channels[c.name] = std::string(def->paper) + ": " + def->description +
                           (def->hardware ? " (measured directly on hardware)" : " (needs state estimation)");
      }
    }
    if (spec.name != "custom" && !names.empty() && !(names.size() == 1 && names[0] == spec.name)) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      presets[spec.name] = "preset: " + list;
    }
  }
  std::vector<std::pair<std::string, std::string>> out(presets.begin(), presets.end());
  out.insert(out.end(), channels.begin(), channels.end());
  if (sensors) {
    out.emplace_back("sensor:<name>", "the MJCF <sensor> of that name in the task's model, with its noise "
                                      "(measured directly on hardware)");
  }
  return out;
}

}  // namespace

std::string WriteReport(const std::vector<RunCurve>& runs, const std::string& out_dir,
                        const ReportOptions& opt) {
  Validate(runs, opt);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error("report: cannot create " + out_dir + ": " + ec.message());

  std::set<std::string> tasks, spaces;
  for (const RunCurve& r : runs) {
    tasks.insert(r.task);
    spaces.insert(r.space);
  }
  HtmlPage page;
  page.title = opt.title;
  page.bootstrap_samples = opt.bootstrap_samples;
  page.value_label = opt.value_label;
  page.all_spaces.assign(spaces.begin(), spaces.end());
  page.cells = ComputeCellStats(runs, opt.bootstrap_samples, opt.seed);
  page.aggregates = ComputeSpaceAggregates(runs, opt.bootstrap_samples, opt.seed);
  for (const std::string& task : tasks) {
    const ReferenceCurve* reference = nullptr;
    for (const ReferenceCurve& rc : opt.references)
      if (rc.task == task) reference = &rc;
    // At most kCurvesPerFigure curves a figure: the task's main figure has
    // its best spaces by final return; the others follow in panels of as many.
    std::vector<std::pair<double, std::string>> ranked;
    for (const CellStats& c : page.cells)
      if (c.task == task) ranked.push_back({-c.final_mean.point, c.space});
    std::sort(ranked.begin(), ranked.end());
    auto subset = [&](size_t from, size_t to) {
      std::vector<RunCurve> sel;
      for (const RunCurve& r : runs) {
        if (r.task != task) continue;
        for (size_t i = from; i < to && i < ranked.size(); ++i)
          if (ranked[i].second == r.space) sel.push_back(r);
      }
      return sel;
    };
    const bool split = ranked.size() > kCurvesPerFigure;
    const FigureFiles files = PlotTaskCurves(task, split ? subset(0, kCurvesPerFigure) : runs, page.all_spaces, out_dir,
                                             "", opt.value_label, reference);
    // The experiment's own panels, where it has some for this task, show the
    // families; else the ranks after the first figure's, as many a panel.
    bool own_panels = false;
    for (const ReportPanel& panel : opt.panels)
      for (const RunCurve& r : runs)
        own_panels = own_panels || (r.task == task && std::find(panel.spaces.begin(), panel.spaces.end(), r.space) !=
                                                          panel.spaces.end());
    std::string note;
    if (split) {
      note = fmt::format("the {} best of {} spaces by final return; the others in the {} below", kCurvesPerFigure,
                         ranked.size(), own_panels ? "figures" : "panels");
    }
    page.figures.push_back({task, "", ReadFile(files.svg), ReadFile(files.png), note});
    for (size_t from = kCurvesPerFigure; split && !own_panels && from < ranked.size(); from += kCurvesPerFigure) {
      const size_t to = std::min(ranked.size(), from + kCurvesPerFigure);
      const std::string title = fmt::format("spaces ranked {}-{} by final return", from + 1, to);
      const FigureFiles pf = PlotTaskCurves(task, subset(from, to), page.all_spaces, out_dir, title, opt.value_label);
      page.figures.push_back({task, title, ReadFile(pf.svg), ReadFile(pf.png)});
    }
    for (const ReportPanel& panel : opt.panels) {
      std::vector<RunCurve> sel;
      for (const RunCurve& r : runs) {
        if (r.task == task && std::find(panel.spaces.begin(), panel.spaces.end(), r.space) != panel.spaces.end()) {
          sel.push_back(r);
        }
      }
      if (sel.empty()) continue;
      const FigureFiles pf = PlotTaskCurves(task, sel, page.all_spaces, out_dir, panel.title, opt.value_label);
      page.figures.push_back({task, panel.title, ReadFile(pf.svg), ReadFile(pf.png)});
    }
  }
  for (const ReportTable& tb : opt.tables) {
    for (const auto& row : tb.rows) {
      if (row.size() != tb.header.size()) {
        throw std::invalid_argument("WriteReport: a row of table '" + tb.title + "' does not match its header");
      }
    }
  }
  page.tables = opt.tables;
  page.answers = opt.answers;
  page.clips = opt.clips;
  for (const ReportImage& im : opt.images) {
    const std::string svg = im.svg_path.empty() ? "" : ReadFile(im.svg_path);
    const std::string png = im.png_path.empty() ? "" : ReadFile(im.png_path);
    if (svg.empty() && png.empty()) throw std::runtime_error("report: cannot read the picture of '" + im.title + "'");
    page.images.push_back({im.title, im.caption, svg, png});
  }

  page.glossary = Glossary(page.all_spaces);

  const fs::path dir(out_dir);
  WriteFile((dir / "table.md").string(), RenderMarkdown(opt.title, page.cells, page.aggregates, opt.tables));
  WriteFile((dir / "table.csv").string(), RenderCsv(page.cells, page.aggregates));
  const std::string html = (dir / "report.html").string();
  WriteFile(html, RenderHtml(page));
  return html;
}

}  // namespace obspace
