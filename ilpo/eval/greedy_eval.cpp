#include "ilpo/eval/greedy_eval.h"

#include <cmath>
#include <stdexcept>

#include "base/input_error.h"
#include "envs/random.h"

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
  if (!(options.epsilon >= 0.0 && options.epsilon <= 1.0))
    throw InputError("evaluation: epsilon must be in [0, 1], got " +
                     std::to_string(options.epsilon));
  if (options.max_steps < 0)
    throw InputError("evaluation: max_steps must be 0 (the env's limit) or more, got " +
                     std::to_string(options.max_steps));
  envs::VectorEnvOptions vo;
  vo.num_envs = options.episodes;
  vo.num_threads = options.num_threads;
  envs::VectorEnv envs(make_env, vo);
  envs.reset(options.seed);
  const int n = envs.size();
  const int num_actions = envs.spec().num_actions;
  const int limit = envs.spec().max_episode_steps;
  envs::Rng random_actions(options.epsilon_seed);
  std::vector<double> returns(static_cast<size_t>(n), 0.0);
  std::vector<double> running(static_cast<size_t>(n), 0.0);  // of the counted, unfinished copies
  std::vector<int> lengths(static_cast<size_t>(n), 0);
  std::vector<uint8_t> finished(static_cast<size_t>(n), 0);
  std::vector<int> actions(static_cast<size_t>(n), 0);
  int64_t decisions = 0, randomized = 0;
  int remaining = n;
  for (int t = 1; remaining > 0; ++t) {
    if (limit > 0 && t > limit)
      throw std::logic_error("evaluation: " + envs.spec().name + " ran past its time limit of " +
                             std::to_string(limit) + " steps");
    method.act_greedy(envs, actions);
    decisions += remaining;
    // ε > 0 only: at ε = 0 nothing is drawn, so the evaluation is exactly the greedy one. Every
    // copy draws, counted or not, so copy i's draws do not depend on when the others end.
    if (options.epsilon > 0.0)
      for (int i = 0; i < n; ++i) {
        if (!random_actions.bernoulli(options.epsilon)) continue;
        actions[static_cast<size_t>(i)] = random_actions.uniform_int(num_actions);
        randomized += !finished[static_cast<size_t>(i)];
      }
    envs.step(actions);
    for (int i = 0; i < n; ++i) {
      if (finished[static_cast<size_t>(i)]) continue;
      if (!envs.done(i)) {
        running[static_cast<size_t>(i)] += envs.rewards()[static_cast<size_t>(i)];
        if (options.max_steps > 0 && t >= options.max_steps) {
          // Truncated by the evaluation's own limit: the return so far counts.
          finished[static_cast<size_t>(i)] = 1;
          returns[static_cast<size_t>(i)] = running[static_cast<size_t>(i)];
          lengths[static_cast<size_t>(i)] = t;
          --remaining;
        }
        continue;
      }
      finished[static_cast<size_t>(i)] = 1;
      returns[static_cast<size_t>(i)] = envs.episode_return(i);
      lengths[static_cast<size_t>(i)] = envs.episode_length(i);
      --remaining;
    }
  }
  GreedyEvalResult result = summarize_returns(std::move(returns), std::move(lengths));
  result.decisions = decisions;
  result.random_actions = randomized;
  return result;
}

}  // namespace ilpo::eval
