// `obspace deploy`: a trained policy as policy.onnx, policy.c / policy.h and
// layout.json (deploy/deploy.h), with the parity check on request.
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "apps/commands.h"
#include "obspace/deploy/deploy.h"
#include "obspace/rl/runtime.h"

namespace obspace::cli {

int CmdDeploy(const std::string& dir, std::string out, std::string name, bool verify, int episodes, uint64_t seed) {
  if (episodes < 1 || episodes > 1000) {
    throw std::invalid_argument(fmt::format("--episodes={} must be in 1..1000", episodes));
  }
  ConfigureRuntime(1);
  const DeployedPolicy p = DeployedPolicy::Load(dir);
  if (out.empty()) out = (std::filesystem::path(dir) / "deploy").string();  // beside what the user named
  if (name.empty()) name = p.task()->spec().name.empty() ? "policy" : p.task()->spec().name;
  const DeployFiles f = WriteDeployment(p, out, name);
  fmt::print("deployed {} (task {}, space {}: {} inputs, {} actions, control dt {:g} s)\n", p.origin(),
             p.config().task, p.space()->spec().ToString(), p.obs_dim(), p.act_dim(), p.task()->dt());
  fmt::print("written: {}, {}, {}, {}\n", f.onnx, f.header, f.source, f.layout);
  if (!verify) return 0;
  const ParityReport r = VerifyDeployment(p, f, name, episodes, seed, 1000);
  fmt::print("c: {}\nonnx: {}\n", r.c_note, r.onnx_note);
  auto num = [](double d) { return d < 0 ? std::string("not run") : fmt::format("{:.3g}", d); };
  fmt::print("parity: c max|diff| {}, onnx max|diff| {} over {} observations\n", num(r.c_max_diff),
             num(r.onnx_max_diff), r.observations);
  const bool ok = r.c_max_diff >= 0 && r.c_max_diff <= 1e-5 && r.onnx_max_diff >= 0 && r.onnx_max_diff <= 1e-5 &&
                  r.self_check;
  return ok ? 0 : 1;
}

}  // namespace obspace::cli
