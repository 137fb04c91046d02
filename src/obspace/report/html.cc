#include "obspace/report/html.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <stdexcept>

#include "obspace/report/plots.h"

namespace obspace {
namespace {

bool IsSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// Removes the xmlns and xmlns:* attributes from one start tag.
std::string RemoveXmlns(std::string_view tag) {
  std::string out;
  size_t i = 0;
  while (i < tag.size()) {
    if (IsSpace(tag[i]) && tag.compare(i + 1, 5, "xmlns") == 0) {
      const size_t eq = tag.find('=', i);
      const size_t q = eq == std::string_view::npos ? eq : tag.find_first_of("\"'", eq);
      const size_t close = q == std::string_view::npos ? q : tag.find(tag[q], q + 1);
      if (close != std::string_view::npos) {
        i = close + 1;
        continue;
      }
    }
    out += tag[i++];
  }
  return out;
}

// Removes every <title>...</title> element.
std::string RemoveTitles(std::string_view s) {
  std::string out;
  size_t i = 0;
  while (true) {
    const size_t open = s.find("<title>", i);
    const size_t close = open == std::string_view::npos ? open : s.find("</title>", open);
    if (close == std::string_view::npos) break;
    out.append(s.substr(i, open - i));
    i = close + 8;
  }
  out.append(s.substr(i));
  return out;
}

// Inside tags only (text content has '<' escaped), prefixes id="x" and the
// local references href="#x" and url(#x).
std::string PrefixIds(std::string_view s, std::string_view prefix) {
  std::string out;
  out.reserve(s.size() + s.size() / 16);
  bool in_tag = false;
  size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '<') in_tag = true;
    if (c == '>') in_tag = false;
    if (in_tag) {
      const bool quote3 = i + 3 < s.size() && (s[i + 3] == '"' || s[i + 3] == '\'');
      if (quote3 && i > 0 && IsSpace(s[i - 1]) && s.compare(i, 3, "id=") == 0) {
        out.append(s.substr(i, 4)).append(prefix);
        i += 4;
        continue;
      }
      const bool quote5 = i + 6 < s.size() && (s[i + 5] == '"' || s[i + 5] == '\'');
      if (quote5 && s.compare(i, 5, "href=") == 0 && s[i + 6] == '#') {
        out.append(s.substr(i, 7)).append(prefix);
        i += 7;
        continue;
      }
      if (s.compare(i, 5, "url(#") == 0) {
        out.append("url(#").append(prefix);
        i += 5;
        continue;
      }
    }
    out += c;
    ++i;
  }
  return out;
}

// Escapes a Markdown table cell: '|' would split the cell, '<' start markup,
// '\' escape the next character; newlines would end the row.
std::string MarkdownEscape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '|':
        out += "\\|";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '<':
        out += "&lt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '\n':
      case '\r':
        out += ' ';
        break;
      default:
        out += c;
    }
  }
  return out;
}

// One RFC 4180 field: quoted when it holds a comma, quote or line break.
std::string CsvField(std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string CsvNumber(double x) { return fmt::format("{:.10g}", x); }

std::string CsvInterval(const Interval& x) {
  return CsvNumber(x.point) + "," + CsvNumber(x.lo) + "," + CsvNumber(x.hi);
}

// A colour swatch for a space, matching its line in every figure, and the
// "S<k>: " key of a space the figures abbreviate.
std::string Swatch(const std::vector<std::string>& all_spaces, const std::string& space) {
  const auto it = std::lower_bound(all_spaces.begin(), all_spaces.end(), space);
  if (it == all_spaces.end() || *it != space) return "";
  const auto index = static_cast<size_t>(it - all_spaces.begin());
  return "<span class=\"swatch\" style=\"background:" + SpaceColor(index) + "\"></span>" +
         HtmlEscape(SpaceKeyPrefix(index, space));
}

// A clip's label: the space's swatch and the legend's short name.
std::string ClipLabel(const std::vector<std::string>& all_spaces, const std::string& space) {
  const auto it = std::lower_bound(all_spaces.begin(), all_spaces.end(), space);
  if (it == all_spaces.end() || *it != space) return HtmlEscape(space);
  const auto index = static_cast<size_t>(it - all_spaces.begin());
  return "<span class=\"swatch\" style=\"background:" + SpaceColor(index) + "\"></span>" +
         HtmlEscape(SpaceLabel(index, space));
}

constexpr const char* kStyle = R"(
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 960px; padding: 0 1em;
       color: #222; }
h1 { font-size: 1.6em; }
section { margin-bottom: 2.5em; }
figure { margin: 0 0 1em 0; }
figure svg, figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption, p.note { color: #555; font-size: 0.9em; }
table { border-collapse: collapse; margin: 0.5em 0; }
th, td { border: 1px solid #ccc; padding: 0.3em 0.6em; }
th { background: #f3f3f3; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td, p { overflow-wrap: anywhere; }
dt { font-weight: 600; margin-top: 0.3em; }
dd { margin: 0 0 0.2em 1.5em; color: #333; }
p.answer { font-size: 1.05em; background: #f4f8fb; border-left: 4px solid #1f77b4; padding: 0.5em 0.8em; }
.swatch { display: inline-block; width: 0.9em; height: 0.9em; margin-right: 0.4em;
          vertical-align: middle; }
)";

}  // namespace

std::string HtmlEscape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Base64Encode(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = (static_cast<uint8_t>(bytes[i]) << 16) |
                       (static_cast<uint8_t>(bytes[i + 1]) << 8) |
                       static_cast<uint8_t>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  const size_t rest = bytes.size() - i;
  if (rest > 0) {
    uint32_t v = static_cast<uint32_t>(static_cast<uint8_t>(bytes[i])) << 16;
    if (rest == 2) v |= static_cast<uint32_t>(static_cast<uint8_t>(bytes[i + 1])) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string InlineSvg(std::string_view svg, std::string_view id_prefix) {
  const size_t start = svg.find("<svg");
  const size_t end = svg.rfind("</svg>");
  if (start == std::string_view::npos || end == std::string_view::npos || end < start) {
    throw std::invalid_argument("html: not an SVG document (no <svg ...> ... </svg>)");
  }
  const std::string_view body = svg.substr(start, end + 6 - start);
  const size_t root_end = body.find('>');
  const std::string root = RemoveXmlns(body.substr(0, root_end));
  const std::string rest = RemoveTitles(body.substr(root_end));
  return PrefixIds(root + rest, id_prefix);
}

std::string FormatValue(double x) {
  if (!std::isfinite(x)) return fmt::format("{}", x);
  const double a = std::fabs(x);
  if (a >= 100.0) return fmt::format("{:.1f}", x);
  if (a >= 1.0) return fmt::format("{:.2f}", x);
  return fmt::format("{:.3f}", x);
}

std::string FormatInterval(const Interval& x) {
  return FormatValue(x.point) + " [" + FormatValue(x.lo) + ", " + FormatValue(x.hi) + "]";
}

// A cell's interval in words where the seeds cannot carry a 95% interval:
// with 3 seeds or fewer every resample that repeats one seed has
// probability 1/n^n >= 1/27 > 2.5%, so the percentile bootstrap interval is
// exactly the seeds' [min, max]; one seed has none.
static std::string CellInterval(const Interval& x, int n_seeds) {
  if (n_seeds == 1) return FormatValue(x.point) + " (1 seed)";
  return FormatInterval(x) + (n_seeds <= 3 ? " (range)" : "");
}

// The paper's three scores of a run, as every table, CSV column (all_score,
// half_score, test_score), CLI line and the search's metric name them.
static constexpr const char* kScoreTerms =
    "A run's scores (the paper's): All, the mean return of all its training episodes; Half, of those ending in "
    "the second half of training; Test, the mean return of its final deterministic test episodes. A search "
    "ranks candidates by one of them, its metric.";

static constexpr const char* kFewSeeds =
    "With 3 seeds or fewer the bootstrap interval is the seeds' own [min, max], marked (range): not a 95% "
    "interval; one seed has none.";

std::string RenderHtml(const HtmlPage& page) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += "<title>" + HtmlEscape(page.title) + "</title>\n";
  h += "<style>" + std::string(kStyle) + "</style>\n</head>\n<body>\n";
  h += "<h1>" + HtmlEscape(page.title) + "</h1>\n";
  if (!page.answers.empty()) {
    h += "<section id=\"answer\">\n<h2>The answer</h2>\n";
    for (const std::string& a : page.answers) h += "<p class=\"answer\">" + HtmlEscape(a) + "</p>\n";
    h += "</section>\n";
  }
  h += fmt::format(
      "<p class=\"note\">Final return: mean of the last 10% of a run's evaluations (at least the "
      "last). AUC: area under the learning curve divided by its step range (the average return "
      "over training). IQM: interquartile mean over seeds. Brackets: 95% percentile bootstrap "
      "confidence intervals over seeds, {} resamples, stratified by task. {} {}</p>\n",
      page.bootstrap_samples, kFewSeeds, kScoreTerms);

  for (size_t t = 0; t < page.figures.size(); ++t) {
    const TaskFigure& fig = page.figures[t];
    const std::string task = HtmlEscape(fig.task);
    if (!fig.panel.empty()) {
      const std::string title = task + ": " + HtmlEscape(fig.panel);
      h += fmt::format("<section class=\"panel\" id=\"panel-{}\">\n<h3>{}</h3>\n<figure>\n", t, title);
      h += (!fig.svg.empty() ? InlineSvg(fig.svg, fmt::format("t{}_", t))
                             : "<img alt=\"learning curves: " + title + "\" src=\"data:image/png;base64," +
                                   Base64Encode(fig.png) + "\">") +
           "\n";
      h += "<figcaption>" + title + ": mean " + HtmlEscape(page.value_label) + " over seeds and &plusmn;1 standard deviation; "
           "statistics in the task's table above.</figcaption>\n</figure>\n</section>\n";
      continue;
    }
    h += fmt::format("<section class=\"task\" id=\"task-{}\">\n<h2>{}</h2>\n<figure>\n", t, task);
    if (!fig.svg.empty()) {
      h += InlineSvg(fig.svg, fmt::format("t{}_", t)) + "\n";
    } else {
      h += "<img alt=\"learning curves: " + task + "\" src=\"data:image/png;base64," +
           Base64Encode(fig.png) + "\">\n";
    }
    h += "<figcaption>" + task + ": mean " + HtmlEscape(page.value_label) +
         " over seeds (line) and &plusmn;1 sample standard deviation "
         "(band) against environment steps" + (fig.note.empty() ? "" : "; " + HtmlEscape(fig.note)) +
         ".</figcaption>\n</figure>\n";
    // What the policies do: a clip of each space's best seed.
    std::string clips;
    for (const ReportClip& c : page.clips) {
      if (c.task != fig.task) continue;
      clips += "<figure class=\"clip\" style=\"margin:0;max-width:170px;overflow-wrap:anywhere\"><video autoplay loop muted playsinline width=\"160\" src=\"data:" + c.mime +
               ";base64," + Base64Encode(c.video) + "\"></video>\n<figcaption>" + ClipLabel(page.all_spaces, c.space) + ": " +
               HtmlEscape(c.caption) + "</figcaption></figure>\n";
    }
    if (!clips.empty()) {
      h += "<div class=\"clips\" style=\"display:flex;flex-wrap:wrap;gap:0.8em\">\n" + clips + "</div>\n<p class=\"note\">Each space's best seed (highest final " +
           HtmlEscape(page.value_label) + "), its final policy in one deterministic episode.</p>\n";
    }
    h += "<table class=\"cells\">\n<thead><tr><th>space</th><th>n seeds</th>"
         "<th>final return mean [95% CI]</th><th>final return IQM [95% CI]</th>"
         "<th>AUC mean [95% CI]</th></tr></thead>\n<tbody>\n";
    for (const CellStats& c : page.cells) {
      if (c.task != fig.task) continue;
      h += "<tr><td>" + Swatch(page.all_spaces, c.space) + HtmlEscape(c.space) + "</td>";
      h += fmt::format("<td class=\"num\">{}</td>", c.n_seeds);
      h += "<td class=\"num\">" + CellInterval(c.final_mean, c.n_seeds) + "</td>";
      h += "<td class=\"num\">" + CellInterval(c.final_iqm, c.n_seeds) + "</td>";
      h += "<td class=\"num\">" + CellInterval(c.auc_mean, c.n_seeds) + "</td></tr>\n";
    }
    h += "</tbody>\n</table>\n</section>\n";
  }

  if (!page.glossary.empty()) {
    h += "<section id=\"glossary\">\n<h2>Glossary</h2>\n<p class=\"note\">The presets and channels the "
         "spaces above name (the channel table: <code>obspace channels</code>, docs/observations.md).</p>\n<dl>\n";
    for (const auto& [name, meaning] : page.glossary) {
      h += "<dt><code>" + HtmlEscape(name) + "</code></dt><dd>" + HtmlEscape(meaning) + "</dd>\n";
    }
    h += "</dl>\n</section>\n";
  }

  // A report of probes alone has no runs, and one task has nothing to
  // aggregate across: no aggregate to show (table.md and table.csv keep it).
  std::set<std::string> run_tasks;
  for (const CellStats& c : page.cells) run_tasks.insert(c.task);
  if (!page.aggregates.empty() && run_tasks.size() > 1) {
    h += "<section id=\"aggregate\">\n<h2>Aggregate across tasks</h2>\n";
    h += "<p class=\"note\">IQM over all runs of a space of final returns min-max normalized per "
         "task over all runs of the report (0 = worst run of the task, 1 = best); a space missing "
         "a task is aggregated over the tasks it has.</p>\n";
    h += "<table class=\"aggregate\">\n<thead><tr><th>space</th><th>tasks</th><th>runs</th>"
         "<th>normalized final return IQM [95% CI]</th></tr></thead>\n<tbody>\n";
    for (const SpaceAggregate& a : page.aggregates) {
      h += "<tr><td>" + Swatch(page.all_spaces, a.space) + HtmlEscape(a.space) + "</td>";
      h += fmt::format("<td class=\"num\">{}</td><td class=\"num\">{}</td>", a.n_tasks, a.n_runs);
      h += "<td class=\"num\">" + FormatInterval(a.normalized_iqm) + "</td></tr>\n";
    }
    h += "</tbody>\n</table>\n</section>\n";
  }
  for (size_t i = 0; i < page.tables.size(); ++i) {
    const ReportTable& tb = page.tables[i];
    h += fmt::format("<section class=\"extra\" id=\"table-{}\">\n<h2>{}</h2>\n", i, HtmlEscape(tb.title));
    if (!tb.note.empty()) h += "<p class=\"note\">" + HtmlEscape(tb.note) + "</p>\n";
    h += "<table class=\"extra\">\n<thead><tr>";
    for (const std::string& c : tb.header) h += "<th>" + HtmlEscape(c) + "</th>";
    h += "</tr></thead>\n<tbody>\n";
    for (const auto& row : tb.rows) {
      h += "<tr>";
      for (const std::string& c : row) h += "<td>" + HtmlEscape(c) + "</td>";
      h += "</tr>\n";
    }
    h += "</tbody>\n</table>\n</section>\n";
  }
  for (size_t i = 0; i < page.images.size(); ++i) {
    const TaskFigure& im = page.images[i];
    h += fmt::format("<section class=\"image\" id=\"image-{}\">\n<h2>{}</h2>\n<figure>\n", i, HtmlEscape(im.task));
    h += (!im.svg.empty() ? InlineSvg(im.svg, fmt::format("i{}_", i))
                          : "<img alt=\"" + HtmlEscape(im.task) + "\" src=\"data:image/png;base64," +
                                Base64Encode(im.png) + "\">") +
         "\n";
    h += "<figcaption>" + HtmlEscape(im.panel) + "</figcaption>\n</figure>\n</section>\n";
  }
  h += "</body>\n</html>\n";
  return h;
}

std::string RenderMarkdown(const std::string& title, const std::vector<CellStats>& cells,
                           const std::vector<SpaceAggregate>& aggregates,
                           const std::vector<ReportTable>& tables) {
  std::string md = "# " + MarkdownEscape(title) + "\n";
  const std::string* task = nullptr;
  for (const CellStats& c : cells) {
    if (task == nullptr || *task != c.task) {
      task = &c.task;
      md += "\n## " + MarkdownEscape(c.task) + "\n\n";
      md += std::string(kFewSeeds) + "\n\n";
      md +=
          "| space | n seeds | final return mean [95% CI] | final return IQM [95% CI] | "
          "AUC mean [95% CI] |\n";
      md += "|---|---:|---:|---:|---:|\n";
    }
    md += "| " + MarkdownEscape(c.space) + fmt::format(" | {} | ", c.n_seeds) +
          CellInterval(c.final_mean, c.n_seeds) + " | " + CellInterval(c.final_iqm, c.n_seeds) + " | " +
          CellInterval(c.auc_mean, c.n_seeds) + " |\n";
  }
  if (!aggregates.empty()) {
    md += "\n## Aggregate across tasks\n\n";
    md += "IQM of final returns min-max normalized per task over all runs of the report.\n\n";
    md += "| space | tasks | runs | normalized final return IQM [95% CI] |\n";
    md += "|---|---:|---:|---:|\n";
    for (const SpaceAggregate& a : aggregates) {
      md += "| " + MarkdownEscape(a.space) + fmt::format(" | {} | {} | ", a.n_tasks, a.n_runs) +
            FormatInterval(a.normalized_iqm) + " |\n";
    }
  }
  for (const ReportTable& tb : tables) {
    md += "\n## " + MarkdownEscape(tb.title) + "\n\n";
    if (!tb.note.empty()) md += MarkdownEscape(tb.note) + "\n\n";
    md += "|";
    for (const std::string& c : tb.header) md += " " + MarkdownEscape(c) + " |";
    md += "\n|";
    for (size_t i = 0; i < tb.header.size(); ++i) md += "---|";
    md += "\n";
    for (const auto& row : tb.rows) {
      md += "|";
      for (const std::string& c : row) md += " " + MarkdownEscape(c) + " |";
      md += "\n";
    }
  }
  return md;
}

std::string RenderCsv(const std::vector<CellStats>& cells,
                      const std::vector<SpaceAggregate>& aggregates) {
  std::string csv =
      "scope,task,space,n_tasks,n_runs,final_mean,final_mean_lo,final_mean_hi,final_iqm,"
      "final_iqm_lo,final_iqm_hi,auc_mean,auc_mean_lo,auc_mean_hi,norm_iqm,norm_iqm_lo,"
      "norm_iqm_hi\n";
  for (const CellStats& c : cells) {
    csv += "cell," + CsvField(c.task) + "," + CsvField(c.space) + fmt::format(",1,{},", c.n_seeds) +
           CsvInterval(c.final_mean) + "," + CsvInterval(c.final_iqm) + "," +
           CsvInterval(c.auc_mean) + ",,,\n";
  }
  for (const SpaceAggregate& a : aggregates) {
    csv += "aggregate,," + CsvField(a.space) + fmt::format(",{},{},", a.n_tasks, a.n_runs) +
           ",,,,,,,,," + CsvInterval(a.normalized_iqm) + "\n";
  }
  return csv;
}

}  // namespace obspace
