#include "ilpo/eval/greedy_eval.h"

#include <cmath>
#include <stdexcept>

#include "base/input_error.h"

namespace ilpo::eval {

GreedyEvalResult summarize_returns(std::vector<double> returns, std::vector<int> lengths) {
  GreedyEvalResult r;
  r.episodes = static_cast<int>(returns.size());
  if (!returns.empty()) {
    double sum = 0.0;
    for (double x : returns) sum += x;
    r.mean = sum / static_cast<double>(returns.size());
    double sq = 0.0;
    for (double x : returns) sq += (x - r.mean) * (x - r.mean);
    r.std = std::sqrt(sq / static_cast<double>(returns.size()));
  }
  r.returns = std::move(returns);
  r.lengths = std::move(lengths);
  return r;
}

GreedyEvalResult evaluate_greedy(methods::Method& method, const envs::VectorEnv::Factory& make_env,
                                 const GreedyEvalOptions& options) {
  if (options.episodes < 1)
    throw InputError("evaluation: episodes must be at least 1, got " +
                     std::to_string(options.episodes));
  envs::VectorEnvOptions vo;
  vo.num_envs = options.episodes;
  vo.num_threads = options.num_threads;
  envs::VectorEnv envs(make_env, vo);
  envs.reset(options.seed);
  const int n = envs.size();
  const int limit = envs.spec().max_episode_steps;
  std::vector<double> returns(static_cast<size_t>(n), 0.0);
  std::vector<int> lengths(static_cast<size_t>(n), 0);
  std::vector<uint8_t> finished(static_cast<size_t>(n), 0);
  std::vector<int> actions(static_cast<size_t>(n), 0);
  int remaining = n;
  for (int t = 1; remaining > 0; ++t) {
    if (limit > 0 && t > limit)
      throw std::logic_error("evaluation: " + envs.spec().name + " ran past its time limit of " +
                             std::to_string(limit) + " steps");
    method.act_greedy(envs, actions);
    envs.step(actions);
    for (int i = 0; i < n; ++i) {
      if (finished[static_cast<size_t>(i)] || !envs.done(i)) continue;
      finished[static_cast<size_t>(i)] = 1;
      returns[static_cast<size_t>(i)] = envs.episode_return(i);
      lengths[static_cast<size_t>(i)] = envs.episode_length(i);
      --remaining;
    }
  }
  return summarize_returns(std::move(returns), std::move(lengths));
}

}  // namespace ilpo::eval
