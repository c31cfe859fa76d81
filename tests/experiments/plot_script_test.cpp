// scripts/plot_curves.py, run headless on a small real curves CSV (three methods, three seeds).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/cli_support.h"
#include "test_environment.h"

namespace {

CommandResult plot(const std::string& args) {
  const std::string script = std::string(ILPO_TEST_DATA_DIR) + "/../../scripts/plot_curves.py";
  return run_shell(test_python() + " " + script + " " + args);
}

std::string read_prefix(const std::filesystem::path& path, size_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string data(bytes, '\0');
  in.read(data.data(), static_cast<std::streamsize>(bytes));
  data.resize(static_cast<size_t>(in.gcount()));
  return data;
}

}  // namespace

TEST_CASE("plot_curves.py draws a PNG from a curves CSV without a display", "[plot]") {
  if (!python_has("matplotlib"))
    ILPO_SKIP(test_python() << " cannot import matplotlib (python3-matplotlib)");
  TempDir dir("plot");
  const auto png = dir.path / "fig.png";
  ::unsetenv("DISPLAY");
  const auto r = plot(data_file("sweep_curves_small.csv") + " --out " + png.string() + " --score");
  INFO(r.output);
  REQUIRE(r.status == 0);
  REQUIRE(std::filesystem::exists(png));
  CHECK(std::filesystem::file_size(png) > 10000);  // a real figure, not an empty canvas
  CHECK(read_prefix(png, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  // Only the figure: no temporary file left beside it.
  CHECK(std::distance(std::filesystem::directory_iterator(dir.path),
                      std::filesystem::directory_iterator()) == 1);
}

TEST_CASE("plot_curves.py rejects a file that is not a curves CSV with exit 2 and no output",
          "[plot]") {
  if (!python_has("matplotlib"))
    ILPO_SKIP(test_python() << " cannot import matplotlib (python3-matplotlib)");
  TempDir dir("plot-bad");
  const auto png = dir.path / "fig.png";
  const auto r = plot(data_file("golden_README.md") + " --out " + png.string());
  CHECK(r.status == 2);
  CHECK(r.output.find("golden_README.md: missing column") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(png));

  const auto unknown = plot(data_file("sweep_curves_small.csv") + " --out " + png.string() +
                            " --group-by ilpo.latent_actions");
  CHECK(unknown.status == 2);
  CHECK(unknown.output.find("ilpo.latent_actions") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(png));
}

TEST_CASE("coinrun_original_table.py: both protocols' final returns per level and row, and keep",
          "[plot][coinrun]") {
  TempDir dir("coinrun-table");
  const std::string header =
      "run,ilpo.act,ilpo.outcome_memory,ilpo.reset_on_misfit,schedule.train_episode_steps,env,"
      "method,seed,interactions,return_mean,return_std,episodes,step1_val_label_agreement,"
      "step1_val_label_chance,greedy_return_mean\n";
  // Two step-2 seeds of the paper's row and of the planner on the easy level; the final
  // evaluation (interactions 20) is the one that counts, for each protocol's column.
  const auto write_sweep = [&](int seed, bool with_unknown_row) {
    const auto sweep = dir.path / "out" / "rows" / "2" / ("s" + std::to_string(seed));
    std::filesystem::create_directories(sweep);
    const std::string s = std::to_string(seed);
    const std::string paper = "CoinRun__ilpo__act-argmax_latent__s" + s;
    std::ofstream curves(sweep / "curves.csv");
    curves << header << paper << ",argmax_latent,,,,CoinRun,ilpo," << s << ",0,0,0,10,0.7,0.7,0\n"
           << paper << ",argmax_latent,,,,CoinRun,ilpo," << s << ",20," << (seed == 0 ? "4" : "8")
           << ",0,10," << (seed == 0 ? "0.8" : "0.7") << ",0.7," << (seed == 0 ? "10" : "0") << "\n"
           << "CoinRun__expert__s" << s << ",,,,,CoinRun,expert," << s << ",20,10,0,10,,,10\n";
    if (with_unknown_row)
      curves << "CoinRun__ilpo__act-marginal__outcome_memory-true__s" << s
             << ",marginal,true,,,CoinRun,ilpo," << s << ",20,5,0,10,,,5\n";
    for (const std::string& run : {paper, "CoinRun__expert__s" + s}) {
      std::filesystem::create_directories(sweep / "runs" / run);
      std::ofstream(sweep / "runs" / run / "sweep_run.json")
          << "{\"status\": \"" << (seed == 1 && run == paper ? "failed" : "ok")
          << "\", \"seconds\": 120}";
    }
    std::ofstream(sweep / "sweep.yaml")
        << "sweep:\n  seeds: [" << s << "]\n  cases:\n    - {method: ilpo}\n"
        << "    - {method: expert}\n";
  };
  write_sweep(0, true);
  write_sweep(1, false);
  // Step-1 sweeps of two models, both levels: step 1's diagnostics come from these, once per
  // model. Model 1's run predates the information column.
  const auto write_step1 = [&](int model, const std::string& agreement,
                               const std::string& information) {
    const auto sweep = dir.path / "out" / "step1" / ("m" + std::to_string(model));
    const std::string m = std::to_string(model);
    const std::string easy = "CoinRun__ilpo__start_level-2__s" + m;
    const std::string hard = "CoinRun__ilpo__start_level-2973__s" + m;
    for (const std::string& run : {easy, hard}) {
      std::filesystem::create_directories(sweep / "runs" / run);
      std::ofstream(sweep / "runs" / run / "sweep_run.json")
          << "{\"status\": \"ok\", \"seconds\": 300}";
    }
    std::ofstream(sweep / "curves.csv")
        << "run,env.params.start_level,env,method,seed,interactions,return_mean,step1_val_label_"
           "agreement,"
        << "step1_val_label_chance,step1_val_label_information\n"
        << easy << ",2,CoinRun,ilpo," << m << ",0,0," << agreement << ",0.7," << information << "\n"
        << hard << ",2973,CoinRun,ilpo," << m << ",0,0,0.6,0.6,\n";
    std::ofstream(sweep / "sweep.yaml")
        << "sweep:\n  seeds: [" << m << "]\n  grid: {env.params.start_level: [2, 2973]}\n";
  };
  write_step1(0, "0.8", "0.25");
  write_step1(1, "0.7", "");
  const std::string script =
      std::string(ILPO_TEST_DATA_DIR) + "/../../scripts/coinrun_original_table.py";
  const std::string out = (dir.path / "out").string();
  const auto r = run_shell(test_python() + " " + script + " " + out);
  INFO(r.output);
  // A run that is none of the table's rows (marginal + memory, no such case) is refused.
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("is none of the table's rows"));
  write_sweep(0, false);
  // A sweep still running (its header written, no run finished) is left out, and said so.
  const auto running = dir.path / "out" / "rows" / "2973" / "s0";
  std::filesystem::create_directories(running);
  std::ofstream(running / "curves.csv") << "run,ilpo.act\n";
  // Step 1's ceiling, as scripts/coinrun_original_oracle.py writes it, for two models.
  const auto oracle_dir = dir.path / "out" / "oracle" / "2";
  std::filesystem::create_directories(oracle_dir);
  std::ofstream(oracle_dir / "m0.txt")
      << "# step1/m0/runs/x/seed_0/ilpo_step1.pt on CoinRun start_level=2, at most 200 steps\n"
      << "oracle (expected): return 10 after 22 steps (terminated)\nactions: 1,1\n"
      << "oracle (likeliest): return 0 after 200 steps (stopped at --max-steps)\nactions: 0\n";
  std::ofstream(oracle_dir / "m1.txt")
      << "# step1/m1/runs/x/seed_1/ilpo_step1.pt on CoinRun start_level=2, at most 200 steps\n"
      << "oracle (expected): return 10 after 25 steps (terminated)\nactions: 1,1\n"
      << "oracle (likeliest): return 10 after 24 steps (terminated)\nactions: 1,1\n";
  const auto ok = run_shell(test_python() + " " + script + " " + out);
  INFO(ok.output);
  REQUIRE(ok.status == 0);
  CHECK_THAT(ok.output, Catch::Contains("2973/s0/curves.csv: no finished run yet, left out"));
  CHECK_THAT(ok.output, Catch::Contains("CoinRun easy (level 2)"));
  CHECK(ok.output.find("hard (level") == std::string::npos);
  CHECK_THAT(ok.output, Catch::Contains("| ILPO, the paper's step 2 | 6.00 ± 2.83 | 0/2 | "
                                        "5.00 ± 7.07 | 1/2 | 2 | 2.0 |"));
  CHECK_THAT(ok.output, Catch::Contains("| planner (the expert) | 10.00 ± 0.00 | 2/2 | "
                                        "10.00 ± 0.00 | 2/2 | 2 | 2.0 |"));
  CHECK_THAT(ok.output, Catch::Contains("mean 0.750 against 0.700 for labels without information, "
                                        "above it on 1 of 2 models"));
  // The information column, where a step-1 run has it.
  CHECK_THAT(ok.output, Catch::Contains("mean 0.250 (min 0.250, max 0.250) on 1 of the 2 models "
                                        "(the others' runs predate the column)."));
  CHECK_THAT(ok.output,
             Catch::Contains("one episode of at most 200 steps): the expected-fit rule reaches the "
                             "coin with 2 of 2 models (in 22-25 steps); the likeliest-latent rule "
                             "(the paper's step 2 with a perfect remap) reaches the coin with 1 of "
                             "2 models (in 24 steps)."));
  // keep: the finished sweep only (seed 1 has a failed run; seed 2 lists a run not yet
  // started), then a table from the kept copy.
  write_sweep(2, false);
  std::ofstream(dir.path / "out" / "rows" / "2" / "s2" / "sweep.yaml", std::ios::app)
      << "    - {method: random}\n";
  const std::string kept = (dir.path / "kept").string();
  const auto k = run_shell(test_python() + " " + script + " --keep " + out + " " + kept);
  INFO(k.output);
  REQUIRE(k.status == 0);
  CHECK_THAT(k.output, Catch::Contains("s1: not finished, not kept"));
  CHECK_THAT(k.output, Catch::Contains("s2: not finished, not kept"));
  CHECK(std::filesystem::exists(dir.path / "kept" / "rows" / "2" / "s0" / "seconds.csv"));
  CHECK_FALSE(std::filesystem::exists(dir.path / "kept" / "rows" / "2" / "s1"));
  CHECK(std::filesystem::exists(dir.path / "kept" / "oracle" / "2" / "m1.txt"));
  CHECK(std::filesystem::exists(dir.path / "kept" / "step1" / "m1" / "seconds.csv"));
  const auto png = dir.path / "kept" / "coinrun.png";
  const auto from_kept =
      run_shell(test_python() + " " + script + " " + kept + " --plot " + png.string());
  CHECK(from_kept.status == 0);
  CHECK(std::filesystem::file_size(png) > 10000);  // a rendered figure, not an empty file
  CHECK_THAT(from_kept.output, Catch::Contains("| planner (the expert) | 10.00 ± 0.00 | 1/1 | "
                                               "10.00 ± 0.00 | 1/1 | 1 | 2.0 |"));
  CHECK_THAT(from_kept.output, Catch::Contains("above it on 1 of 2 models"));
  // A different curves.csv is never replaced.
  write_sweep(0, false);
  std::ofstream(dir.path / "out" / "rows" / "2" / "s0" / "curves.csv", std::ios::app)
      << "CoinRun__random__s0,,,,,CoinRun,random,0,20,1,0,10,,,1\n";
  const auto again = run_shell(test_python() + " " + script + " --keep " + out + " " + kept);
  CHECK(again.status == 2);
  CHECK_THAT(again.output, Catch::Contains("differs from"));
  const auto empty = run_shell(test_python() + " " + script + " " + out + "/rows");
  CHECK(empty.status == 2);
}
