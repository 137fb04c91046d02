// The report: learning-curve figures, statistics tables and one HTML page for
// a set of finished runs (task x observation space x seed).
//
// The input types below are plain data, independent of the results store, so
// the report can be fed from SQLite, a CSV or a test alike.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace obspace {

// One evaluation of a policy during training.
struct CurvePoint {
  int64_t step;  // environment steps taken when the evaluation ran
  double value;  // mean evaluation return
};

// The learning curve of one run. Points need not be sorted (they are sorted by
// step where it matters); a run needs at least one point.
struct RunCurve {
  std::string task, space;
  uint64_t seed;
  std::vector<CurvePoint> points;  // evaluation mean return over steps
  int64_t steps = 0;                // steps the run trained; 0: unknown (its last point's step)
};

// A published curve a task's figure is compared with (the parity runs'
// reference): mean and one standard deviation over its seeds at its steps,
// drawn black and dashed with a grey band, `label` in the legend.
struct ReferenceCurve {
  std::string task, label;
  std::vector<int64_t> steps;
  std::vector<double> mean, sd;
};

// An extra figure per task showing only some spaces (e.g. a panel of the
// paper's Figure 5); tasks with none of its spaces are skipped.
struct ReportPanel {
  std::string title;
  std::vector<std::string> spaces;
};

// An extra table (e.g. the paper's Table 3), shown after the task sections.
struct ReportTable {
  std::string title;
  std::string note;                              // one paragraph, may be empty
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;    // each as long as the header
};

// An extra picture made elsewhere (e.g. an importance heatmap), inlined.
struct ReportImage {
  std::string title, caption;
  std::string svg_path;  // inlined when readable
  std::string png_path;  // else embedded
};

// A short video of one space's best seed's final policy, shown beside its
// task's curves (the file's bytes, embedded as a data: URI).
struct ReportClip {
  std::string task, space;
  std::string caption;          // e.g. "seed 2, return 3012 (a deterministic episode)"
  std::string video;            // the file's bytes
  std::string mime = "video/webm";
};

// The most curves one figure draws; a task with more spaces gets panels.
inline constexpr size_t kCurvesPerFigure = 5;

struct ReportOptions {
  std::string title = "obspace report";  // page title (escaped in HTML)
  int bootstrap_samples = 2000;          // resamples per confidence interval (>= 1)
  uint64_t seed = 0;                     // seeds every bootstrap (same seed, same report)
  std::vector<ReportPanel> panels;       // extra figures: curves_<task>_<title>.png/.svg
  std::vector<ReportTable> tables;       // extra tables, also appended to table.md
  std::vector<ReportImage> images;       // extra pictures, after the tables
  std::string value_label = "evaluation return";  // what the curves' y values are (axis and captions)
  std::vector<ReferenceCurve> references;          // published curves drawn in their task's main figure
  // The answers, shown first on the page: one paragraph per search job
  // (the selected space, its score and what the score is).
  std::vector<std::string> answers;
  std::vector<ReportClip> clips;  // shown in their task's section
};

// Writes into out_dir (created if missing):
//   curves_<task>.png and curves_<task>.svg  one figure per task (stats in plots.h)
//   table.md, table.csv                       per (task, space) cell and per-space aggregate
//   report.html                               self-contained: SVGs inline, no external resources
// <task> in file names keeps [A-Za-z0-9._-] and maps anything else to '_'.
// Returns the path of report.html. Throws std::invalid_argument on bad input
// (no runs and no extra tables or pictures, a run without points, a duplicate (task, space, seed)) and
// std::runtime_error when gnuplot is missing or fails, or a file cannot be
// written.
std::string WriteReport(const std::vector<RunCurve>& runs, const std::string& out_dir,
                        const ReportOptions& opt);

}  // namespace obspace
