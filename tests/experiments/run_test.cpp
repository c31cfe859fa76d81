#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "cli_support.h"
#include "experiments/runner/learning_curve.h"

namespace {
std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}
}  // namespace

TEST_CASE("ilpo run writes the resolved config, learning curves and summaries", "[run][cli]") {
  TempDir dir("run");
  const std::string out = dir.str() + "/out";
  // random and expert need no demonstrations; their curves are flat over the same x-axis.
  const auto r = run_ilpo(
      "run --set method=random --set seeds=[3,4] --set schedule.interactions=100 "
      "--set schedule.eval_every=50 --set schedule.eval_episodes=4 --out " +
      out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const auto curve = read_lines(out + "/curves.csv");
  REQUIRE(curve.size() == 1 + 2 * 3);  // header + 2 seeds x interactions {0, 50, 100}
  CHECK(curve[0].rfind("env,method,seed,interactions,return_mean,return_std,episodes,wall_seconds",
                       0) == 0);
  CHECK(curve[1].rfind("CartPole-v1,random,3,0,", 0) == 0);
  CHECK(curve[6].rfind("CartPole-v1,random,4,100,", 0) == 0);
  CHECK(read_lines(out + "/summary.csv").size() == 3);
  const auto config = read_lines(out + "/config.yaml");
  CHECK(std::find(config.begin(), config.end(), "method: random") != config.end());
  CHECK_THAT(r.output, Catch::Contains("never reached") || Catch::Contains("reached after"));
  // Where the time went, by phase (experiments/runner/phase_times.h), written as the run ends.
  std::ifstream record(out + "/run.json");
  std::stringstream text;
  text << record.rdbuf();
  CHECK_THAT(text.str(),
             Catch::Contains("\"phase_seconds\"") && Catch::Contains("\"evaluation\"") &&
                 Catch::Contains("\"reference_returns\"") && Catch::Contains("\"writing\""));
}

TEST_CASE("the expert method returns the expert's return in the curve", "[run][cli]") {
  TempDir dir("expert");
  const auto r = run_ilpo(
      "run --set method=expert --set schedule.interactions=0 --set schedule.eval_episodes=5 "
      "--out " +
      dir.str());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const auto curve = read_lines(dir.str() + "/curves.csv");
  REQUIRE(curve.size() == 2);
  CHECK(curve[1].rfind("CartPole-v1,expert,0,0,500,0,5,", 0) == 0);
}

TEST_CASE("an ILPO run saves checkpoints that ilpo eval loads and plays", "[run][cli][eval]") {
  TempDir dir("ilpo");
  const std::string out = dir.str() + "/out";
  const auto r = run_ilpo(
      "run --set ilpo.epochs=1 --set demos.generate.steps=2000 --set demos.cache_dir=" + dir.str() +
      "/demos --set schedule.interactions=100 --set schedule.eval_episodes=2 --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(std::filesystem::exists(out + "/seed_0/ilpo_step1.pt"));
  CHECK(std::filesystem::exists(out + "/seed_0/ilpo_step2.pt"));
  const auto e = run_ilpo("eval " + out + "/seed_0 --env CartPole-v1 --episodes 3");
  INFO(e.output);
  CHECK(e.status == 0);
  CHECK_THAT(e.output, Catch::Contains("over 3 episodes"));
  // Under a run's other protocol: episodes capped at 7 steps (CartPole's return is its length),
  // half the actions random.
  const auto capped = run_ilpo(
      "eval " + out + "/seed_0 --env CartPole-v1 --episodes 3 --epsilon 0.5 --max-steps 7");
  INFO(capped.output);
  CHECK(capped.status == 0);
  CHECK_THAT(capped.output, Catch::Contains("random actions 0.5, step cap 7"));
  const size_t at = capped.output.find(": return ");
  REQUIRE(at != std::string::npos);
  CHECK(std::stod(capped.output.substr(at + 9)) <= 7.0);
  const auto wrong = run_ilpo("eval " + out + "/seed_0 --env Acrobot-v1 --episodes 3");
  CHECK(wrong.status == 2);
  const auto missing = run_ilpo("eval " + dir.str() + "/nothing.pt --env CartPole-v1");
  CHECK(missing.status == 2);
  CHECK_THAT(missing.output, Catch::Contains("nothing.pt"));
}

TEST_CASE("shorter training episodes and the outcome memory reach the run and its checkpoint",
          "[run][cli][eval]") {
  TempDir dir("memory");
  const std::string out = dir.str() + "/out";
  // CartPole cannot fall within 5 steps of its start, so 100 interactions are 20 episodes.
  const auto r = run_ilpo(
      "run --set ilpo.epochs=1 --set demos.generate.steps=2000 --set demos.cache_dir=" + dir.str() +
      "/demos --set schedule.interactions=100 --set schedule.train_episode_steps=5 --set "
      "ilpo.outcome_memory=true --set schedule.eval_episodes=2 --out " +
      out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("online-phase episodes ended: 20"));
  CHECK_THAT(r.output, Catch::Contains("outcome memory, good fit <="));
  const auto e = run_ilpo("eval " + out + "/seed_0 --env CartPole-v1 --episodes 2");
  INFO(e.output);
  CHECK(e.status == 0);
  // Without validation demonstrations the memory has no thresholds: one line, exit 2, before
  // step 1 trains.
  const auto bad = run_ilpo(
      "run --set ilpo.epochs=1 --set demos.generate.steps=2000 --set "
      "demos.cache_dir=" +
      dir.str() +
      "/demos --set "
      "demos.validation_fraction=0 --set ilpo.outcome_memory=true --out " +
      dir.str() + "/bad");
  INFO(bad.output);
  CHECK(bad.status == 2);
  CHECK_THAT(bad.output, Catch::Contains("ilpo.outcome_memory: needs validation demonstrations"));
  CHECK_THAT(bad.output, !Catch::Contains("epoch 1/1"));
}

TEST_CASE("schedule.reset_at_eval ends the training episode at every evaluation", "[run][cli]") {
  TempDir dir("reset_at_eval");
  // CartPole cannot fall within 4 steps of its start, so 100 interactions in 4-step episodes
  // are 25 episodes. Resetting at the evaluations at 10, 20, ..., 90 (not at 0, nothing has
  // happened, nor at 100, the run is over) ends each 10-step block after 4, 8 and 10 steps:
  // 9 blocks of 3 endings, then 2 in the last block, 29 in all.
  const auto episodes = [&](bool reset) {
    const auto r = run_ilpo(
        "run --set ilpo.epochs=1 --set demos.generate.steps=2000 --set demos.cache_dir=" +
        dir.str() +
        "/demos --set schedule.interactions=100 --set schedule.eval_every=10 --set "
        "schedule.eval_episodes=1 --set schedule.train_episode_steps=4 --set "
        "schedule.reset_at_eval=" +
        std::string(reset ? "true" : "false") + " --out " + dir.str() + (reset ? "/on" : "/off"));
    INFO(r.output);
    REQUIRE(r.status == 0);
    const std::string key = "online-phase episodes ended: ";
    const auto at = r.output.find(key);
    REQUIRE(at != std::string::npos);
    return std::stoi(r.output.substr(at + key.size()));
  };
  CHECK(episodes(false) == 25);
  CHECK(episodes(true) == 29);
}

TEST_CASE("the runner ends a training episode when reset_on_misfit asks", "[run][cli]") {
  TempDir dir("reset");
  const std::string out = dir.str() + "/out";
  // As above, 100 interactions in 5-step episodes are 20 episodes; each reset shortens one.
  const auto r = run_ilpo(
      "run --set ilpo.epochs=1 --set demos.generate.steps=2000 --set demos.cache_dir=" + dir.str() +
      "/demos --set schedule.interactions=100 --set schedule.train_episode_steps=5 --set "
      "ilpo.outcome_memory=true --set ilpo.reset_on_misfit=true --set schedule.eval_episodes=2 "
      "--out " +
      out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string key = "online-phase episodes ended: ";
  const auto at = r.output.find(key);
  REQUIRE(at != std::string::npos);
  const int episodes = std::stoi(r.output.substr(at + key.size()));
  // The final row's step2_misfit_resets column.
  const auto curve = read_lines(out + "/curves.csv");
  std::vector<std::string> header, last;
  for (const auto* row : {&curve.front(), &curve.back()}) {
    std::stringstream cells(*row);
    auto& into = row == &curve.front() ? header : last;
    for (std::string cell; std::getline(cells, cell, ',');) into.push_back(cell);
  }
  const auto column = std::find(header.begin(), header.end(), "step2_misfit_resets");
  REQUIRE(column != header.end());
  const int resets = std::stoi(last.at(static_cast<size_t>(column - header.begin())));
  CHECK(resets > 0);
  CHECK(episodes > 20);
  CHECK(episodes <= 20 + resets);
}

TEST_CASE("an env without the named expert gets no score and no expert claim", "[run][cli]") {
  TempDir dir("noexpert");
  const auto r = run_ilpo(
      "run --set env.name=CoinRun --set env.params.resolution=64 --set method=random "
      "--set schedule.interactions=0 --set schedule.eval_episodes=2 --out " +
      dir.str());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("no expert return to compare with"));
  CHECK_THAT(r.output, !Catch::Contains("reached after"));
  const auto summary = read_lines(dir.str() + "/summary.csv");
  REQUIRE(summary.size() == 2);
  CHECK(summary[1].find(",-1,nan,") != std::string::npos);  // interactions_to_expert, expert_return
}

TEST_CASE("schedule.greedy_eval_episodes adds the greedy protocol beside the run's own",
          "[run][cli]") {
  TempDir dir("greedy_eval");
  // The expert under the authors' protocol (random actions, a 100-step cap) scores below the
  // cap; the same evaluations' greedy copies play the env's whole 500 steps.
  const std::string run =
      "run --set method=expert --set schedule.interactions=0 --set schedule.eval_episodes=4 "
      "--set schedule.eval_epsilon=0.5 --set schedule.eval_max_steps=100 --out ";
  const auto with = run_ilpo(run + dir.str() + "/with --set schedule.greedy_eval_episodes=3");
  const auto without = run_ilpo(run + dir.str() + "/without");
  INFO(with.output << without.output);
  REQUIRE(with.status == 0);
  REQUIRE(without.status == 0);
  const auto curve = read_lines(dir.str() + "/with/curves.csv");
  REQUIRE(curve.size() == 2);
  const auto header = ilpo::runner::split_csv_fields(curve[0]);
  const auto fields = ilpo::runner::split_csv_fields(curve[1]);
  const auto column = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    REQUIRE(at != header.end());
    return std::stod(fields[static_cast<size_t>(at - header.begin())]);
  };
  CHECK(column("return_mean") <= 100.0);
  CHECK(column("greedy_return_mean") == 500.0);
  CHECK(column("greedy_return_std") == 0.0);
  // The run's own protocol is the same with or without the second one.
  const auto plain_curve = read_lines(dir.str() + "/without/curves.csv");
  REQUIRE(plain_curve.size() == 2);
  const auto plain = ilpo::runner::split_csv_fields(plain_curve[1]);
  CHECK(plain[4] == fields[4]);  // return_mean
  CHECK(plain[5] == fields[5]);  // return_std
  CHECK_THAT(plain_curve[0], !Catch::Contains("greedy_return_mean"));
  // A run whose own protocol is the greedy one reports it in both columns.
  const auto same = run_ilpo(
      "run --set method=expert --set schedule.interactions=0 --set schedule.eval_episodes=3 "
      "--set schedule.greedy_eval_episodes=3 --out " +
      dir.str() + "/same");
  INFO(same.output);
  REQUIRE(same.status == 0);
  const auto same_curve = read_lines(dir.str() + "/same/curves.csv");
  REQUIRE(same_curve.size() == 2);
  CHECK_THAT(same_curve[1], Catch::Contains(",500,0,3,"));
  CHECK_THAT(same_curve[1], Catch::EndsWith(",500,0"));
}
