#include "obspace/rl/sac_archive.h"

#include <vector>

namespace obspace {
namespace {

void PutAdam(TensorArchive& ar, const std::string& p, const AdamMoments& a) {
  ar.PutF32(p + "/m", a.m);
  ar.PutF32(p + "/v", a.v);
  ar.PutI64(p + "/step", std::vector<int64_t>{a.step});
}

AdamMoments GetAdam(const TensorArchive& ar, const std::string& p) {
  AdamMoments a;
  a.m = ar.F32(p + "/m");
  a.v = ar.F32(p + "/v");
  a.step = ar.I64(p + "/step").at(0);
  return a;
}

}  // namespace

void PutBackend(TensorArchive& ar, const SacBackend& backend) {
  const SacState s = backend.ExportState();
  ar.PutF32("backend/actor", s.actor);
  ar.PutF32("backend/critic", s.critic);
  ar.PutF32("backend/critic_target", s.critic_target);
  PutAdam(ar, "backend/actor_opt", s.actor_opt);
  PutAdam(ar, "backend/critic_opt", s.critic_opt);
  PutAdam(ar, "backend/alpha_opt", s.alpha_opt);
  ar.PutF32("backend/log_alpha", std::vector<float>{s.log_alpha});
  ar.PutI64("backend/num_updates", std::vector<int64_t>{s.num_updates});
  ar.PutText("backend/name", backend.name());
  ar.PutBytes("backend/generator/" + backend.name(), backend.GeneratorState());
}

void GetBackend(const TensorArchive& ar, SacBackend& backend) {
  SacState s;
  s.actor = ar.F32("backend/actor");
  s.critic = ar.F32("backend/critic");
  s.critic_target = ar.F32("backend/critic_target");
  s.actor_opt = GetAdam(ar, "backend/actor_opt");
  s.critic_opt = GetAdam(ar, "backend/critic_opt");
  s.alpha_opt = GetAdam(ar, "backend/alpha_opt");
  s.log_alpha = ar.F32("backend/log_alpha").at(0);
  s.num_updates = ar.I64("backend/num_updates").at(0);
  backend.ImportState(s);
  const std::string gen = "backend/generator/" + backend.name();
  if (ar.Has(gen)) backend.SetGeneratorState(ar.Bytes(gen));
}

}  // namespace obspace
