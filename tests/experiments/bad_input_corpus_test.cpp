// Walks the bad-input corpus (tests/data/bad/, see its README.md): every config and dataset
// there must make `ilpo run` exit with status 2, print exactly one line on stderr that names
// the file and says what is wrong, and write no results directory.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "child_process.h"
#include "cli_support.h"

namespace fs = std::filesystem;

namespace {

std::string first_line_value(const fs::path& file, const std::string& prefix) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
  return "";
}

std::vector<fs::path> sorted_entries(const fs::path& dir) {
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir)) entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  return entries;
}

// Small settings so that a case the checks miss fails fast instead of running an experiment.
std::vector<std::string> tiny_run(const TempDir& tmp, const std::string& out) {
  return {"--set", "demos.cache_dir=" + tmp.str() + "/demos",
          "--set", "schedule.interactions=0",
          "--set", "schedule.eval_episodes=1",
          "--out", out};
}

/// `ilpo run` of the default config on `dataset`, one epoch of step 1 and no interactions.
ChildResult train_briefly(const TempDir& tmp, const std::string& dataset, const std::string& out) {
  std::vector<std::string> args{"run",           "--set", "demos.path=" + dataset, "--set",
                                "ilpo.epochs=1", "--set", "ilpo.batch_size=8"};
  const auto rest = tiny_run(tmp, out);
  args.insert(args.end(), rest.begin(), rest.end());
  return run_ilpo_child(args, tmp.path);
}

void check_rejected(const ChildResult& r, const std::string& expected, const std::string& names,
                    const std::string& out) {
  INFO(r.describe() << "\nstdout:\n" << r.out << "stderr:\n" << r.err);
  CHECK(r.exited);
  CHECK(r.exit_status == 2);
  const auto lines = non_log_lines(r.err);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].rfind("ilpo: error: ", 0) == 0);
  CHECK_THAT(lines[0], Catch::Contains(expected));
  CHECK_THAT(lines[0], Catch::Contains(names));
  CHECK_FALSE(fs::exists(out));
}

}  // namespace

TEST_CASE("every config of the bad-input corpus is refused with one line and exit status 2",
          "[run][cli][bad-input]") {
  TempDir tmp("bad-configs");
  std::vector<std::vector<std::string>> commands;
  std::vector<fs::path> files;
  for (const auto& file : sorted_entries(data_file("bad/configs"))) {
    if (file.extension() != ".yaml") continue;
    files.push_back(file);
    std::vector<std::string> args{"run", file.string()};
    const auto rest = tiny_run(tmp, (tmp.path / file.stem()).string());
    args.insert(args.end(), rest.begin(), rest.end());
    commands.push_back(args);
  }
  REQUIRE(files.size() >= 20);
  const auto results = run_ilpo_children(commands, tmp.path);
  for (size_t i = 0; i < files.size(); ++i) {
    INFO("config " << files[i].filename().string());
    const std::string expected = first_line_value(files[i], "# expect: ");
    REQUIRE_FALSE(expected.empty());
    std::string names = first_line_value(files[i], "# names: ");
    if (names.empty()) names = files[i].filename().string();
    check_rejected(results[i], expected, names, (tmp.path / files[i].stem()).string());
  }
}

TEST_CASE("every dataset of the bad-input corpus is refused with one line and exit status 2",
          "[run][cli][bad-input]") {
  TempDir tmp("bad-datasets");
  std::vector<std::vector<std::string>> commands;
  std::vector<fs::path> dirs;
  for (const auto& dir : sorted_entries(data_file("bad/datasets"))) {
    if (dir.filename() == "valid") continue;  // the control, run below
    dirs.push_back(dir);
    std::vector<std::string> args{"run", "--set", "demos.path=" + dir.string()};
    const auto rest = tiny_run(tmp, (tmp.path / dir.filename()).string());
    args.insert(args.end(), rest.begin(), rest.end());
    commands.push_back(args);
  }
  REQUIRE(dirs.size() >= 20);
  const auto results = run_ilpo_children(commands, tmp.path);
  for (size_t i = 0; i < dirs.size(); ++i) {
    INFO("dataset " << dirs[i].filename().string());
    const std::string expected = first_line_value(dirs[i] / "expect.txt", "");
    REQUIRE_FALSE(expected.empty());
    // Every message names the dataset: its directory, or a file inside it.
    check_rejected(results[i], expected, dirs[i].string(),
                   (tmp.path / dirs[i].filename()).string());
  }
}

TEST_CASE("the corpus's undamaged dataset runs, so the damage is what the others are refused for",
          "[run][cli][bad-input]") {
  TempDir tmp("bad-control");
  const std::string out = tmp.str() + "/out";
  const auto r = train_briefly(tmp, data_file("bad/datasets/valid"), out);
  INFO(r.describe() << "\n" << r.out << r.err);
  CHECK(r.exit_status == 0);
  CHECK(fs::exists(out + "/curves.csv"));
}

TEST_CASE("a dataset without env_spec runs on the config's env when the spaces match",
          "[run][cli][bad-input]") {
  // Minari writes no env_spec for a dataset made from buffers alone; the corpus's no_env_spec
  // case is the mismatch, refused with the --set env.name to give.
  TempDir tmp("no-env-spec");
  const fs::path dataset = tmp.path / "dataset";
  fs::copy(data_file("bad/datasets/valid"), dataset, fs::copy_options::recursive);
  const fs::path meta = dataset / "data" / "metadata.json";
  std::ifstream in(meta);
  nlohmann::json j = nlohmann::json::parse(in);
  in.close();
  j.erase("env_spec");
  j.erase("provenance");
  std::ofstream(meta, std::ios::trunc) << j.dump(2);
  const std::string out = tmp.str() + "/out";
  const auto r = train_briefly(tmp, dataset.string(), out);
  INFO(r.describe() << "\n" << r.out << r.err);
  CHECK(r.exit_status == 0);
  CHECK_THAT(r.out, Catch::Contains("metadata.json has no env_spec; the config's env CartPole-v1"));
  CHECK(fs::exists(out + "/curves.csv"));
}
