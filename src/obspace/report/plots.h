// Learning-curve figures, drawn by the gnuplot program (Debian: gnuplot-nox).
//
// One figure per task: for each observation space, the mean over seeds as a
// line and mean +- 1 sample standard deviation over seeds as a shaded band
// (gnuplot 'filledcurves'), the band kept inside the seeds' own minimum and
// maximum at each step (so it never shows returns no seed reached), and the
// legend says so; x = environment steps, y = evaluation return. Two spaces
// whose seeds gave identical curves are both drawn, the second dashed and
// named "<space> = <first>: same runs". A published reference curve, when given,
// is drawn black and dashed with its own grey band.
// Each figure is written as PNG (pngcairo, or gnuplot's png terminal where
// cairo is missing) and SVG.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "obspace/report/report.h"

namespace obspace {

// The colour of the observation space at `index` in the sorted list of ALL
// spaces of the report, as "#rrggbb": the 10-colour Tableau palette, cycled.
// Indexing the global list (not the spaces present in one task) keeps a
// space's colour the same in every figure of a report. Spaces from the 11th
// on also get a dashed line (see SpaceDashType) so cycled colours stay
// distinguishable.
std::string SpaceColor(size_t index);

// gnuplot dash type for the space at `index`: 1 (solid) for the first 10,
// then 2, 3, ... for each further cycle of the palette.
int SpaceDashType(size_t index);

// The name a figure's legend gives the space at `index`: the space itself
// when it is at most kSpaceLabelMax characters, else "S<index+1>: " and its
// first characters with "..." (a task-file search's candidates are lists of
// sensor: names 150 characters long, which would push the key off the
// page); the report's tables show the same "S<k>:" before the full name.
inline constexpr size_t kSpaceLabelMax = 32;
std::string SpaceLabel(size_t index, const std::string& space);
// "S<index+1>: " when SpaceLabel abbreviates the space, else "".
std::string SpaceKeyPrefix(size_t index, const std::string& space);

// Seeds of one (task, space) combined on one step grid.
struct SeedAggregate {
  std::vector<int64_t> steps;  // sorted union of every seed's steps
  std::vector<double> mean;    // mean over the seeds covering the step
  std::vector<double> std;     // sample std over those seeds (0 for one seed)
  std::vector<int> count;      // seeds covering the step
  std::vector<double> lo, hi;  // min and max over those seeds
};

// Seeds may have different step grids: each seed is interpolated linearly
// onto the union of all seeds' steps, and a step counts only the seeds whose
// own [first step, last step] contains it (no extrapolation), so the curve
// may thin out where some seeds stopped early. Same grids reduce to the plain
// per-step mean and std. Throws std::invalid_argument on a seed without points.
SeedAggregate AggregateSeeds(const std::vector<std::vector<CurvePoint>>& seeds);

// `name` made safe for a file name: [A-Za-z0-9._-] kept, anything else '_'.
std::string SanitizeFileName(std::string_view name);

// Full path of an executable `program` found on $PATH, or "" if none.
std::string FindProgram(std::string_view program);

// Paths of one written figure.
struct FigureFiles {
  std::string png;
  std::string svg;
};

// Draws the runs of `task` (runs of other tasks are ignored) into
// out_dir/curves_<SanitizeFileName(task)>.png and .svg. `all_spaces` is the
// sorted, de-duplicated list of every space in the report and fixes colours
// (SpaceColor of the space's index there); the legend lists the spaces of
// this task with their seed counts. Throws std::runtime_error naming gnuplot
// when the program is missing or fails, std::invalid_argument when the task
// has no runs or a run's space is not in all_spaces.
// `figure` names a figure of chosen spaces (a panel): its title becomes
// "<task>: <figure>" and its files curves_<task>_<figure>.* (sanitized).
FigureFiles PlotTaskCurves(const std::string& task, const std::vector<RunCurve>& runs,
                           const std::vector<std::string>& all_spaces, const std::string& out_dir,
                           const std::string& figure = "", const std::string& y_label = "evaluation return",
                           const ReferenceCurve* reference = nullptr);

// Writes a heatmap (PNG + SVG via gnuplot) of importance per dimension (rows)
// by column (e.g. dropout rate): green = essential, red = unnecessary or
// malicious. Returns the PNG path.
std::string WriteImportanceHeatmap(const std::vector<std::string>& row_labels,
                                   const std::vector<std::string>& col_labels,
                                   const std::vector<std::vector<double>>& values,  // [row][col]
                                   const std::string& title, const std::string& out_base);

// One line of y against x per series (e.g. return against corruption level),
// written as out_base.png and out_base.svg. Throws like PlotTaskCurves.
struct LevelSeries {
  std::string label;
  std::vector<double> x, y;
};
FigureFiles PlotLevelCurves(const std::vector<LevelSeries>& series, const std::string& title, const std::string& x_label,
                            const std::string& y_label, const std::string& out_base);
// The x axis of a robustness sweep of `kind` (noise, dropout, delay).
std::string LevelAxisLabel(const std::string& kind);

}  // namespace obspace
