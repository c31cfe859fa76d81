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

TEST_CASE("coinrun_original_table.py: mean ± std of the final return per level, protocol and row",
          "[plot][coinrun]") {
  TempDir dir("coinrun-table");
  const std::string header =
      "run,ilpo.act,ilpo.outcome_memory,ilpo.reset_on_misfit,schedule.train_episode_steps,"
      "ilpo.epsilon,env,method,seed,interactions,return_mean,return_std,episodes\n";
  // Two step-2 seeds of the paper's row and of the planner under the paper's protocol on the
  // easy level; the final evaluation (interactions 20) is the one that counts.
  for (const int seed : {0, 1}) {
    const auto sweep = dir.path / "paper" / "2" / ("s" + std::to_string(seed));
    std::filesystem::create_directories(sweep);
    const std::string s = std::to_string(seed);
    std::ofstream(sweep / "curves.csv")
        << header << "CoinRun__ilpo__act-argmax_latent__s" << s
        << ",argmax_latent,,,,,CoinRun,ilpo," << s << ",0,0,0,10\n"
        << "CoinRun__ilpo__act-argmax_latent__s" << s << ",argmax_latent,,,,,CoinRun,ilpo," << s
        << ",20," << (seed == 0 ? "4" : "8") << ",0,10\n"
        << "CoinRun__ilpo__act-marginal__outcome_memory-true__s" << s
        << ",marginal,true,,,,CoinRun,ilpo," << s << ",20,5,0,10\n"
        << "CoinRun__expert__s" << s << ",,,,,,CoinRun,expert," << s << ",20,10,0,10\n";
  }
  const std::string script =
      std::string(ILPO_TEST_DATA_DIR) + "/../../scripts/coinrun_original_table.py";
  const auto r = run_shell(test_python() + " " + script + " " + dir.str());
  INFO(r.output);
  // A run that is none of the table's rows (marginal + memory, no such case) is refused.
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("is none of the table's rows"));
  for (const int seed : {0, 1}) {
    const auto path = dir.path / "paper" / "2" / ("s" + std::to_string(seed)) / "curves.csv";
    std::ifstream in(path);
    std::stringstream kept;
    for (std::string line; std::getline(in, line);)
      if (line.find("outcome_memory-true") == std::string::npos) kept << line << "\n";
    in.close();
    std::ofstream(path) << kept.str();
  }
  // A sweep still running (its header written, no run finished) is left out, and said so.
  const auto running = dir.path / "greedy" / "2" / "s0";
  std::filesystem::create_directories(running);
  std::ofstream(running / "curves.csv") << "run,ilpo.act\n";
  const auto ok = run_shell(test_python() + " " + script + " " + dir.str());
  INFO(ok.output);
  REQUIRE(ok.status == 0);
  CHECK_THAT(ok.output, Catch::Contains("greedy/2/s0/curves.csv: no finished run yet, left out"));
  CHECK(ok.output.find("greedy evaluation") == std::string::npos);
  CHECK_THAT(ok.output, Catch::Contains("CoinRun easy (level 2), the paper's evaluation"));
  CHECK_THAT(ok.output, Catch::Contains("| ILPO, the paper's step 2 | 6.00 ± 2.83 | 2 | 0/2 |"));
  CHECK_THAT(ok.output, Catch::Contains("| planner (the expert) | 10.00 ± 0.00 | 2 | 2/2 |"));
  CHECK(ok.output.find("hard") == std::string::npos);  // no hard level in this directory
  const auto empty = run_shell(test_python() + " " + script + " " + dir.str() + "/paper");
  CHECK(empty.status == 2);
}
