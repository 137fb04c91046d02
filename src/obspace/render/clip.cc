// RecordClip: one episode of a trained policy as a short video.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "obspace/env/env.h"
#include "obspace/render/render.h"
#include "obspace/rl/evaluation.h"
#include "obspace/rl/robustness.h"

namespace obspace {

Clip RecordClip(const std::string& policy_dir, const std::string& path, const ClipOptions& opt) {
  const std::unique_ptr<LoadedPolicy> lp = LoadPolicy(policy_dir);
  Env env(lp->task, lp->space);
  const double rate = 1.0 / lp->task->dt();
  const int stride = std::max(1, static_cast<int>(std::ceil(rate / opt.max_fps - 1e-9)));
  Clip clip;
  clip.fps = rate / stride;
  Renderer renderer(env.model(), {opt.width, opt.height, ""});
  VideoWriter video(path, opt.width, opt.height, clip.fps);
  const EvalResult r = EvaluatePolicy(
      lp->policy, env, 1, opt.seed, nullptr, [&](const Env& e, int, int64_t t, double ret) {
        if (t % stride != 0 || video.frames() >= opt.max_frames) return;
        video.Add(renderer.Render(e.data(), opt.caption ? fmt::format("step {}  return {:.0f}", t, ret) : ""));
      });
  video.Close();
  clip.episode_return = r.returns.at(0);
  clip.length = r.lengths.at(0);
  clip.frames = video.frames();
  return clip;
}

}  // namespace obspace
