// Demonstration collection: totals, the noise rate, the recorded clean return, and `ilpo collect`.
#include <sys/wait.h>

#include <catch2/catch.hpp>

#include "ilpo/data/collect.h"
#include "test_support.h"

using namespace ilpo;
using namespace ilpo::data;
using namespace ilpo::data::testing;

TEST_CASE("collect records noisy CartPole demonstrations with provenance", "[data]") {
  TempDir tmp;
  const std::string dir = tmp / "demos";
  CollectOptions options;
  options.steps = 600;
  options.noise = 0.25;
  options.seed = 7;
  std::vector<std::pair<int64_t, int64_t>> calls;
  const CollectSummary s = collect_demonstrations(
      "CartPole-v1", {}, "scripted", options, dir, false,
      [&](int64_t steps, int64_t episodes) { calls.emplace_back(steps, episodes); });

  const DemoDataset ds = DemoDataset::load(dir);
  CHECK(s.steps >= 600);
  CHECK(s.steps - ds.episodes().back().length() < 600);  // whole episodes, the last not cut
  CHECK(ds.metadata().total_steps == s.steps);
  CHECK(ds.metadata().total_episodes == s.episodes);
  REQUIRE(calls.size() == static_cast<size_t>(s.episodes));
  CHECK(calls.back() == std::make_pair(s.steps, s.episodes));
  CHECK(tmp.entries() == std::vector<std::string>{"demos"});

  // The noise draws replace about a quarter of the expert's actions...
  const double drawn = static_cast<double>(s.random_actions) / static_cast<double>(s.steps);
  CHECK(drawn > 0.18);
  CHECK(drawn < 0.32);

  // ...and replaying each episode from its seed shows the recorded actions differ from the
  // expert's where a draw picked the other action: noise * (1 - 1/2) = 12.5% on CartPole.
  auto env = envs::make_env("CartPole-v1");
  auto expert = envs::make_expert("scripted", env->spec());
  int64_t differing = 0;
  for (size_t k = 0; k < ds.episodes().size(); ++k) {
    const Episode& ep = ds.episodes()[k];
    envs::Observation obs = env->reset(options.seed + k);
    expert->begin_episode();
    REQUIRE(std::equal(obs.values.begin(), obs.values.end(), ep.observations.begin()));
    for (int64_t t = 0; t < ep.length(); ++t) {
      const int64_t recorded = ep.actions[static_cast<size_t>(t)];
      differing += expert->act(*env, obs) != recorded;
      envs::StepResult r = env->step(static_cast<int>(recorded));
      REQUIRE(std::equal(r.observation.values.begin(), r.observation.values.end(),
                         ep.observations.begin() + 4 * (t + 1)));
      CHECK(r.reward == ep.rewards[static_cast<size_t>(t)]);
      obs = r.observation;
    }
  }
  const double differ = static_cast<double>(differing) / static_cast<double>(s.steps);
  CHECK(differ > 0.06);
  CHECK(differ < 0.20);
  CHECK(differing <= s.random_actions);

  // The clean return is the noise-free expert's, over seeds disjoint from the data's.
  double clean = 0.0;
  for (int k = 0; k < 20; ++k) {
    envs::Observation obs = env->reset(options.seed + 1'000'000 + k);
    expert->begin_episode();
    while (true) {
      envs::StepResult r = env->step(expert->act(*env, obs));
      clean += r.reward;
      if (r.terminated || r.truncated) break;
      obs = r.observation;
    }
  }
  const DatasetProvenance& p = ds.metadata().provenance;
  REQUIRE(p.expert_clean_return.has_value());
  CHECK(*p.expert_clean_return == Approx(clean / 20));
  CHECK(s.clean_return == *p.expert_clean_return);
  CHECK(s.clean_return > s.mean_return);  // the noise costs return
  CHECK(p.expert == "scripted");
  CHECK(p.noise == 0.25);
  CHECK(p.seed == 7);
  CHECK(p.dataset_id == "ilpo/cartpole-scripted-noise25-seed7-v0");
  CHECK(s.std_return >= 0.0);
}

TEST_CASE("collect rejects bad options before writing anything", "[data]") {
  TempDir tmp;
  const std::string dir = tmp / "demos";
  CollectOptions options;
  options.steps = 50;
  options.clean_eval_episodes = 0;
  CHECK_THROWS_AS(collect_demonstrations("NoSuchEnv-v0", {}, "scripted", options, dir, false),
                  InputError);
  CHECK_THROWS_AS(collect_demonstrations("CartPole-v1", {}, "oracle", options, dir, false),
                  InputError);
  CHECK_THROWS_AS(
      collect_demonstrations("CartPole-v1", {{"bogus", "1"}}, "scripted", options, dir, false),
      InputError);
  CollectOptions bad = options;
  bad.noise = 1.5;
  CHECK_THROWS_AS(collect_demonstrations("CartPole-v1", {}, "scripted", bad, dir, false),
                  InputError);
  bad = options;
  bad.steps = 0;
  CHECK_THROWS_AS(collect_demonstrations("CartPole-v1", {}, "scripted", bad, dir, false),
                  InputError);
  CHECK(tmp.entries().empty());

  const CollectSummary s =
      collect_demonstrations("CartPole-v1", {}, "scripted", options, dir, false);
  CHECK(s.clean_episodes == 0);
  CHECK_FALSE(DemoDataset::load(dir).metadata().provenance.expert_clean_return.has_value());
  CHECK_THROWS_WITH(collect_demonstrations("CartPole-v1", {}, "scripted", options, dir, false),
                    Catch::Contains("exists; pass --overwrite"));
}

TEST_CASE("ilpo collect writes a dataset and reports bad input in one line", "[data][cli]") {
  if (!fs::exists(ILPO_BINARY)) ILPO_SKIP(ILPO_BINARY " is not built (build the ilpo target)");
  TempDir tmp;
  const std::string dir = tmp / "cli";
  const std::string log = tmp / "log";
  const std::string base = std::string(ILPO_BINARY) +
                           " collect --env CartPole-v1 --env-param max_episode_steps=50 --steps 120"
                           " --seed 3 --clean-episodes 2 --out " +
                           shell_quote(dir);
  auto read = [&] {
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  REQUIRE(std::system((base + " >" + log + " 2>&1").c_str()) == 0);
  const std::string out = read();
  INFO(out);
  CHECK_THAT(out, Catch::Contains("episodes") && Catch::Contains("clean return"));
  const DemoDataset ds = DemoDataset::load(dir);
  CHECK(ds.metadata().env_spec.max_episode_steps == 50);
  CHECK(ds.metadata().provenance.env_params == envs::EnvParams{{"max_episode_steps", "50"}});

  const int status = std::system((base + " >" + log + " 2>&1").c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  CHECK(read() == "ilpo: error: " + dir + " exists; pass --overwrite\n");
  CHECK(std::system((base + " --overwrite >" + log + " 2>&1").c_str()) == 0);
}
