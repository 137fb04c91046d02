// Text renderings of a report: the self-contained HTML page and the Markdown
// and CSV tables.
//
// The page loads nothing: figures are inline SVG (or PNG data: URIs), styles
// are inline, and every name and title is HTML-escaped, so it can be mailed
// or archived as one file.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "obspace/report/stats.h"

namespace obspace {

// Escapes & < > " ' for HTML text and attribute values.
std::string HtmlEscape(std::string_view s);

// Standard base64 (RFC 4648, with '=' padding), for data: URIs.
std::string Base64Encode(std::string_view bytes);

// Makes an SVG document embeddable inline in HTML: drops what precedes the
// <svg> element (XML declaration, DOCTYPE) and follows it, the xmlns
// attributes of the root (the HTML parser puts <svg> in the SVG namespace
// itself, and the page then names no http URI at all), and <title> elements
// (gnuplot's "gnuplot_plot_1" tooltips); prefixes every id and every local
// reference to one (href="#..", url(#..)) with `id_prefix`, so several
// figures in one page keep distinct ids. Throws std::invalid_argument if
// there is no <svg ...> ... </svg>.
std::string InlineSvg(std::string_view svg, std::string_view id_prefix);

// Formats a return for tables: 1 decimal from 100 on, 2 from 1, 3 below.
std::string FormatValue(double x);

// "mean [lo, hi]" with FormatValue.
std::string FormatInterval(const Interval& x);

// One task's figure, as file contents.
struct TaskFigure {
  std::string task;
  std::string panel;  // "" = the task's main figure (with its table); else a panel title
  std::string svg;  // SVG document; inlined when non-empty
  std::string png;  // PNG bytes; embedded as a data: URI when svg is empty
  std::string note = "";  // added to the caption (e.g. which spaces a split figure shows)
};

// Everything the page shows.
struct HtmlPage {
  std::string title;
  int bootstrap_samples = 0;            // stated in the methods note
  std::string value_label = "evaluation return";  // what the curves show (captions)
  std::vector<std::string> all_spaces;  // sorted; gives each space's colour swatch
  std::vector<TaskFigure> figures;      // one section per figure, in this order
  std::vector<CellStats> cells;         // shown in their task's section
  std::vector<SpaceAggregate> aggregates;
  std::vector<ReportTable> tables;      // extra tables after the aggregate
  std::vector<TaskFigure> images;       // extra pictures (task = title, panel = caption)
  std::vector<std::string> answers;     // shown first, under "The answer"
  std::vector<ReportClip> clips;        // per task, after its figure
  // (name, meaning) of the presets and channels the spaces name, after the
  // task sections.
  std::vector<std::pair<std::string, std::string>> glossary;
};

// The page: title, a methods note, then per task its figure and a table
// (space, n seeds, final return mean [95% CI], IQM [95% CI], AUC mean
// [95% CI]), then the per-space aggregate table.
std::string RenderHtml(const HtmlPage& page);

// table.md: the same tables in GitHub Markdown ('|' and markup escaped).
std::string RenderMarkdown(const std::string& title, const std::vector<CellStats>& cells,
                           const std::vector<SpaceAggregate>& aggregates,
                           const std::vector<ReportTable>& tables = {});

// table.csv (RFC 4180), one row per cell (scope "cell") then per space
// (scope "aggregate"), columns:
//   scope,task,space,n_tasks,n_runs,
//   final_mean,final_mean_lo,final_mean_hi,final_iqm,final_iqm_lo,final_iqm_hi,
//   auc_mean,auc_mean_lo,auc_mean_hi,norm_iqm,norm_iqm_lo,norm_iqm_hi
// A cell row leaves norm_* empty; an aggregate row leaves task and the
// per-cell statistics empty. Numbers have 10 significant digits.
std::string RenderCsv(const std::vector<CellStats>& cells,
                      const std::vector<SpaceAggregate>& aggregates);

}  // namespace obspace
