#pragma once
// Every stream of envs::derive_seed(seed, stream) the project draws from, in one place so that
// no two consumers of a run's seed share a stream by accident. The values are part of the
// results: changing one changes every curve that depends on it. Each built-in method owns a
// range of 100 (ILPO 1xx, BC 2xx, BCO 3xx, LAPO 4xx; the next one 5xx); a method registered from
// outside the project takes its streams from 1000 up (docs/extending.md).

#include <cstdint>

namespace ilpo::seed_streams {

// The experiment runner.
constexpr uint64_t kTrainEnv = 1;   // reset of the environment step 2 interacts with
constexpr uint64_t kEvalEnvs = 2;   // the evaluation episodes
constexpr uint64_t kReference = 3;  // the random and expert reference returns
// The random actions of evaluation episodes (schedule.eval_epsilon): each evaluation's stream is
// derive_seed(derive_seed(seed, kEvalRandomActions), interactions); the reference returns'
// derive_seed(derive_seed(0, kReference), kEvalRandomActions).
constexpr uint64_t kEvalRandomActions = 4;

// ILPO. The step-1 ensemble (ilpo/ensemble) uses kIlpoShuffle too, so that seed k of an
// ensemble sees exactly the minibatches of a single run with seed k.
constexpr uint64_t kIlpoShuffle = 101;
constexpr uint64_t kIlpoExplore = 102;
constexpr uint64_t kIlpoReplay = 103;
constexpr uint64_t kIlpoRestart = 104;  // initial weights of step-1 restarts 1, 2, ...

// Behavioral cloning.
constexpr uint64_t kBcShuffle = 201;

// BCO.
constexpr uint64_t kBcoInverseShuffle = 301;
constexpr uint64_t kBcoPolicyShuffle = 302;
constexpr uint64_t kBcoExplore = 303;

// LAPO.
constexpr uint64_t kLapoStage1Shuffle = 401;
constexpr uint64_t kLapoPolicyShuffle = 402;
constexpr uint64_t kLapoExplore = 403;
constexpr uint64_t kLapoDecoderSample = 404;

}  // namespace ilpo::seed_streams
