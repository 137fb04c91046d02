#include "obspace/report/plots.h"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <system_error>

#include "obspace/report/stats.h"
#include "obspace/util/files.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

// Tableau 10 (matplotlib's default cycle): distinct, colour-blind tolerable.
constexpr std::array<const char*, 10> kPalette = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                                  "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                                                  "#bcbd22", "#17becf"};

// A gnuplot single-quoted string: only '' is special there; control
// characters would end the command, so they become spaces.
std::string GnuplotQuote(std::string_view s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "''";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "'";
}

// A POSIX shell single-quoted word.
std::string ShellQuote(std::string_view s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

// Linear interpolation of sorted points at `step` inside their step range.
double Interpolate(const std::vector<CurvePoint>& pts, int64_t step) {
  const auto it = std::lower_bound(pts.begin(), pts.end(), step,
                                   [](const CurvePoint& p, int64_t s) { return p.step < s; });
  if (it->step == step || it == pts.begin()) return it->value;
  const CurvePoint& b = *it;
  const CurvePoint& a = *(it - 1);
  const double t = static_cast<double>(step - a.step) / static_cast<double>(b.step - a.step);
  return a.value + t * (b.value - a.value);
}

// Writes `text` to a fresh temporary file and removes it when destroyed.
class TempScript {
 public:
  explicit TempScript(const std::string& text) {
    std::string tmpl = (fs::temp_directory_path() / "obspace-plot-XXXXXX.gp").string();
    const int fd = mkstemps(tmpl.data(), 3);
    if (fd < 0) throw std::runtime_error("plots: cannot create a temporary gnuplot script");
    path_ = tmpl;
    size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = write(fd, text.data() + done, text.size() - done);
      if (n <= 0) {
        close(fd);
        throw std::runtime_error("plots: cannot write " + path_);
      }
      done += static_cast<size_t>(n);
    }
    close(fd);
  }
  ~TempScript() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  TempScript(const TempScript&) = delete;
  TempScript& operator=(const TempScript&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Runs gnuplot on `script`; throws with gnuplot's own messages on failure.
void RunGnuplot(const std::string& script, const std::string& what) {
  const std::string gnuplot = FindProgram("gnuplot");
  if (gnuplot.empty()) {
    throw std::runtime_error(
        "plots: program 'gnuplot' not found on PATH (install the Debian package gnuplot-nox)");
  }
  TempScript file(script);
  const std::string cmd = ShellQuote(gnuplot) + " " + ShellQuote(file.path()) + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("plots: cannot start " + gnuplot);
  std::string output;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) output.append(buf.data(), n);
  const int status = pclose(pipe);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("plots: gnuplot failed on " + what + ": " + output);
  }
}

}  // namespace

std::string SpaceColor(size_t index) { return kPalette[index % kPalette.size()]; }

std::string SpaceKeyPrefix(size_t index, const std::string& space) {
  return space.size() <= kSpaceLabelMax ? std::string() : fmt::format("S{}: ", index + 1);
}

std::string SpaceLabel(size_t index, const std::string& space) {
  if (space.size() <= kSpaceLabelMax) return space;
  const std::string prefix = SpaceKeyPrefix(index, space);
  return prefix + space.substr(0, kSpaceLabelMax - prefix.size() - 3) + "...";
}

int SpaceDashType(size_t index) { return static_cast<int>(index / kPalette.size()) + 1; }

SeedAggregate AggregateSeeds(const std::vector<std::vector<CurvePoint>>& seeds) {
  std::vector<std::vector<CurvePoint>> sorted;
  std::vector<int64_t> grid;
  for (const auto& s : seeds) {
    if (s.empty()) throw std::invalid_argument("plots: a learning curve has no points");
    auto& pts = sorted.emplace_back(s);
    std::stable_sort(pts.begin(), pts.end(),
                     [](const CurvePoint& a, const CurvePoint& b) { return a.step < b.step; });
    for (const CurvePoint& p : pts) grid.push_back(p.step);
  }
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());

  SeedAggregate out;
  std::vector<double> values;
  for (int64_t step : grid) {
    values.clear();
    for (const auto& pts : sorted) {
      if (step >= pts.front().step && step <= pts.back().step) {
        values.push_back(Interpolate(pts, step));
      }
    }
    out.steps.push_back(step);
    out.mean.push_back(Mean(values));
    out.std.push_back(SampleStd(values));
    out.count.push_back(static_cast<int>(values.size()));
    out.lo.push_back(*std::min_element(values.begin(), values.end()));
    out.hi.push_back(*std::max_element(values.begin(), values.end()));
  }
  return out;
}

std::string SanitizeFileName(std::string_view name) {
  std::string out(name);
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) c = '_';
  }
  return out;
}

std::string FindProgram(std::string_view program) {
  if (program.find('/') != std::string_view::npos) {
    return access(std::string(program).c_str(), X_OK) == 0 ? std::string(program) : "";
  }
  const char* path = std::getenv("PATH");
  std::string_view dirs = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  while (true) {
    const size_t colon = dirs.find(':');
    std::string dir(dirs.substr(0, colon));
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + std::string(program);
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    if (colon == std::string_view::npos) return "";
    dirs.remove_prefix(colon + 1);
  }
}

FigureFiles PlotTaskCurves(const std::string& task, const std::vector<RunCurve>& runs,
                           const std::vector<std::string>& all_spaces, const std::string& out_dir,
                           const std::string& figure, const std::string& y_label,
                           const ReferenceCurve* reference) {
  // space -> seeds' curves; std::map draws spaces in name order.
  std::map<std::string, std::vector<std::vector<CurvePoint>>> by_space;
  int64_t max_step = 0;
  for (const RunCurve& r : runs) {
    if (r.task != task) continue;
    by_space[r.space].push_back(r.points);
    for (const CurvePoint& p : r.points) max_step = std::max(max_step, p.step);
  }
  if (by_space.empty()) throw std::invalid_argument("plots: no runs for task '" + task + "'");

  // Steps in thousands or millions keep tick labels short.
  double scale = 1.0;
  std::string xlabel = "environment steps";
  if (max_step >= 1000000) {
    scale = 1e-6;
    xlabel += " (millions)";
  } else if (max_step >= 10000) {
    scale = 1e-3;
    xlabel += " (thousands)";
  }

  std::string data, bands, lines;
  int block = 0;
  // The spaces drawn so far with their seeds' curves (sorted by seed order
  // as stored), to name a space whose runs are another's.
  std::vector<std::pair<std::string, std::vector<std::vector<CurvePoint>>>> drawn;
  auto same_points = [](const std::vector<std::vector<CurvePoint>>& a, const std::vector<std::vector<CurvePoint>>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i].size() != b[i].size()) return false;
      for (size_t j = 0; j < a[i].size(); ++j)
        if (a[i][j].step != b[i][j].step || a[i][j].value != b[i][j].value) return false;
    }
    return true;
  };
  for (const auto& [space, seeds] : by_space) {
    const auto it = std::lower_bound(all_spaces.begin(), all_spaces.end(), space);
    if (it == all_spaces.end() || *it != space) {
      throw std::invalid_argument("plots: space '" + space + "' is not in the report's space list");
    }
    const auto index = static_cast<size_t>(it - all_spaces.begin());
    const std::string color = SpaceColor(index);
    const SeedAggregate agg = AggregateSeeds(seeds);
    const std::string name = fmt::format("$d{}", block++);
    // Columns: step, mean, band low, band high: mean -+ std, inside the seeds' range.
    data += name + " << EOD\n";
    for (size_t i = 0; i < agg.steps.size(); ++i) {
      data += fmt::format("{:.10g} {:.10g} {:.10g} {:.10g}\n",
                          static_cast<double>(agg.steps[i]) * scale, agg.mean[i],
                          std::max(agg.mean[i] - agg.std[i], agg.lo[i]), std::min(agg.mean[i] + agg.std[i], agg.hi[i]));
    }
    data += "EOD\n";
    std::string twin;
    for (const auto& [other, other_seeds] : drawn)
      if (same_points(seeds, other_seeds)) {
        const auto o = std::lower_bound(all_spaces.begin(), all_spaces.end(), other);
        twin = SpaceLabel(static_cast<size_t>(o - all_spaces.begin()), other);
        break;
      }
    drawn.emplace_back(space, seeds);
    std::string title = fmt::format("{} (n={})", SpaceLabel(index, space), seeds.size());
    int dash = SpaceDashType(index);
    if (!twin.empty()) {
      // The same runs as an earlier space: its band is that one's; dashes keep both lines visible.
      title += " = " + twin + ": same runs";
      dash = dash + 1;
    } else {
      if (!bands.empty()) bands += ", ";
      bands += fmt::format("{} using 1:3:4 with filledcurves lc rgb '{}' notitle", name, color);
    }
    lines += fmt::format(", {} using 1:2 with lines lc rgb '{}' lw 2 dt {} title {}", name, color, dash,
                         GnuplotQuote(title));
  }
  if (reference != nullptr && reference->task == task && !reference->steps.empty()) {
    const std::string name = fmt::format("$d{}", block++);
    data += name + " << EOD\n";
    // Only as far as the runs go (a scaled-down experiment is not squeezed
    // against the whole published curve).
    for (size_t i = 0; i < reference->steps.size() && reference->steps[i] <= max_step; ++i) {
      data += fmt::format("{:.10g} {:.10g} {:.10g} {:.10g}\n", static_cast<double>(reference->steps[i]) * scale,
                          reference->mean[i], reference->mean[i] - reference->sd[i],
                          reference->mean[i] + reference->sd[i]);
    }
    data += "EOD\n";
    bands += fmt::format(", {} using 1:3:4 with filledcurves lc rgb '#7f7f7f' fs transparent solid 0.12 notitle", name);
    lines += fmt::format(", {} using 1:2 with lines lc rgb '#000000' lw 2 dt 2 title {}", name,
                         GnuplotQuote(reference->label + " (published; band +- 1 SD)"));
  }
  // The band in words, as a legend entry of its own.
  const std::string band_key = ", keyentry with filledcurves lc rgb '#7f7f7f' title " +
                               GnuplotQuote("band: mean +- 1 SD, in seeds' range");
  // Bands first, lines after, so no band hides a mean line.
  const std::string plot = "plot " + bands + lines + band_key + "\n";

  const std::string file = figure.empty() ? task : task + "_" + figure;
  const std::string title = figure.empty() ? task : task + ": " + figure;
  const std::string stem = (fs::path(out_dir) / ("curves_" + SanitizeFileName(file))).string();
  FigureFiles files{stem + ".png", stem + ".svg"};
  std::string script = data;
  script += "set title " + GnuplotQuote(title) + "\n";
  script += "set xlabel " + GnuplotQuote(xlabel) + "\n";
  script += "set ylabel '" + y_label + "'\n";
  // The key outside the plot, on the right: it never hides a curve.
  script += "set grid\nset key outside right top Left reverse box\n";
  script += "set style fill transparent solid 0.2 noborder\n";
  // noenhanced everywhere: space names like proprio_vel must not become subscripts.
  script +=
      "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
      "  set terminal pngcairo size 1000,560 font 'sans,11' noenhanced background '#ffffff'\n"
      "} else {\n"
      "  set terminal png truecolor size 1000,560 noenhanced background '#ffffff'\n"
      "}\n";
  script += "set output " + GnuplotQuote(files.png) + "\n" + plot;
  script += "set terminal svg size 1000,560 font 'sans,11' noenhanced background '#ffffff'\n";
  script += "set output " + GnuplotQuote(files.svg) + "\n" + plot;
  script += "unset output\n";
  RunGnuplot(script, "task '" + task + "'");

  for (const std::string& f : {files.png, files.svg}) {
    std::error_code ec;
    if (!fs::is_regular_file(f, ec) || fs::file_size(f, ec) == 0) {
      throw std::runtime_error("plots: gnuplot wrote no " + f);
    }
  }
  return files;
}

std::string WriteImportanceHeatmap(const std::vector<std::string>& rows, const std::vector<std::string>& cols,
                                   const std::vector<std::vector<double>>& values, const std::string& title,
                                   const std::string& out_base) {
  // The matrix as an inline datablock: the figure leaves no data file behind.
  std::string data = "$m << EOD\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    for (size_t c = 0; c < cols.size(); ++c) data += fmt::format("{} {} {}\n", c, r, values[r][c]);
    data += "\n";
  }
  data += "EOD\n";
  double lim = 0.05;
  for (const auto& row : values)
    for (double v : row) lim = std::max(lim, std::min(1.0, std::abs(v)));
  auto quote = [](const std::string& s) {
    std::string o;
    for (char ch : s) {
      if (ch == '"' || ch == '\\') o += '\\';
      o += ch;
    }
    return o;
  };
  std::string tics_y, tics_x;
  for (size_t r = 0; r < rows.size(); ++r) tics_y += fmt::format("{}\"{}\" {}", r ? ", " : "", quote(rows[r]), r);
  for (size_t c = 0; c < cols.size(); ++c) tics_x += fmt::format("{}\"{}\" {}", c ? ", " : "", quote(cols[c]), c);
  const int height = std::max(300, 24 * static_cast<int>(rows.size()) + 120);
  std::string body = fmt::format(
      "set title \"{}\"\nset xlabel \"dropout rate\"\nset ytics ({})\nset xtics ({})\n"
      "set xrange [-0.5:{}]\nset yrange [{}:-0.5]\nset cbrange [{}:{}]\nset cblabel \"importance\"\n"
      "set palette defined (0 \"#c0392b\", 1 \"#f7f7f7\", 2 \"#1e8449\")\nunset key\n"
      "plot $m using 1:2:3 with image, $m using 1:2:(sprintf(\"%.2f\",$3)) with labels font \",8\"\n",
      quote(title), tics_y, tics_x, cols.size() - 0.5, rows.size() - 0.5, -lim, lim);
  // noenhanced: labels such as q_jt[thigh_joint] keep their underscores.
  RunGnuplot(data + fmt::format("set terminal pngcairo noenhanced size 720,{}\nset output \"{}.png\"\n{}"
                                "set terminal svg noenhanced size 720,{}\nset output \"{}.svg\"\nreplot\n",
                                height, out_base, body, height, out_base),
             "the heatmap " + out_base);
  return out_base + ".png";
}

FigureFiles PlotLevelCurves(const std::vector<LevelSeries>& series, const std::string& title, const std::string& x_label,
                            const std::string& y_label, const std::string& out_base) {
  if (series.empty()) throw std::invalid_argument("PlotLevelCurves: no series");
  std::string data, plot;
  for (size_t i = 0; i < series.size(); ++i) {
    const LevelSeries& s = series[i];
    if (s.x.size() != s.y.size() || s.x.empty()) throw std::invalid_argument("PlotLevelCurves: series '" + s.label + "' is empty or ragged");
    data += fmt::format("$d{} << EOD\n", i);
    for (size_t k = 0; k < s.x.size(); ++k) data += fmt::format("{} {}\n", s.x[k], s.y[k]);
    data += "EOD\n";
    plot += fmt::format("{}$d{} using 1:2 with linespoints lw 2 pt 7 lc rgb \"{}\" title \"{}\"", i ? ", " : "", i,
                        SpaceColor(i), s.label);
  }
  const std::string body = fmt::format("set title \"{}\"\nset xlabel \"{}\"\nset ylabel \"{}\"\nset grid\n"
                                       "set key outside right\nplot {}\n",
                                       title, x_label, y_label, plot);
  FigureFiles f{out_base + ".png", out_base + ".svg"};
  RunGnuplot(data + fmt::format("set terminal pngcairo noenhanced size 900,500\nset output \"{}\"\n{}set terminal svg noenhanced size 900,500\n"
                                "set output \"{}\"\n{}",
                                f.png, body, f.svg, body),
             "'" + title + "'");
  return f;
}

std::string LevelAxisLabel(const std::string& kind) {
  if (kind == "noise") return "noise std (added to every channel)";
  if (kind == "dropout") return "dropout probability per step";
  if (kind == "delay") return "delay (control steps)";
  return kind;
}

}  // namespace obspace
