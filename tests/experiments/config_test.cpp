#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/input_error.h"
#include "cli_support.h"
#include "experiments/config/config_schema.h"
#include "experiments/config/config_tree.h"
#include "experiments/config/experiment_config.h"
#include "ilpo/methods/bc/bc_options.h"
#include "ilpo/methods/bco/bco_options.h"
#include "ilpo/methods/ilpo/ilpo_options.h"

using ilpo::InputError;
using ilpo::config::ConfigTree;

TEST_CASE("a config fills defaults, reads nested keys and applies --set overrides", "[config]") {
  ConfigTree tree = ConfigTree::load_string(
      "env: {name: Acrobot-v1}\nilpo:\n  epochs: 7\nseeds: [3, 4]\n", "t.yaml");
  CHECK(tree.get_string("env.name") == "Acrobot-v1");
  CHECK(tree.get_int("ilpo.epochs") == 7);
  CHECK(tree.get_int("ilpo.batch_size") == 32);  // default
  CHECK(tree.get_seeds("seeds") == std::vector<uint64_t>{3, 4});
  tree.apply_override("seeds=5");
  CHECK(tree.get_seeds("seeds") == std::vector<uint64_t>{0, 1, 2, 3, 4});
  tree.apply_override("seeds=[101,102]");
  CHECK(tree.get_seeds("seeds") == std::vector<uint64_t>{101, 102});
  tree.apply_override("ilpo.latent_actions=3");
  CHECK(tree.get_int("ilpo.latent_actions") == 3);
  tree.apply_override("env.params.max_episode_steps=100");
  CHECK(tree.get_map("env.params").at("max_episode_steps") == "100");
  const auto experiment = ilpo::config::to_experiment_config(tree, "t");
  CHECK(experiment.options<ilpo::methods::IlpoOptions>().step1_epochs == 7);
  CHECK(experiment.env.params.at("max_episode_steps") == "100");
  // The resolved YAML reads back to the same values.
  const ConfigTree again = ConfigTree::load_string(tree.to_yaml(), "resolved");
  CHECK(again.get_seeds("seeds") == std::vector<uint64_t>{101, 102});
  CHECK(again.get_int("ilpo.epochs") == 7);
  CHECK(again.get_map("env.params").at("max_episode_steps") == "100");
}

TEST_CASE("bad configs give one line naming the file, the key and what was expected", "[config]") {
  auto error_of = [](const std::string& yaml) {
    try {
      const ConfigTree tree = ConfigTree::load_string(yaml, "bad.yaml");
      ilpo::config::to_experiment_config(tree, "bad");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of("ilpo: {epoch: 3}"), Catch::Contains("bad.yaml:1") &&
                                               Catch::Contains("unknown key 'ilpo.epoch'") &&
                                               Catch::Contains("did you mean 'ilpo.epochs'"));
  CHECK_THAT(error_of("ilpo:\n  epochs: many\n"),
             Catch::Contains("bad.yaml:2") && Catch::Contains("expected an integer"));
  CHECK_THAT(error_of("ilpo: {epochs: -1}"), Catch::Contains("outside the allowed range"));
  CHECK_THAT(error_of("seeds: []"), Catch::Contains("seed list is empty"));
  CHECK_THAT(error_of("seeds: [1, -2]"), Catch::Contains("seeds must be integers >= 0"));
  CHECK_THAT(error_of("method: dagger"), Catch::Contains("expected one of"));
  CHECK_THAT(error_of("env: {name: Pong-v5}"),
             Catch::Contains("bad.yaml") && Catch::Contains("unknown environment"));
  CHECK_THAT(error_of("env: {name: CartPole-v1, params: {gravity: 3}}"),
             Catch::Contains("unknown parameter 'gravity'"));
  CHECK_THAT(error_of("demos: {generate: {noise: 1.5}}"), Catch::Contains("demos.generate.noise"));
  CHECK_THAT(error_of("ilpo: [1, 2]"), Catch::Contains("expected a map"));
  CHECK_THAT(error_of("env: {name: CartPole-v1\n"), Catch::Contains("YAML syntax error"));
  CHECK_THAT(error_of("ilpo: {normalize: maybe}"), Catch::Contains("expected true or false"));
  CHECK_THAT(error_of("seeds: [0, 3, 0]"), Catch::Contains("seed 0 appears twice"));
  CHECK_THAT(error_of("seeds: [18446744073709551616]"), Catch::Contains("seeds must be integers"));
  CHECK_THAT(error_of("ilpo:\n  epochs: 3\n  epochs: 4\n"),
             Catch::Contains("bad.yaml:3") && Catch::Contains("'epochs' appears twice"));
  CHECK_THAT(error_of("method: ilpo\n---\nmethod: bc\n"),
             Catch::Contains("bad.yaml:3") && Catch::Contains("second YAML document"));
  CHECK(error_of("method: ilpo\n---\n") == "no error");  // an empty trailing document is no config
  for (const char* name : {"../../x", "..", ".", "a/b", "a b", "x;rm"})
    CHECK_THAT(error_of(std::string("name: '") + name + "'"),
               Catch::Contains("key 'name'") && Catch::Contains("expected a run name"));
  CHECK(error_of("name: cartpole_ilpo-v1.2+x") == "no error");
  CHECK_THROWS_WITH(ilpo::config::to_experiment_config(ConfigTree(), "my config"),
                    Catch::Contains("'my config'") && Catch::Contains("set `name:`"));
  ConfigTree tree;
  CHECK_THROWS_WITH(tree.apply_override("seeds=[1,1]"), Catch::Contains("seed 1 appears twice"));
  CHECK_THROWS_WITH(tree.apply_override("ilpo.epochz=3"),
                    Catch::Contains("did you mean 'ilpo.epochs'"));
  CHECK_THROWS_WITH(tree.apply_override("seeds"), Catch::Contains("expected key=value"));
}

TEST_CASE("a config may start from a base file and override it", "[config]") {
  TempDir dir("base");
  std::filesystem::create_directories(dir.path / "paper");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.path / name) << text;
    return (dir.path / name).string();
  };
  write("root.yaml", "name: root\nilpo: {epochs: 7, lr: 0.5}\n");
  write("easy.yaml",
        "base: root.yaml\nname: easy\nseeds: 3\nenv:\n  name: CoinRun\n"
        "  params: {distribution_mode: easy, resolution: 64}\nilpo: {epochs: 5}\n");
  const std::string paper =
      write("paper/derived.yaml",
            "base: ../easy.yaml\nenv: {params: {resolution: 128}}\nsweep: {seeds: 2}\n");
  const ConfigTree tree = ConfigTree::load_file(paper, ilpo::config::SweepBlock::Extract);
  CHECK(tree.get_int("ilpo.epochs") == 5);   // the nearer base wins
  CHECK(tree.get_double("ilpo.lr") == 0.5);  // the base's base still counts
  CHECK(tree.get_seeds("seeds").size() == 3);
  CHECK(tree.get_string("name").empty());          // not inherited: named after the file
  const auto params = tree.get_map("env.params");  // entries merge, one by one
  CHECK(params.at("distribution_mode") == "easy");
  CHECK(params.at("resolution") == "128");
  CHECK(tree.sweep_block()["seeds"].as<int>() == 2);
  CHECK(tree.source() == paper);

  const auto error_of = [&](const std::string& name, const std::string& text) {
    try {
      ConfigTree::load_file(write(name, text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of("missing.yaml", "seeds: 2\nbase: nowhere.yaml\n"),
             Catch::Contains("missing.yaml:2: key 'base'") &&
                 Catch::Contains("cannot open config file") && Catch::Contains("nowhere.yaml"));
  CHECK_THAT(error_of("list.yaml", "base: [a.yaml]\n"),
             Catch::Contains("list.yaml:1: key 'base'") && Catch::Contains("expected the path"));
  write("b.yaml", "base: a.yaml\n");
  CHECK_THAT(error_of("a.yaml", "base: b.yaml\n"),
             Catch::Contains("b.yaml:1: key 'base'") && Catch::Contains("a cycle of bases"));
  // An error inside a base names the base and its line.
  write("bad_base.yaml", "seeds: 1\nilpo: {epochs: many}\n");
  CHECK_THAT(error_of("uses_bad.yaml", "base: bad_base.yaml\n"),
             Catch::Contains("bad_base.yaml:2: key 'ilpo.epochs'"));
  CHECK_THAT(
      error_of("uses_sweep.yaml", "base: paper/derived.yaml\n"),
      Catch::Contains("uses_sweep.yaml:1: key 'base'") && Catch::Contains("holds a sweep block"));
}

TEST_CASE("ilpo config show prints a config resolved through its base", "[config][cli]") {
  const auto r =
      run_ilpo("config show " + data_file("../../configs/coinrun_hard.yaml") + " --set seeds=2");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("distribution_mode: hard") &&
                           Catch::Contains("resolution: 128") && Catch::Contains("epochs: 10") &&
                           Catch::Contains("seeds: 2") && Catch::Contains("name: coinrun_hard"));
  const auto sweep = run_ilpo("config show " + data_file("../../configs/paper/coinrun_cpu.yaml"));
  CHECK(sweep.status == 0);
  CHECK_THAT(sweep.output, Catch::Contains("reset_on_misfit: true") && Catch::Contains("sweep:"));
  const auto bad = run_ilpo("config show " + data_file("../../configs/coinrun_hard.yaml") +
                            " --set ilpo.epochz=2");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.output, Catch::Contains("did you mean 'ilpo.epochs'"));
}

TEST_CASE("every shipped config loads and validates", "[config]") {
  const std::filesystem::path configs = data_file("../../configs");
  int loaded = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(configs)) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path().string());
    const ConfigTree tree =
        ConfigTree::load_file(entry.path().string(), ilpo::config::SweepBlock::Extract);
    CHECK_NOTHROW(ilpo::config::to_experiment_config(tree, entry.path().stem().string()));
    ++loaded;
  }
  CHECK(loaded >= 10);
  // The paper's CPU-sized CoinRun sweep is the CPU config plus its sweep block.
  const ConfigTree cpu = ConfigTree::load_file((configs / "coinrun_easy_cpu.yaml").string());
  const ConfigTree paper = ConfigTree::load_file((configs / "paper/coinrun_cpu.yaml").string(),
                                                 ilpo::config::SweepBlock::Extract);
  CHECK(paper.get_bool("ilpo.reset_on_misfit") == cpu.get_bool("ilpo.reset_on_misfit"));
  CHECK(paper.get_map("env.params") == cpu.get_map("env.params"));
  CHECK_FALSE(paper.sweep_block().IsNull());
}

TEST_CASE("ilpo run rejects a bad config with exit 2 and writes nothing", "[config][cli]") {
  TempDir dir("badconfig");
  const std::string config = dir.str() + "/bad.yaml";
  std::ofstream(config) << "env: {name: CartPole-v1}\nilpo: {epochs: 0}\n";
  const std::string out = dir.str() + "/results";
  const auto r = run_ilpo("run " + config + " --out " + out);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("bad.yaml") && Catch::Contains("ilpo.epochs"));
  CHECK_FALSE(std::filesystem::exists(out));
  const auto missing = run_ilpo("run " + dir.str() + "/missing.yaml --out " + out);
  CHECK(missing.status == 2);
  CHECK_THAT(missing.output, Catch::Contains("missing.yaml"));
}

TEST_CASE("a config path must be a small regular file", "[config]") {
  TempDir dir("configpath");
  auto error_of = [](const std::string& path) {
    try {
      ConfigTree::load_file(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of(dir.str()), Catch::Contains("is a directory"));
  CHECK_THAT(error_of("/dev/zero"), Catch::Contains("not a regular file"));
  const std::string fifo = dir.str() + "/fifo.yaml";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THAT(error_of(fifo), Catch::Contains("not a regular file"));  // must not block
  const std::string huge = dir.str() + "/huge.yaml";
  std::ofstream(huge) << "# " << std::string(2 << 20, 'x') << "\n";
  CHECK_THAT(error_of(huge), Catch::Contains("larger than"));
  const std::string derived = dir.str() + "/derived.yaml";
  std::ofstream(derived) << "base: " << dir.str() << "\n";
  CHECK_THAT(error_of(derived), Catch::Contains("key 'base'") && Catch::Contains("is a directory"));
  std::ofstream(derived) << "base: /proc/self/mem\n";
  CHECK_THAT(error_of(derived), Catch::Contains("key 'base'") && Catch::Contains("read error"));
  const auto r = run_ilpo("run /dev/zero --out " + dir.str() + "/out");
  CHECK(r.status == 2);
  CHECK_FALSE(std::filesystem::exists(dir.str() + "/out"));
}

TEST_CASE("docs/config.md is the generated key table", "[config][docs]") {
  std::ifstream in(std::string(ILPO_TEST_DATA_DIR) + "/../../docs/config.md");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  INFO("regenerate with: build/ilpo config describe --markdown > docs/config.md");
  CHECK(text.str() == ilpo::config::describe_schema(true));
}

TEST_CASE("bc and bco keys fill their options, and only the chosen method's are validated",
          "[config][bc][bco]") {
  auto experiment = [](const std::string& yaml) {
    return ilpo::config::to_experiment_config(ConfigTree::load_string(yaml, "m.yaml"), "m");
  };
  const auto bco = experiment(
      "method: bco\nthreads: 2\nbco: {steps_per_iteration: 7, pre_interactions: 11, "
      "inverse_updates: 3, policy_updates: 4, lr: 0.01, epsilon: 0.5, normalize: false}\n");
  const auto& bco_options = bco.options<ilpo::methods::BcoOptions>();
  CHECK(bco_options.steps_per_iteration == 7);
  CHECK(bco_options.pre_interactions == 11);
  CHECK(bco_options.inverse_updates == 3);
  CHECK(bco_options.policy_updates == 4);
  CHECK(bco_options.adam.lr == 0.01);
  CHECK(bco_options.epsilon == 0.5);
  CHECK_FALSE(bco_options.normalize);
  CHECK(bco_options.threads == 2);
  const auto bc = experiment("method: bc\nbc: {epochs: 4, batch_size: 64, lr: 0.001}\n");
  const auto& bc_options = bc.options<ilpo::methods::BcOptions>();
  CHECK(bc_options.epochs == 4);
  CHECK(bc_options.batch_size == 64);
  CHECK(bc_options.adam.lr == 0.001);
  CHECK(bc_options.adam.beta1 == 0.5);
  // A zero learning rate passes the key's range but not BCO's own check, and only matters when
  // BCO runs.
  CHECK_THROWS_WITH(experiment("method: bco\nbco: {lr: 0}\n"),
                    Catch::Contains("m.yaml") && Catch::Contains("bco") &&
                        Catch::Contains("lr must be positive"));
  CHECK_NOTHROW(experiment("method: random\nbco: {lr: 0}\nbc: {lr: 0}\n"));
  CHECK_THROWS_WITH(experiment("bco: {steps_per_iteration: 0}"),
                    Catch::Contains("bco.steps_per_iteration"));
}

namespace {

/// The value of `column` in the last row of a curves.csv.
double last_value(const std::string& csv_path, const std::string& column) {
  std::ifstream in(csv_path);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line)) last = line;
  auto split = [](const std::string& text) {
    std::vector<std::string> cells;
    std::stringstream s(text);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    return cells;
  };
  const auto names = split(header), values = split(last);
  for (size_t i = 0; i < names.size() && i < values.size(); ++i)
    if (names[i] == column) return std::stod(values[i]);
  FAIL("no column " << column << " in " << csv_path);
  return 0.0;
}

}  // namespace

TEST_CASE("ilpo run drives bco for exactly the interaction budget and bc offline",
          "[config][cli][bc][bco]") {
  TempDir dir("baselines");
  const std::string common = "--set demos.generate.steps=2000 --set demos.cache_dir=" + dir.str() +
                             "/demos --set schedule.eval_every=40 " +
                             "--set schedule.eval_episodes=2 --set schedule.interactions=120 ";
  const auto bco = run_ilpo(
      "run --set method=bco --set bco.inverse_updates=20 "
      "--set bco.policy_updates=20 --set bco.pre_interactions=40 "
      "--set bco.steps_per_iteration=20 " +
      common + "--out " + dir.str() + "/bco");
  INFO(bco.output);
  REQUIRE(bco.status == 0);
  const std::string bco_curve = dir.str() + "/bco/curves.csv";
  CHECK(last_value(bco_curve, "interactions") == 120);
  CHECK(last_value(bco_curve, "bco_interactions") == 120);
  CHECK(last_value(bco_curve, "bco_iterations") == 1 + (120 - 40) / 20);
  CHECK(std::filesystem::is_regular_file(dir.str() + "/bco/seed_0/bco.pt"));

  const auto bc =
      run_ilpo("run --set method=bc --set bc.epochs=1 " + common + "--out " + dir.str() + "/bc");
  INFO(bc.output);
  REQUIRE(bc.status == 0);
  const std::string bc_curve = dir.str() + "/bc/curves.csv";
  CHECK(last_value(bc_curve, "interactions") == 120);  // flat curve over the same x-axis
  CHECK(last_value(bc_curve, "bc_epochs") == 1);
  CHECK(std::filesystem::is_regular_file(dir.str() + "/bc/seed_0/bc.pt"));
}

TEST_CASE("the evaluation protocol keys: validated, and a capped evaluation in a run",
          "[config][cli][eval]") {
  TempDir dir("evalprotocol");
  // Out of range: exit 2, one line naming the key, nothing written.
  for (const std::string& bad :
       {std::string("schedule.eval_epsilon=1.5"), std::string("schedule.eval_epsilon=-0.1"),
        std::string("schedule.eval_max_steps=-1")}) {
    const std::string out = dir.str() + "/bad";
    const auto r = run_ilpo("run --set method=expert --set " + bad + " --out " + out);
    INFO(bad << ": " << r.output);
    CHECK(r.status == 2);
    const std::string key = bad.substr(0, bad.find('='));
    CHECK_THAT(r.output, Catch::Contains("'" + key + "'"));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(out));
  }
  // The CartPole expert lasts the env's 500 steps; evaluation episodes capped at 37 return 37,
  // and so does the expert reference the score is anchored to.
  const std::string out = dir.str() + "/capped";
  const auto r = run_ilpo(
      "run --set method=expert --set schedule.eval_max_steps=37 --set "
      "schedule.eval_episodes=3 --set schedule.interactions=100 --out " +
      out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::ifstream curves(out + "/curves.csv");
  std::string header, line;
  std::getline(curves, header);
  int rows = 0;
  while (std::getline(curves, line)) {
    ++rows;
    CHECK_THAT(line, Catch::Contains(",37,0,3,"));  // return_mean 37, std 0, 3 episodes
  }
  CHECK(rows == 3);
  CHECK_THAT(header, Catch::Contains("return_mean,return_std,episodes"));
  std::ifstream summary(out + "/summary.csv");
  std::getline(summary, header);
  std::getline(summary, line);
  CHECK_THAT(header, Catch::Contains(",expert_return,"));
  CHECK_THAT(line, Catch::StartsWith("CartPole-v1,expert,0,37,37,0,37,"));  // expert_return 37
}
