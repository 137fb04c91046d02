#include "obspace/util/provenance.h"

#include <dlfcn.h>
#include <mujoco/mujoco.h>
#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <sstream>
#include <stdexcept>

#ifndef OBSPACE_GIT_COMMIT
#define OBSPACE_GIT_COMMIT "unknown"
#endif
#ifndef OBSPACE_VERSION
#define OBSPACE_VERSION "unknown"
#endif

namespace obspace {

Provenance CurrentProvenance() {
  Provenance p;
  p.obspace = OBSPACE_VERSION;
  p.commit = OBSPACE_GIT_COMMIT;
  p.mujoco = mj_versionString();
  using ConfigFn = char* (*)();
  auto get_config = reinterpret_cast<ConfigFn>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
  // openblas_get_config() names itself ("OpenBLAS 0.3.21 DYNAMIC_ARCH ...").
  p.blas = get_config ? std::string(get_config()) : "unknown";
  if (get_config && p.blas.rfind("OpenBLAS", 0) != 0) p.blas = "OpenBLAS " + p.blas;
  return p;
}

std::string ProvenanceYaml(const Provenance& p) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "obspace" << YAML::Value << p.obspace << YAML::Key << "commit" << YAML::Value
    << p.commit << YAML::Key << "mujoco" << YAML::Value << p.mujoco << YAML::Key << "blas" << YAML::Value << p.blas
    << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::string ProvenanceLine(const Provenance& p) {
  std::string line = "obspace " + p.obspace + " (" + p.commit + "); MuJoCo " + p.mujoco + "; " + p.blas;
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  return line;
}

namespace {

const std::string kEarlier = " | steps ";

}  // namespace

std::string SegmentsText(const std::vector<ProvenanceSegment>& segments) {
  std::string text;
  for (const ProvenanceSegment& s : segments) text += fmt::format("{} {} {}\n", s.from, s.to, s.line);
  return text;
}

std::vector<ProvenanceSegment> ParseSegments(const std::string& text) {
  std::vector<ProvenanceSegment> out;
  std::istringstream in(text);
  std::string row;
  while (std::getline(in, row)) {
    if (row.empty()) continue;
    std::istringstream r(row);
    ProvenanceSegment s;
    if (!(r >> s.from >> s.to) || r.get() != ' ' || !std::getline(r, s.line) || s.line.empty() || s.to < s.from) {
      throw std::invalid_argument("malformed provenance segment '" + row +
                                  "' (valid: '<from step> <to step> <provenance line>')");
    }
    out.push_back(std::move(s));
  }
  return out;
}

void AppendSegment(std::vector<ProvenanceSegment>& segments, ProvenanceSegment s) {
  if (!segments.empty() && segments.back().line == s.line) {
    segments.back().to = s.to;
    return;
  }
  segments.push_back(std::move(s));
}

std::string ProvenanceRecord(const std::vector<ProvenanceSegment>& segments) {
  if (segments.empty()) return "";
  const std::string& last = segments.back().line;
  bool one = true;
  for (const ProvenanceSegment& s : segments) one = one && s.line == last;
  if (one) return last;
  std::string record = last;
  for (size_t i = 0; i + 1 < segments.size(); ++i) {
    const ProvenanceSegment& s = segments[i];
    record += s.from < 0 ? fmt::format(" | steps up to {}: {}", s.to, s.line)
                         : fmt::format("{}{}-{}: {}", kEarlier, s.from, s.to, s.line);
  }
  return record;
}

std::vector<std::string> ProvenanceLines(const std::string& record) {
  std::vector<std::string> lines;
  if (record.empty()) return lines;
  size_t start = 0;
  while (true) {
    const size_t bar = record.find(kEarlier, start);
    std::string part = record.substr(start, bar == std::string::npos ? std::string::npos : bar - start);
    if (start > 0) {
      const size_t colon = part.find(": ");
      part = colon == std::string::npos ? "" : part.substr(colon + 2);
    }
    lines.push_back(part);
    if (bar == std::string::npos) break;
    start = bar + 3;  // past " | "
  }
  return lines;
}

std::string ProvenanceBlas(const std::string& record) {
  const std::vector<std::string> lines = ProvenanceLines(record);
  if (lines.empty()) return "";
  const std::string& line = lines.front();
  const size_t mj = line.find("; MuJoCo ");
  if (mj == std::string::npos) return "";
  const size_t sep = line.find("; ", mj + 2);
  if (sep == std::string::npos) return "";
  std::string blas = line.substr(sep + 2);
  // Lines written before f48aec8 named the library twice ("OpenBLAS OpenBLAS 0.3.21 ...").
  if (blas.rfind("OpenBLAS OpenBLAS ", 0) == 0) blas.erase(0, 9);
  return blas;
}

std::string BlasMismatchWarning(const std::vector<std::string>& lines, const std::string& current_blas) {
  std::map<std::string, int> other;
  int n = 0;
  for (const std::string& record : lines) {
    // A resumed run counts once, under the first other kernels it names.
    for (const std::string& line : ProvenanceLines(record)) {
      // The BLAS alone: a fused run on oneDNN names its GEMM kernel after it.
      std::string blas = ProvenanceBlas(line);
      if (const size_t g = blas.find("; GEMM "); g != std::string::npos) blas.erase(g);
      if (blas.empty() || blas == "unknown" || blas == current_blas) continue;
      ++other[blas];
      ++n;
      break;
    }
  }
  if (n == 0) return "";
  std::string names;
  for (const auto& [blas, count] : other) names += (names.empty() ? "" : ", ") + fmt::format("'{}' ({})", blas, count);
  return fmt::format(
      "{} finished trial{} of this store {} trained with other BLAS kernels than this process's '{}': {}; new trials "
      "will not repeat their numbers bit for bit (set OPENBLAS_CORETYPE as they had it: docs/reproduction.md, "
      "Numerics)",
      n, n == 1 ? "" : "s", n == 1 ? "was" : "were", current_blas, names);
}

}  // namespace obspace
