#include "obspace/search/sac_trainer.h"

#include <fmt/core.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "obspace/rl/learner.h"

namespace obspace {

SacTrainer::SacTrainer(SacTrainerOptions opt) : opt_(std::move(opt)) {}

double SacTrainer::TrainAndScore(const SpaceSpec& space, uint64_t seed, ScoreMetric metric) {
  TrainConfig cfg = opt_.base;
  cfg.space = space.ToString();
  cfg.history = 0;
  cfg.seed = seed;
  cfg.sac.dropout = 0.0;
  if (metric != ScoreMetric::kTest) cfg.test_episodes = 0;  // not needed for All / Half
  SacLearner learner(cfg);
  learner.Learn();
  const Scores s = learner.ComputeScores();
  const double score = metric == ScoreMetric::kAll ? s.all : (metric == ScoreMetric::kHalf ? s.half : s.test);
  if (opt_.verbose) {
    std::fprintf(stderr, "  candidate %s: %s score %.2f (all %.1f, half %.1f)\n", cfg.space.c_str(),
                 ScoreMetricName(metric), score, s.all, s.half);
  }
  return score;
}

ProbeResult SacTrainer::Probe(const SpaceSpec& space, uint64_t seed) {
  const int64_t steps = opt_.probe_steps > 0 ? opt_.probe_steps : opt_.base.total_steps;
  ProbeResult r = TrainAndProbe(opt_.base, space, seed, opt_.dropout, steps, opt_.probe);
  if (opt_.verbose) {
    std::string line = fmt::format("  probe (dropout {}): base {:.1f}", opt_.dropout, r.base_score);
    for (const ChannelImportance& c : r.channels) line += fmt::format(" | {} {:+.3f}", c.channel, c.importance);
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  return r;
}

ProbeResult TrainAndProbe(const TrainConfig& base, const SpaceSpec& space, uint64_t seed, double dropout,
                          int64_t steps, const ProbeOptions& probe) {
  TrainConfig cfg = base;
  cfg.space = space.ToString();
  cfg.history = 0;
  cfg.seed = seed;
  cfg.total_steps = steps;
  cfg.sac.dropout = dropout;
  cfg.test_episodes = 0;
  cfg.eval_freq = 0;
  SacLearner learner(cfg);
  learner.Learn();
  Env env(learner.task(), learner.space());
  const ObservedRange range = RangeOf(learner.buffer());
  return DropoutPermutationTest(learner.DeterministicPolicy(), env, *learner.space(), range, probe);
}

std::string WriteImportanceHeatmap(const std::vector<std::string>& rows, const std::vector<std::string>& cols,
                                   const std::vector<std::vector<double>>& values, const std::string& title,
                                   const std::string& out_base) {
  const std::string data = out_base + ".dat";
  {
    std::ofstream f(data);
    for (size_t r = 0; r < rows.size(); ++r) {
      for (size_t c = 0; c < cols.size(); ++c) f << c << " " << r << " " << values[r][c] << "\n";
      f << "\n";
    }
  }
  double lim = 0.05;
  for (const auto& row : values)
    for (double v : row) lim = std::max(lim, std::min(1.0, std::abs(v)));
  auto quote = [](const std::string& s) {
    std::string o;
    for (char ch : s) {
      if (ch == '"' || ch == '\\') o += '\\';
      o += (ch == '_') ? ' ' : ch;  // gnuplot's enhanced text would subscript after '_'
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
      "plot \"{}\" using 1:2:3 with image, \"{}\" using 1:2:(sprintf(\"%.2f\",$3)) with labels font \",8\"\n",
      quote(title), tics_y, tics_x, cols.size() - 0.5, rows.size() - 0.5, -lim, lim, data, data);
  const std::string script = out_base + ".gp";
  std::ofstream(script) << "set terminal pngcairo size 720," << height << "\nset output \"" << out_base
                        << ".png\"\n" << body << "set terminal svg size 720," << height << "\nset output \""
                        << out_base << ".svg\"\nreplot\n";
  const std::string cmd = "gnuplot \"" + script + "\" 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run gnuplot (install gnuplot-nox)");
  std::string err;
  char buf[256];
  while (fgets(buf, sizeof(buf), p)) err += buf;
  if (pclose(p) != 0) throw std::runtime_error("gnuplot failed on " + script + ": " + err);
  return out_base + ".png";
}

}  // namespace obspace
