// Reliability of single runs: run.json, SIGINT / SIGTERM, resuming, divergence, unwritable
// output, and the pieces they rest on (checked writes, CSV read-back, dataset checksums).
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "child_process.h"
#include "cli_support.h"
#include "experiments/runner/demo_cache.h"
#include "experiments/runner/learning_curve.h"
#include "experiments/runner/run_record.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

json read_json(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

/// The CSV with its wall_seconds column (the only one that depends on the clock) blanked.
std::string without_wall_seconds(const std::string& csv) {
  std::istringstream in(csv);
  std::ostringstream out;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream fs_line(line);
    for (std::string f; std::getline(fs_line, f, ',');) fields.push_back(f);
    if (fields.size() > 7) fields[7] = "";
    for (size_t i = 0; i < fields.size(); ++i) out << (i ? "," : "") << fields[i];
    out << "\n";
  }
  return out.str();
}

/// Every data line has as many fields as the header: no half-written row.
bool csv_rows_complete(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  if (!std::getline(in, line)) return false;
  const auto count = std::count(line.begin(), line.end(), ',');
  while (std::getline(in, line))
    if (std::count(line.begin(), line.end(), ',') != count) return false;
  return csv.empty() || csv.back() == '\n';
}

/// A short two-seed ILPO run on generated CartPole demonstrations (cached under `tmp`).
std::vector<std::string> ilpo_args(const TempDir& tmp, const std::string& out,
                                   const std::string& interactions = "400") {
  return {"run",
          "--set",
          "seeds=[0,1]",
          "--set",
          "ilpo.epochs=2",
          "--set",
          "demos.generate.steps=2000",
          "--set",
          "demos.cache_dir=" + tmp.str() + "/demos",
          "--set",
          "schedule.interactions=" + interactions,
          "--set",
          "schedule.eval_every=50",
          "--set",
          "schedule.eval_episodes=2",
          "--out",
          out};
}

std::vector<std::string> random_args(const std::string& out, const std::string& interactions) {
  return {"run",
          "--set",
          "method=random",
          "--set",
          "seeds=[3,4]",
          "--set",
          "schedule.interactions=" + interactions,
          "--set",
          "schedule.eval_every=50",
          "--set",
          "schedule.eval_episodes=2",
          "--out",
          out};
}

}  // namespace

TEST_CASE("run.json records a finished run: config, build, host, seeds and times",
          "[run][cli][reliability]") {
  TempDir tmp("record");
  const std::string out = tmp.str() + "/out";
  const auto r = run_ilpo_child(random_args(out, "100"), tmp.path);
  INFO(r.describe() << "\n" << r.out << r.err);
  REQUIRE(r.exit_status == 0);
  const json j = read_json(out + "/run.json");
  CHECK(j["status"] == "finished");
  CHECK_FALSE(j.contains("reason"));
  CHECK(j["config"]["resolved"] == out + "/config.yaml");
  CHECK(j["config"]["overrides"].size() == 5);
  CHECK(j["seeds"] == json::array({3, 4}));
  CHECK(j["finished_seeds"] == json::array({3, 4}));
  CHECK_FALSE(j["build"]["project_version"].get<std::string>().empty());
  CHECK(std::regex_match(j["build"]["torch_version"].get<std::string>(),
                         std::regex(R"(\d+\.\d+.*)")));
  const std::string commit = j["build"]["git_commit"];
  CHECK((commit == "unknown" || std::regex_match(commit, std::regex("[0-9a-f]{40}"))));
  // Where git is at hand, the recorded commit is the source tree's HEAD.
  const fs::path source = fs::path(ILPO_TEST_DATA_DIR).parent_path().parent_path();
  if (FILE* git =
          ::popen(("git -C '" + source.string() + "' rev-parse HEAD 2>/dev/null").c_str(), "r")) {
    char buffer[64] = {};
    const bool got = std::fgets(buffer, sizeof buffer, git) != nullptr;
    ::pclose(git);
    if (got) CHECK(commit == std::string(buffer, 40));
  }
  const std::regex iso(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)");
  CHECK(std::regex_match(j["started"].get<std::string>(), iso));
  CHECK(std::regex_match(j["ended"].get<std::string>(), iso));
  CHECK(j["started"].get<std::string>() <= j["ended"].get<std::string>());
  CHECK_FALSE(j["host"]["hostname"].get<std::string>().empty());
  CHECK_FALSE(j["host"]["cpu_model"].get<std::string>().empty());
  CHECK(j["host"]["OMP_NUM_THREADS"] == "1");  // set by child_process.h
  CHECK_FALSE(j.contains("dataset"));          // random uses no demonstrations
  // The config's device (the default, cpu) as it resolved, and the BLAS behind it.
  CHECK(j["host"]["device"] == "cpu");
  CHECK_THAT(j["build"]["blas"].get<std::string>(), Catch::Contains("blas"));
}

TEST_CASE("SIGTERM during step 1 stops the run with status 143 and an interrupted record",
          "[run][cli][reliability]") {
  TempDir tmp("sigterm");
  const std::string out = tmp.str() + "/out";
  auto args = ilpo_args(tmp, out);
  // Far longer than the test (the last --set of a key wins).
  args.insert(args.end(), {"--set", "ilpo.epochs=100000"});
  IlpoChild child(args, tmp.path);
  // seed_0/ appears just before step 1 starts.
  REQUIRE(wait_until([&] { return fs::exists(out + "/seed_0"); }, child, 60));
  child.send(SIGTERM);
  const auto r = child.wait();
  INFO(r.describe() << "\n" << r.out << r.err);
  CHECK(r.exited);
  CHECK(r.exit_status == 143);
  CHECK_THAT(r.err, Catch::Contains("interrupted by SIGTERM"));
  const json j = read_json(out + "/run.json");
  CHECK(j["status"] == "interrupted");
  CHECK_THAT(j["reason"].get<std::string>(), Catch::Contains("SIGTERM"));
  CHECK(j["step1_saved_seeds"].empty());
  CHECK_FALSE(fs::exists(out + "/seed_0/ilpo_step1.pt"));
  CHECK(std::regex_match(j["dataset"]["checksum"].get<std::string>(),
                         std::regex("fnv1a64w:[0-9a-f]{16}")));
}

TEST_CASE("a second signal while the first waits for a safe point exits 128 + its number",
          "[run][cli][reliability]") {
  TempDir tmp("second-signal");
  struct Case {
    int first, second, status;
  };
  for (const Case& c : {Case{SIGINT, SIGINT, 130}, Case{SIGINT, SIGTERM, 143}}) {
    const std::string out = tmp.str() + "/out" + std::to_string(c.second);
    // BC's offline training has no poll point: the first signal waits for it to end.
    IlpoChild child({"run", "--set", "method=bc", "--set", "bc.epochs=100000", "--set",
                     "demos.generate.steps=2000", "--set",
                     "demos.cache_dir=" + tmp.str() + "/demos", "--out", out},
                    tmp.path);
    REQUIRE(wait_until([&] { return fs::exists(out + "/run.json"); }, child, 60));
    // Past the reference returns (well under a second), which end at a poll point.
    std::this_thread::sleep_for(std::chrono::seconds(2));
    child.send(c.first);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    child.send(c.second);
    const auto r = child.wait();
    INFO(r.describe() << "\n" << r.out << r.err);
    CHECK(r.exited);  // an exit with the signal's status, not a death by it
    CHECK(r.exit_status == c.status);
    CHECK(read_json(out + "/run.json")["status"] == "running");  // a re-run resumes it
  }
}

TEST_CASE("SIGINT during demonstration generation stops it at once and leaves no partial dataset",
          "[run][cli][reliability]") {
  TempDir tmp("sigint-generate");
  const std::string out = tmp.str() + "/out";
  // Some minutes of generation if nothing stopped it.
  IlpoChild child({"run", "--set", "method=bc", "--set", "demos.generate.steps=200000000", "--set",
                   "demos.cache_dir=" + tmp.str() + "/demos", "--out", out},
                  tmp.path);
  const auto partial_exists = [&] {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(tmp.path / "demos", ec))
      if (e.path().string().find(".partial-") != std::string::npos) return true;
    return false;
  };
  REQUIRE(wait_until(partial_exists, child, 60));
  const auto sent = std::chrono::steady_clock::now();
  child.send(SIGINT);
  const auto r = child.wait();
  INFO(r.describe() << "\n" << r.out << r.err);
  CHECK(std::chrono::steady_clock::now() - sent < std::chrono::seconds(10));
  CHECK(r.exited);
  CHECK(r.exit_status == 130);
  CHECK_FALSE(partial_exists());
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("an ILPO run interrupted in step 2 resumes to the curves of an uninterrupted run",
          "[run][cli][reliability][resume]") {
  TempDir tmp("resume");
  const std::string whole = tmp.str() + "/whole", cut = tmp.str() + "/cut";
  const auto reference = run_ilpo_child(ilpo_args(tmp, whole), tmp.path);
  INFO(reference.describe() << "\n" << reference.out << reference.err);
  REQUIRE(reference.exit_status == 0);

  {
    IlpoChild child(ilpo_args(tmp, cut), tmp.path);
    // Interrupt once seed 1 is in step 2: seed 0 is finished, seed 1's step 1 is saved.
    const bool in_step2 = wait_until(
        [&] {
          return read_all(cut + "/curves.csv").find("\nCartPole-v1,ilpo,1,50,") !=
                 std::string::npos;
        },
        child, 120);
    REQUIRE(in_step2);
    child.send(SIGINT);
    const auto r = child.wait();
    INFO(r.describe() << "\n" << r.out << r.err);
    CHECK(r.exit_status == 130);
    CHECK_THAT(r.err, Catch::Contains("run the same command again to resume"));
  }
  const json record = read_json(cut + "/run.json");
  CHECK(record["status"] == "interrupted");
  CHECK(record["finished_seeds"] == json::array({0}));
  CHECK(record["step1_saved_seeds"] == json::array({0, 1}));
  const std::string partial = read_all(cut + "/curves.csv");
  CHECK(csv_rows_complete(partial));
  CHECK(csv_rows_complete(read_all(cut + "/summary.csv")));
  CHECK(without_wall_seconds(partial).size() <
        without_wall_seconds(read_all(whole + "/curves.csv")).size());

  const auto resumed = run_ilpo_child(ilpo_args(tmp, cut), tmp.path);
  INFO(resumed.describe() << "\n" << resumed.out << resumed.err);
  REQUIRE(resumed.exit_status == 0);
  CHECK_THAT(resumed.out, Catch::Contains("seed 0: finished by an earlier run"));
  CHECK_THAT(resumed.out, Catch::Contains("seed 1: resuming from the offline phase"));
  CHECK_THAT(resumed.out, !Catch::Contains("ilpo step 1: epoch"));  // step 1 not trained again
  CHECK(without_wall_seconds(read_all(cut + "/curves.csv")) ==
        without_wall_seconds(read_all(whole + "/curves.csv")));
  CHECK(read_all(cut + "/summary.csv") == read_all(whole + "/summary.csv"));
  CHECK(read_json(cut + "/run.json")["status"] == "finished");
}

TEST_CASE("a finished run is not run again, and another config in the same directory is refused",
          "[run][cli][reliability][resume]") {
  TempDir tmp("rerun");
  const std::string out = tmp.str() + "/out";
  REQUIRE(run_ilpo_child(random_args(out, "100"), tmp.path).exit_status == 0);
  const std::string first = read_all(out + "/curves.csv");
  const auto again = run_ilpo_child(random_args(out, "100"), tmp.path);
  REQUIRE(again.exit_status == 0);
  CHECK_THAT(again.out, Catch::Contains("seed 4: finished by an earlier run"));
  CHECK(read_all(out + "/curves.csv") == first);  // wall_seconds included: rows taken over

  // Another config would throw the finished results away: refused, and nothing is touched.
  const auto other = run_ilpo_child(random_args(out, "150"), tmp.path);
  CHECK(other.exit_status == 2);
  CHECK_THAT(other.err, Catch::Contains("holds the results of another config") &&
                            Catch::Contains("--overwrite"));
  CHECK(read_all(out + "/curves.csv") == first);
  std::vector<std::string> args = random_args(out, "150");
  args.push_back("--overwrite");
  const auto replaced = run_ilpo_child(args, tmp.path);
  REQUIRE(replaced.exit_status == 0);
  CHECK_THAT(replaced.out, !Catch::Contains("finished by an earlier run"));
  CHECK_THAT(read_all(out + "/curves.csv"), Catch::Contains("\nCartPole-v1,random,4,150,"));
}

TEST_CASE("a second run into a directory another run is writing is refused",
          "[run][cli][reliability]") {
  TempDir tmp("sharedout");
  const std::string out = tmp.str() + "/out";
  IlpoChild first(ilpo_args(tmp, out, "2000"), tmp.path);
  REQUIRE(wait_until([&] { return fs::exists(out + "/run.json"); }, first, 120));
  const auto second = run_ilpo_child(random_args(out, "100"), tmp.path);
  CHECK(second.exit_status == 2);
  CHECK_THAT(second.err, Catch::Contains("another ilpo run is writing it now"));
  first.send(SIGTERM);
  const ChildResult r = first.wait();
  CHECK(r.exit_status == 143);
  CHECK_FALSE(fs::exists(out + "/seed_3"));  // the second run wrote nothing
}

TEST_CASE("a diverging step 1 stops the run with status 3 and a diverged record",
          "[run][cli][reliability]") {
  TempDir tmp("diverge");
  const std::string out = tmp.str() + "/out";
  const auto r =
      run_ilpo_child({"run", "--set", "demos.path=" + data_file("bad/diverge/huge_obs"), "--set",
                      "ilpo.epochs=2", "--set", "ilpo.batch_size=8", "--set",
                      "schedule.interactions=0", "--set", "schedule.eval_episodes=1", "--out", out},
                     tmp.path);
  INFO(r.describe() << "\n" << r.out << r.err);
  CHECK(r.exit_status == 3);
  const auto lines = non_log_lines(r.err);
  REQUIRE(lines.size() == 1);
  CHECK_THAT(lines[0], Catch::Contains("ilpo: diverged: seed 0: ILPO step 1") &&
                           Catch::Contains("not finite"));
  const json j = read_json(out + "/run.json");
  CHECK(j["status"] == "diverged");
  CHECK_THAT(j["reason"].get<std::string>(), Catch::Contains("L_min"));
}

TEST_CASE("an output directory that cannot be created is refused before anything is written",
          "[run][cli][reliability]") {
  TempDir tmp("unwritable");
  // A parent that is a regular file stops even root (chmod would not).
  const std::string file = tmp.str() + "/file";
  std::ofstream(file) << "x";
  for (const std::string& out : {file + "/out", std::string("/proc/ilpo-test-no-such/out")}) {
    INFO("--out " << out);
    const auto r = run_ilpo_child(random_args(out, "0"), tmp.path);
    INFO(r.describe() << "\n" << r.out << r.err);
    CHECK(r.exit_status == 2);
    const auto lines = non_log_lines(r.err);
    REQUIRE(lines.size() == 1);
    CHECK_THAT(lines[0], Catch::Contains(out));
  }
  CHECK(read_all(file) == "x");
}

TEST_CASE("checked writes report a full disk and leave no partial file behind",
          "[run][reliability]") {
  using ilpo::InputError;
  using ilpo::write_file_atomically;
  using ilpo::write_file_checked;
  const std::string big(1 << 16, 'x');
  CHECK_THROWS_WITH(write_file_checked("/dev/full", big),
                    Catch::Contains("/dev/full") && Catch::Contains("No space left"));
  CHECK_THROWS_AS(write_file_checked("/dev/full", big), InputError);

  TempDir tmp("writes");
  const std::string path = tmp.str() + "/curves.csv";
  write_file_atomically(path, "old\n");
  write_file_atomically(path, "new\n");
  CHECK(read_all(path) == "new\n");
  const std::string inside_file = path + "/x.csv";
  CHECK_THROWS_WITH(write_file_atomically(inside_file, "y"), Catch::Contains(inside_file));
  CHECK(read_all(path) == "new\n");
  size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(tmp.path)) ++entries;
  CHECK(entries == 1);  // no temporary file left
}

TEST_CASE("learning curves and summaries read back exactly as written", "[run][reliability]") {
  using namespace ilpo::runner;
  using ilpo::write_file_atomically;
  std::vector<CurveRow> rows(3);
  for (size_t i = 0; i < rows.size(); ++i) {
    rows[i].env = "CartPole-v1";
    rows[i].method = "ilpo";
    rows[i].seed = 7 + i / 2;
    rows[i].interactions = static_cast<int64_t>(50 * i);
    rows[i].return_mean = 1.0 / 3.0 + static_cast<double>(i);
    rows[i].return_std = 0.1 * static_cast<double>(i);
    rows[i].episodes = 10;
    rows[i].wall_seconds = 12.345678901234 * static_cast<double>(i + 1);
    rows[i].metrics = {{"loss", 2.0 / 7.0}, {"accuracy", std::nan("")}};
  }
  rows[1].metrics.push_back({"late_metric", -1e-12});  // a column only one row has
  const std::string csv = to_csv(rows);
  const auto back = parse_curves_csv(csv);
  REQUIRE(back.size() == rows.size());
  CHECK(to_csv(back) == csv);
  CHECK(back[0].metrics.size() == 2);
  CHECK(back[1].metrics.size() == 3);

  const auto summary = summarize(rows, 500.0, 20.0);
  const std::string summary_csv = to_csv(std::vector<RunSummary>{summary, summary});
  CHECK(to_csv(parse_summary_csv(summary_csv)) == summary_csv);

  CHECK_THROWS(parse_curves_csv("not,a,curve\n1,2,3\n"));
  CHECK_THROWS(parse_curves_csv(csv.substr(0, csv.size() - 12) + "\n"));  // a cut-off row
  CHECK_THROWS(parse_summary_csv(summary_csv + "CartPole-v1,ilpo,x,1,2,3,4,5,6\n"));
}

TEST_CASE("run records read back, and the dataset checksum follows every byte",
          "[run][reliability]") {
  using namespace ilpo::runner;
  using ilpo::write_file_atomically;
  RunRecord r;
  describe_build_and_host(r, "cpu");
  r.status = "interrupted";
  r.reason = "interrupted by SIGINT during seed 2";
  r.config_path = "/x/config.yaml";
  r.overrides = {"seeds=3"};
  r.seeds = {0, 1, 2};
  r.finished_seeds = {0, 1};
  r.step1_saved_seeds = {0, 1, 2};
  r.dataset_path = "/d";
  r.dataset_checksum = "fnv1a64w:0123456789abcdef";
  r.started = utc_now_iso8601();
  TempDir tmp("record-io");
  const std::string path = tmp.str() + "/run.json";
  write_file_atomically(path, to_json(r));
  const auto back = read_run_record(path);
  REQUIRE(back);
  CHECK(to_json(*back) == to_json(r));
  write_file_atomically(path, "{\"status\": ");
  CHECK_FALSE(read_run_record(path));  // damaged: treated as no record

  const fs::path original = data_file("bad/datasets/valid");
  const fs::path copy = tmp.path / "copy";
  fs::copy(original, copy, fs::copy_options::recursive);
  const std::string sum = dataset_checksum(original.string());
  CHECK(std::regex_match(sum, std::regex("fnv1a64w:[0-9a-f]{16}")));
  CHECK(dataset_checksum(copy.string()) == sum);
  const fs::path hdf5 = copy / "data" / "main_data.hdf5";
  std::string bytes = read_all(hdf5);
  bytes[bytes.size() / 2] ^= 1;
  write_file_atomically(hdf5.string(), bytes);
  CHECK(dataset_checksum(copy.string()) != sum);
  CHECK_THROWS_AS(dataset_checksum((tmp.path / "missing").string()), ilpo::InputError);
}

namespace {

/// A tmpfs of `size` mounted at `dir` for the scope's life (the tests run as root in CI).
class SmallDisk {
 public:
  SmallDisk(const std::string& dir, const std::string& size) : dir_(dir) {
    fs::create_directories(dir);
    mounted_ =
        std::system(
            ("mount -t tmpfs -o size=" + size + " tmpfs " + dir + " 2>/dev/null").c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) std::system(("umount " + dir_).c_str());
  }
  bool mounted() const { return mounted_; }

 private:
  std::string dir_;
  bool mounted_ = false;
};

/// Every file below `dir` whose name holds `part`.
std::vector<std::string> files_named(const std::string& dir, const std::string& part) {
  std::vector<std::string> found;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec))
    if (it->path().filename().string().find(part) != std::string::npos)
      found.push_back(it->path().string());
  return found;
}

}  // namespace

TEST_CASE("a full disk ends a run with status 2, no temporary file and a failed record",
          "[run][cli][reliability]") {
  TempDir tmp("fulldisk");
  // From too small for the demonstrations to just too small for the second seed's checkpoints;
  // the last fits the whole run.
  const std::vector<std::string> sizes = {"32k", "160k", "700k", "1200k", "2m", "16m"};
  for (const std::string& size : sizes) {
    DYNAMIC_SECTION("a disk of " << size) {
      const std::string disk = tmp.str() + "/disk-" + size;
      SmallDisk mount(disk, size);
      if (!mount.mounted()) {
        WARN("SKIPPED: cannot mount a tmpfs here (needs root): the full-disk paths are untested");
        return;
      }
      std::vector<std::string> args = {"run",
                                       "--set",
                                       "seeds=[0,1]",
                                       "--set",
                                       "ilpo.epochs=1",
                                       "--set",
                                       "demos.generate.steps=2000",
                                       "--set",
                                       "demos.cache_dir=" + disk + "/demos",
                                       "--set",
                                       "schedule.interactions=100",
                                       "--set",
                                       "schedule.eval_episodes=1",
                                       "--out",
                                       disk + "/out"};
      const auto r = run_ilpo_child(args, tmp.path);
      INFO(r.describe() << "\n" << r.err);
      REQUIRE(r.exited);
      CHECK((r.exit_status == 0 || r.exit_status == 2));
      if (r.exit_status == 2) {
        const auto errors = lines_starting_with(r.err, "ilpo: ");
        REQUIRE(errors.size() == 1);
        CHECK_THAT(errors[0], Catch::Contains("ilpo: error: ") && Catch::Contains(disk) &&
                                  (Catch::Contains("No space left on device") ||
                                   Catch::Contains("disk full")));
      }
      CHECK(files_named(disk, ".tmp-").empty());
      CHECK(files_named(disk, "partial").empty());
      if (fs::exists(disk + "/out/run.json")) {
        const std::string status = read_json(disk + "/out/run.json")["status"];
        CHECK(status == (r.exit_status == 0 ? "finished" : "failed"));
      }
    }
  }
}

TEST_CASE("a damaged step-1 checkpoint of an unfinished seed is trained again on resume",
          "[run][cli][reliability][resume]") {
  TempDir tmp("damagedresume");
  const std::string out = tmp.str() + "/out";
  REQUIRE(run_ilpo_child(ilpo_args(tmp, out, "100"), tmp.path).exit_status == 0);
  const std::string curves = without_wall_seconds(read_all(out + "/curves.csv"));
  // As if the run had stopped in seed 1's step 2 with its step-1 file damaged on the way.
  json record = read_json(out + "/run.json");
  record["status"] = "interrupted";
  record["finished_seeds"] = json::array({0});
  std::ofstream(out + "/run.json") << record.dump(2);
  const std::string step1 = out + "/seed_1/ilpo_step1.pt";
  fs::resize_file(step1, fs::file_size(step1) / 2);
  const auto again = run_ilpo_child(ilpo_args(tmp, out, "100"), tmp.path);
  INFO(again.describe() << "\n" << again.err);
  REQUIRE(again.exit_status == 0);
  CHECK_THAT(again.out + again.err,
             Catch::Contains("seed 1: the offline phase saved by an earlier run cannot be used") &&
                 Catch::Contains("training it again"));
  CHECK(without_wall_seconds(read_all(out + "/curves.csv")) == curves);
}

TEST_CASE("refusals found before the demonstrations leave no results and no demonstrations",
          "[run][cli][reliability]") {
  TempDir tmp("upfront");
  const std::string config = tmp.str() + "/short.yaml";
  std::ofstream(config) << "demos:\n  generate:\n    steps: 2000\n";
  const std::string parent_file = tmp.str() + "/file";
  std::ofstream(parent_file) << "x";
  struct Case {
    std::string set, out, expect;
  };
  const std::string out = tmp.str() + "/out";
  const std::vector<Case> cases = {
      {"ilpo.batch_size=2500", out,
       config + ": ilpo.batch_size: 2500 is more than the at most 2499"},
      {"device=cuda", out, config + ": device 'cuda'"},
      {"ilpo.net=conv", out, config + ": ilpo.net: CartPole-v1 observes vectors"},
      {"method=bco", parent_file + "/out", parent_file + " is not a directory"},
  };
  for (const Case& c : cases) {
    const std::string args = "run " + config + " --set '" + c.set +
                             "' --set demos.cache_dir=" + tmp.str() + "/demos --out " + c.out;
    const auto r = run_ilpo(args);
    INFO(args << "\n" << r.output);
    CHECK(r.status == 2);
    CHECK(lines_starting_with(r.output, "ilpo: error: ").size() == 1);
    CHECK_THAT(r.output, Catch::Contains(c.expect));
    CHECK_FALSE(fs::exists(tmp.str() + "/demos"));
    CHECK_FALSE(fs::exists(out));
  }
  // Counted once the dataset exists: the demonstrations are a cache, the results are not written.
  const auto r =
      run_ilpo("run " + config + " --set ilpo.batch_size=1999 --set demos.cache_dir=" + tmp.str() +
               "/demos --out " + out);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains(config + ": ilpo.batch_size: 1999 is more than the"));
  CHECK_THAT(r.output, Catch::Contains("training transitions of"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("what a killed demonstration generation left is removed when the cache is next used",
          "[run][reliability]") {
  TempDir tmp("partials");
  const pid_t gone = ::fork();  // a PID that has certainly exited
  if (gone == 0) std::_Exit(0);
  ::waitpid(gone, nullptr, 0);
  const std::string name = "CartPole-v1-scripted-steps600-noise0.25-seed0";
  const fs::path stale = tmp.path / "demos" / (name + ".partial-" + std::to_string(gone));
  const fs::path live = tmp.path / "demos" / (name + ".partial-" + std::to_string(::getpid()));
  const fs::path other = tmp.path / "demos" / ("Acrobot-v1.partial-" + std::to_string(gone));
  for (const auto& dir : {stale, live, other}) {
    fs::create_directories(dir);
    std::ofstream(dir / "main_data.hdf5") << "partial";
  }
  const auto r = run_ilpo(
      "run --set method=bc --set bc.epochs=1 --set demos.generate.steps=600 "
      "--set demos.cache_dir=" +
      tmp.str() +
      "/demos --set schedule.interactions=0 "
      "--out " +
      tmp.str() + "/out");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK_FALSE(fs::exists(stale));
  CHECK_THAT(r.output, Catch::Contains("that a killed generation (pid " + std::to_string(gone)));
  CHECK(fs::exists(live));   // its process (this test) is alive
  CHECK(fs::exists(other));  // another dataset's, not this lock's to judge
  CHECK(fs::is_directory(tmp.path / "demos" / name));
}

TEST_CASE("command-line numbers and link loops are refused with one line and exit 2",
          "[cli][reliability]") {
  TempDir tmp("cliargs");
  const std::string loop = tmp.str() + "/loop";
  fs::create_symlink(loop, loop);
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      {"sweep " + std::string(ILPO_TEST_DATA_DIR) + "/../../configs/paper/classic_control.yaml " +
           "--dry-run --jobs 0",
       "expected a number > 0"},
      {"eval x.pt --env CartPole-v1 --episodes 0", "expected a number > 0"},
      {"eval x.pt --env CartPole-v1 --seed -1", "expected a seed"},
      {"eval x.pt --env CartPole-v1 --epsilon 1.5", "expected a probability 0 .. 1"},
      {"eval x.pt --env CartPole-v1 --max-steps -3", "expected a number >= 0"},
      {"eval x.pt --env CartPole-v1 --seed 18446744073709551616", "expected a seed"},
      {"eval " + loop + " --env CartPole-v1", "Too many levels of symbolic links"},
      {"run --set demos.path=" + loop + " --out " + tmp.str() + "/out", "symbolic links"},
      {"run --set ilpo.step1_checkpoint=" + loop + " --out " + tmp.str() + "/out",
       "symbolic links"},
  };
  for (const Case& c : cases) {
    const auto r = run_ilpo(c.args);
    INFO(c.args << "\n" << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains(c.expect));
  }
  CHECK_FALSE(fs::exists(tmp.str() + "/out"));
}

TEST_CASE("the demonstration cache keys on the env's observation revision", "[run][reliability]") {
  ilpo::config::DemoConfig demos;
  demos.expert = "planner";
  demos.steps = 600;
  demos.noise = 0.25;
  ilpo::config::EnvConfig env;
  env.name = "CoinRun";
  env.params = {{"rules", "coinrun2018"}, {"action_set", "original"}};
  // coinrun2018 frames changed (the agent's poses): datasets recorded before are not reused.
  CHECK(ilpo::runner::demo_cache_name(env, demos) ==
        "CoinRun-action_set=original-rules=coinrun2018-planner-steps600-noise0.25-seed0-obs1");
  env.params = {{"rules", "procgen"}};
  CHECK(ilpo::runner::demo_cache_name(env, demos) ==
        "CoinRun-rules=procgen-planner-steps600-noise0.25-seed0");
}
