// One run, many trial ids. The store may already hold, under another id, the
// very run a new trial asks for: the paper's search and its fast mode propose
// the same candidate (the fast one with a race limit that did not stop it),
// "search:fast" selects the space "search:paper" selected, a search selects a
// grid space. Such a trial takes the stored record instead of training again;
// its provenance says whose record it is.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/evaluation.h"

namespace obspace {

class ResultStore;

// Whether `cfg`'s stop_below ends training on these episodes before
// total_steps (the learner's rule, rl/learner.cc, on a stored record).
bool StopsEarly(const TrainConfig& cfg, const std::vector<EpisodeRecord>& episodes);

// The done trial (not `id`) whose record is what training `want` would
// store: the same RunKey (as registered: ResultStore::StoredRunKey; for
// trials registered without one, from its config, never for a task file),
// trained with this process's MuJoCo and BLAS kernels (by its provenance:
// others give other numbers; an unrecorded provenance is no match), not
// stopped by its own race limit, and not stopped by `want`'s on its
// episodes. nullopt when none is.
std::optional<std::string> SameRunDone(const ResultStore& store, const std::string& id, const TrainConfig& want);

// Copies SameRunDone's record to trial `id` (registered in the store) and
// returns the source's id; nullopt (nothing written) when there is none.
// With `exp_dir`, trials/<id>/ also gets the source's run files as hard
// links (its checkpoint, the policy later stages load, the CSV logs) and
// same_run.txt naming the source.
std::optional<std::string> TakeSameRun(ResultStore& store, const std::string& id, const TrainConfig& want,
                                       const std::string& exp_dir = "");

// The provenance a copied record gets: "same run as trial <from>; " and the
// source's (whose BLAS part still reads as the source's: util/provenance.h);
// a copy of a copy keeps the first copy's (naming the trial that trained it).
std::string SameRunProvenance(const std::string& from, const std::string& source_provenance);

}  // namespace obspace
