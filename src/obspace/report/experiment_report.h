// The report of a results folder: an experiment folder (made by `obspace
// run`) or a search folder (made by `obspace search`), read from its store
// and its search and probe records. Every table and figure of the paper that
// obspace makes (Figure 1-5 curves, Table 3, Figure 3) comes from here.
#pragma once

#include <string>

namespace obspace {

struct Experiment;

// A results folder as recorded in it.
struct ResultFolder {
  std::string name;         // the experiment's name in the store
  std::string source_file;  // the experiment file as given: experiment.yaml or search.yaml
  double scale = 1.0;       // --scale of `obspace run`
  bool search_folder = false;
  // The GEMM kernel of trials whose experiment file sets none: run.yaml's
  // `gemm` ("openblas" when it has none: folders made before 2026-12-19);
  // search folders name theirs in search.yaml's `set` ("openblas" otherwise).
  std::string gemm = "openblas";
};

// Reads run.yaml (experiment folder) or search.yaml (search folder); throws
// std::invalid_argument naming the folder when it is neither.
ResultFolder ReadResultFolder(const std::string& dir);

// The experiment's name in the folder's store.
std::string ExperimentNameOf(const std::string& dir);

// Writes dir/report/ (figures, table.md, report.html) and returns the path
// of report.html. Experiment folders: the grid's learning curves, Table 3 per
// search variant and each search's decisions, Figure 3 per probe. Search
// folders: each candidate's learning curve (training episode returns), each
// decision, the selected space and Table 3. Never creates a store; throws
// std::invalid_argument when there is nothing finished to report yet.
// With `clips`, each (task, space)'s best seed whose trial folder still holds
// its policy gets a short video beside its task's curves (report/clips/;
// folders without trial folders, such as committed results, get none).
std::string WriteExperimentReport(const std::string& dir, bool clips = true);

// Table 3 as Markdown: for each search variant and task, how many seeds'
// final spaces contain each group, and each seed's selected space.
std::string RenderSelectionTable(const Experiment& exp, const std::string& exp_dir);

}  // namespace obspace
