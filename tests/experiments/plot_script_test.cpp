// scripts/plot_curves.py, run headless on a small real curves CSV (three methods, three seeds).
#include <catch2/catch.hpp>

#include <fstream>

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
