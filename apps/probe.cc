// `obspace probe`: the Dropout-Permutation test (Algorithm 2) on one space.
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/commands.h"
#include "obspace/obs/space.h"
#include "obspace/report/experiment_report.h"
#include "obspace/report/plots.h"
#include "obspace/rl/backend.h"
#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/rl/runtime.h"
#include "obspace/rl/sac_archive.h"
#include "obspace/search/probe.h"
#include "obspace/study/probe_settings.h"
#include "obspace/search/sac_trainer.h"
#include "obspace/search/search.h"
#include "obspace/env/env.h"
#include "obspace/sim/model.h"
#include "obspace/env/rollout.h"
#include "obspace/study/executor.h"
#include "obspace/study/experiment.h"
#include "obspace/study/search_stage.h"
#include "obspace/study/store.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/files.h"
#include "obspace/util/process.h"
#include "obspace/util/provenance.h"
#include "obspace/util/tensor_archive.h"
#include "obspace/util/yaml.h"

namespace obspace::cli {

using obspace::TaskModel;

// Base training config of search / probe from the common flags.
obspace::TrainConfig SearchBaseConfig(const std::string& task, const std::string& preset, const std::string& steps,
                                      const std::vector<std::string>& sets) {
  obspace::KeyValues kvs = {{"task", task}, {"sac_preset", preset}, {"total_steps", steps},
                            {"eval_freq", "0"}, {"checkpoint_freq", "0"}, {"test_episodes", "10"}};
  for (auto& kv : obspace::ParseSetFlags(sets)) kvs.push_back(std::move(kv));
  obspace::TrainConfig cfg = obspace::ResolveTrainConfig(kvs);
  obspace::Validate(cfg);
  return cfg;
}

int CmdProbe(const obspace::ProbeSpec& probe, std::string out, bool dry_run) {
  const obspace::TrainConfig& base = probe.base;
  const obspace::SpaceSpec& spec = probe.base.space;
  const std::vector<double>& rates = probe.dropouts;
  const obspace::ProbeOptions popt = obspace::ProbeOptionsOf(probe);
  if (out.empty()) {
    out = "runs/" + obspace::SafeFolderName(fmt::format("probe-{}-{}-s{}", obspace::TaskSpecOf(base.task).name, spec.ToString(), base.seed));
    // A probe under a corruption has a folder of its own.
    if (popt.corruption) out += "-corrupted-" + obspace::CorruptionText(*popt.corruption);
  }
  for (char& c : out)
    if (c == ',' || c == '(' || c == ')' || c == '@' || c == '=' || c == ';') c = '_';
  RequireBackend(base);
  if (dry_run) {
    // One dropout-trained policy per rate, each then probed channel by channel.
    obspace::TrainConfig one = base;
    one.space = spec;
    CostEstimate c = EstimateTrainingCost({&one});
    const double per_step = c.core_seconds / static_cast<double>(std::max<int64_t>(1, c.env_steps));
    c.env_steps = static_cast<int64_t>(rates.size()) * base.total_steps;
    c.core_seconds = per_step * static_cast<double>(c.env_steps);
    fmt::print("probe {} on {}: {} dropout rate(s), one training of {} steps each, then {} evaluation episodes per "
               "channel\n", spec.ToString(), base.task, rates.size(), base.total_steps, popt.episodes);
    fmt::print("cost: {}\n", CostLine(c, 1));
    fmt::print("dry run: nothing written ({} would be the folder)\n", out);
    return 0;
  }
  const obspace::FolderLock lock(out);
  obspace::ConfigureRuntime(1);
  std::vector<obspace::ProbeResult> results;
  for (double d : rates) {
    fmt::print(stderr, "probe: training {} on {} with dropout {} for {} steps{}\n", spec.ToString(), base.task, d,
               base.total_steps,
               popt.corruption ? "; importance under " + obspace::CorruptionText(*popt.corruption) + " on every channel" : "");
    results.push_back(obspace::TrainAndProbe(base, spec, base.seed, d, base.total_steps, popt));
  }
  // Tables: per channel and per dimension, one column per dropout rate.
  std::vector<std::string> rows, cols;
  std::vector<std::vector<double>> values;
  for (double d : rates) cols.push_back(fmt::format("{}", d));
  std::ostringstream csv;
  csv << "kind,name";
  for (const std::string& c : cols) csv << ",d=" << c;
  csv << "\n";
  fmt::print("{:<32}", "channel (importance; stderr)");
  for (const std::string& c : cols) fmt::print(" {:>18}", "d=" + c);
  fmt::print("\n{:<32}", "base score");
  for (const auto& r : results) fmt::print(" {:>10.1f} +-{:<6.1f}", r.base_score, r.base_std);
  fmt::print("\n");
  const auto& chans = results.front().channels;
  for (size_t c = 0; c < chans.size(); ++c) {
    fmt::print("{:<32}", chans[c].channel);
    csv << "channel," << chans[c].channel;
    for (const auto& r : results) {
      fmt::print(" {:>+10.3f} ({:.3f}){}", r.channels[c].importance, r.channels[c].diff_stderr,
                 r.channels[c].importance < popt.threshold ? "*" : " ");
      csv << "," << fmt::format("{:.6g}", r.channels[c].importance);
    }
    fmt::print("\n");
    csv << "\n";
    for (size_t k = 0; k < chans[c].dim_labels.size(); ++k) {
      rows.push_back(chans[c].dim_labels[k]);
      std::vector<double> row;
      csv << "dimension," << chans[c].dim_labels[k];
      for (const auto& r : results) {
        row.push_back(r.channels[c].dim_importance[k]);
        csv << "," << fmt::format("{:.6g}", r.channels[c].dim_importance[k]);
      }
      csv << "\n";
      values.push_back(row);
    }
  }
  obspace::WriteFileAtomic(out + "/importance.csv", csv.str());
  // What the folder's numbers were measured with (each rerun measures anew and rewrites all).
  {
    obspace::TrainConfig trained = base;  // the dropout policies' settings (each with its rate)
    trained.space = spec;
    std::vector<std::string> rate_text;
    for (double d : rates) rate_text.push_back(fmt::format("{}", d));
    YAML::Emitter e;
    e << YAML::BeginMap << YAML::Key << "task" << YAML::Value << base.task << YAML::Key << "space" << YAML::Value
      << spec.ToString() << YAML::Key << "dropout" << YAML::Value << YAML::Flow << rate_text << YAML::Key << "steps"
      << YAML::Value << base.total_steps << YAML::Key << "seed" << YAML::Value << base.seed << YAML::Key << "episodes"
      << YAML::Value << popt.episodes << YAML::Key << "threshold" << YAML::Value << fmt::format("{}", popt.threshold)
      << YAML::Key
      << "corruption" << YAML::Value << (popt.corruption ? obspace::CorruptionText(*popt.corruption) : "none") << YAML::Key
      << "training" << YAML::Value << YAML::Literal << obspace::IdentityText(trained) << YAML::EndMap;
    obspace::WriteFileAtomic(out + "/settings.yaml", std::string(e.c_str()) + "\n");
  }
  // What the importances were measured under (none: the space as trained).
  if (popt.corruption) obspace::WriteFileAtomic(out + "/corruption.txt", obspace::CorruptionText(*popt.corruption) + "\n");
  fmt::print("* = below the threshold {} (removed by Algorithm 2)\n", popt.threshold);
  for (size_t i = 0; i < results.size(); ++i) {
    std::string rem;
    for (const std::string& r : results[i].removed) rem += (rem.empty() ? "" : ", ") + r;
    fmt::print("dropout {}: remove {{{}}}\n", rates[i], rem);
  }
  const std::string png = obspace::WriteImportanceHeatmap(
      rows, cols, values, fmt::format("{} {}: importance per dimension", base.task, spec.ToString()), out + "/heatmap");
  fmt::print("heatmap: {} (and .svg); table: {}/importance.csv\n", png, out);
  return 0;
}

}  // namespace obspace::cli
