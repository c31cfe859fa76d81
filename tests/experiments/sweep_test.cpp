#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <thread>

#include "child_process.h"
#include "sweep_support.h"

namespace fs = std::filesystem;

TEST_CASE("sweep --dry-run lists cases x grid x seeds in expansion order", "[sweep][cli]") {
  TempDir dir("sweep-dry");
  write_text(dir.path / "s.yaml", tiny_sweep_yaml(2));
  const std::string out = dir.str() + "/out";
  const auto r = run_ilpo("sweep " + dir.str() + "/s.yaml --dry-run --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const auto lines = text_lines(r.output);
  REQUIRE(lines.size() == 9);  // 2 cases x 2 methods x 2 seeds, then the count line
  const std::vector<std::string> ids = {
      "CartPole-v1__random__s0",
      "CartPole-v1__random__s1",
      "CartPole-v1__expert__s0",
      "CartPole-v1__expert__s1",
      "Acrobot-v1__random__max_episode_steps-50__s0",
      "Acrobot-v1__random__max_episode_steps-50__s1",
      "Acrobot-v1__expert__max_episode_steps-50__s0",
      "Acrobot-v1__expert__max_episode_steps-50__s1",
  };
  for (size_t i = 0; i < ids.size(); ++i) {
    CHECK(lines[i].find(" " + ids[i] + " ") != std::string::npos);
    CHECK(lines[i].rfind(std::string(3, ' ') + std::to_string(i), 0) == 0);
  }
  CHECK_THAT(lines[6], Catch::Contains("env.name=Acrobot-v1") &&
                           Catch::Contains("env.params.max_episode_steps=50") &&
                           Catch::Contains("method=expert") && Catch::Contains("seeds=[0]"));
  CHECK_THAT(lines[8], Catch::StartsWith("8 runs"));
  CHECK_FALSE(fs::exists(out));  // a dry run writes nothing

  // --set seeds replaces the block's seeds; a shard lists every n-th run.
  const auto five =
      run_ilpo("sweep " + dir.str() + "/s.yaml --dry-run --set seeds=[7] --shard 1/3");
  INFO(five.output);
  REQUIRE(five.status == 0);
  const auto shard_lines = text_lines(five.output);
  REQUIRE(shard_lines.size() == 2);  // runs 1 of 4: index 1
  CHECK_THAT(shard_lines[0], Catch::Contains("CartPole-v1__expert__s7"));
  CHECK_THAT(shard_lines[1], Catch::Contains("4 runs (shard 1/3: 1)"));
}

TEST_CASE("sweep grid points vary the last key fastest, and colliding ids stay unique",
          "[sweep][cli]") {
  TempDir dir("sweep-ids");
  write_text(dir.path / "g.yaml",
             "sweep:\n"
             "  seeds: [3]\n"
             "  grid: {method: [random, expert], schedule.eval_episodes: [1, 2], "
             "demos.cache_dir: ['a/b c']}\n");
  const auto g = run_ilpo("sweep " + dir.str() + "/g.yaml --dry-run");
  INFO(g.output);
  REQUIRE(g.status == 0);
  const auto lines = text_lines(g.output);
  REQUIRE(lines.size() == 5);
  CHECK_THAT(lines[0],
             Catch::Contains("CartPole-v1__random__eval_episodes-1__cache_dir-a_b_c__s3"));
  CHECK_THAT(lines[1],
             Catch::Contains("CartPole-v1__random__eval_episodes-2__cache_dir-a_b_c__s3"));
  CHECK_THAT(lines[2],
             Catch::Contains("CartPole-v1__expert__eval_episodes-1__cache_dir-a_b_c__s3"));
  CHECK_THAT(lines[3],
             Catch::Contains("CartPole-v1__expert__eval_episodes-2__cache_dir-a_b_c__s3"));

  // Two identical cases would share an id: each gets its group index.
  write_text(dir.path / "c.yaml",
             "sweep:\n  cases:\n    - {schedule.eval_episodes: 2}\n"
             "    - {schedule.eval_episodes: 2}\n");
  const auto c = run_ilpo("sweep " + dir.str() + "/c.yaml --dry-run");
  INFO(c.output);
  REQUIRE(c.status == 0);
  CHECK_THAT(c.output, Catch::Contains("CartPole-v1__ilpo__eval_episodes-2__g0__s0") &&
                           Catch::Contains("CartPole-v1__ilpo__eval_episodes-2__g1__s0"));
}

TEST_CASE("bad sweep blocks fail before anything runs, with one line naming file and key",
          "[sweep][cli]") {
  TempDir dir("sweep-bad");
  const std::string out = dir.str() + "/out";
  std::string thousand = "[1";
  for (int i = 2; i <= 1000; ++i) thousand += "," + std::to_string(i);
  thousand += "]";
  struct Case {
    std::string block;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"  grid: {ilpo.latent_action: [1, 2]}\n",
       "s.yaml:3: sweep.grid: unknown key 'ilpo.latent_action'"},
      {"  grid: {schedule.eval_episodes: [2, 0]}\n",
       "s.yaml:3: sweep.grid: key 'schedule.eval_episodes'"},
      {"  cases:\n    - {env.name: NoSuchEnv-v0}\n", "NoSuchEnv-v0"},
      {"  grids: {method: [random]}\n", "s.yaml:3: sweep: unknown key 'grids'"},
      {"  grid: {method: random}\n", "expected a non-empty list"},
      {"  grid: {seeds: [1, 2]}\n", "set sweep.seeds instead"},
      {"  seeds: [1, 1]\n", "appears twice"},
      // 10^9 runs: refused with the count, before any of them is expanded.
      {"  grid: {ilpo.epochs: " + thousand + ", ilpo.lr: " + thousand +
           ", ilpo.batch_size: " + thousand + "}\n",
       "s.yaml: sweep: 1000000000 runs (1 cases x grid x 1 seeds), more than the 100000"},
  };
  for (const auto& c : cases) {
    write_text(dir.path / "s.yaml", "method: random\nsweep:\n" + c.block);
    const auto r = run_ilpo("sweep " + dir.str() + "/s.yaml --out " + out);
    INFO(c.block << r.output);
    CHECK(r.status == 2);
    CHECK(text_lines(r.output).size() == 1);
    CHECK_THAT(r.output, Catch::Contains(c.expected));
    CHECK_FALSE(fs::exists(out));
  }
  write_text(dir.path / "s.yaml", tiny_sweep_yaml());
  const auto shard = run_ilpo("sweep " + dir.str() + "/s.yaml --shard 2/2 --out " + out);
  CHECK(shard.status == 2);
  CHECK_THAT(shard.output, Catch::Contains("--shard '2/2'"));
  // ilpo run refuses a sweep rather than silently running only its base config.
  const auto run = run_ilpo("run " + dir.str() + "/s.yaml --out " + out);
  CHECK(run.status == 2);
  CHECK_THAT(run.output, Catch::Contains("s.yaml:4") && Catch::Contains("ilpo sweep"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("a sweep merges finished runs' curves and summaries in expansion order", "[sweep][cli]") {
  TempDir dir("sweep-merge");
  write_text(dir.path / "s.yaml", tiny_sweep_yaml(2));
  const std::string out = dir.str() + "/out";
  const auto r = run_ilpo("sweep " + dir.str() + "/s.yaml --jobs 2 --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(count_lines_with(r.output, "; ETA ") == 8);  // one progress line per run
  CHECK_THAT(r.output, Catch::Contains("[8/8]") && Catch::Contains("ETA"));
  const auto curves = text_lines(read_text(out + "/curves.csv"));
  REQUIRE(curves.size() == 1 + 8 * 3);  // interactions 0, 50, 100 for every run
  CHECK(curves[0] ==
        "run,env.params.max_episode_steps,env,method,seed,interactions,"
        "return_mean,return_std,episodes,wall_seconds");
  CHECK_THAT(curves[1], Catch::StartsWith("CartPole-v1__random__s0,,CartPole-v1,random,0,0,"));
  CHECK_THAT(curves[7],
             Catch::StartsWith("CartPole-v1__expert__s0,,CartPole-v1,expert,0,0,500,0,2,"));
  CHECK_THAT(curves[24], Catch::StartsWith("Acrobot-v1__expert__max_episode_steps-50__s1,50,"
                                           "Acrobot-v1,expert,1,100,"));
  const auto summary = text_lines(read_text(out + "/summary.csv"));
  REQUIRE(summary.size() == 9);
  CHECK_THAT(summary[0],
             Catch::StartsWith("run,env.params.max_episode_steps,env,method,seed,final_return"));
  CHECK_THAT(read_text(out + "/sweep.yaml"), Catch::Contains("sweep:") &&
                                                 Catch::Contains("seeds: [0, 1]") &&
                                                 Catch::Contains("name: tiny"));
  CHECK_THAT(read_text(out + "/runs/CartPole-v1__random__s1/sweep_run.json"),
             Catch::Contains("\"status\": \"ok\""));
  const auto status = run_ilpo("sweep status " + out);
  INFO(status.output);
  CHECK(status.status == 0);
  CHECK_THAT(status.output, Catch::Contains("8 runs: 8 finished, 0 running, 0 failed"));

  // merge rebuilds the same files from the runs' own results.
  const std::string before = read_text(out + "/curves.csv");
  fs::remove(out + "/curves.csv");
  fs::remove(out + "/summary.csv");
  const auto merge = run_ilpo("sweep merge " + out);
  INFO(merge.output);
  CHECK(merge.status == 0);
  CHECK(read_text(out + "/curves.csv") == before);
  CHECK(text_lines(read_text(out + "/summary.csv")) == summary);
}

TEST_CASE("sweeps with --jobs 1 and --jobs 2 give the same merged curves apart from wall time",
          "[sweep][cli]") {
  TempDir dir("sweep-jobs");
  write_text(dir.path / "s.yaml", tiny_sweep_yaml(1));
  const auto one = run_ilpo("sweep " + dir.str() + "/s.yaml --jobs 1 --out " + dir.str() + "/a");
  const auto two = run_ilpo("sweep " + dir.str() + "/s.yaml --jobs 3 --out " + dir.str() + "/b");
  INFO(one.output << two.output);
  REQUIRE(one.status == 0);
  REQUIRE(two.status == 0);
  const auto a = csv_without_wall_seconds(dir.path / "a/curves.csv");
  CHECK(a.size() == 1 + 4 * 3);
  CHECK(a == csv_without_wall_seconds(dir.path / "b/curves.csv"));
  CHECK(read_text(dir.path / "a/summary.csv") == read_text(dir.path / "b/summary.csv"));
}

TEST_CASE("runs forked from the sweep and runs exec'd afresh give the same results",
          "[sweep][cli]") {
  TempDir dir("sweep-fork");
  write_text(dir.path / "s.yaml", tiny_sweep_yaml(1));
  // The default forks each run from the sweep; --exec-runs starts the binary for each.
  const auto forked = run_ilpo("sweep " + dir.str() + "/s.yaml --jobs 2 --out " + dir.str() + "/a");
  const auto execd =
      run_ilpo("sweep " + dir.str() + "/s.yaml --jobs 2 --exec-runs --out " + dir.str() + "/b");
  INFO(forked.output << execd.output);
  REQUIRE(forked.status == 0);
  REQUIRE(execd.status == 0);
  const auto a = csv_without_wall_seconds(dir.path / "a/curves.csv");
  CHECK(a.size() == 1 + 4 * 3);
  CHECK(a == csv_without_wall_seconds(dir.path / "b/curves.csv"));
  // Each run's log holds its own output only, not the sweep's (no stdio buffer copied over).
  const std::string log = read_text(dir.path / "a/runs/CartPole-v1__random__s0/log.txt");
  CHECK_THAT(log, Catch::Contains("CartPole-v1 random seed 0"));
  CHECK_THAT(log, !Catch::Contains("sweep tiny"));
}

TEST_CASE("a resumed sweep skips finished runs and redoes deleted or unfinished ones",
          "[sweep][cli]") {
  TempDir dir("sweep-resume");
  write_text(dir.path / "s.yaml", tiny_sweep_yaml(1));
  const std::string out = dir.str() + "/out";
  const std::string command = "sweep " + dir.str() + "/s.yaml --out " + out;
  const auto first = run_ilpo(command);
  INFO(first.output);
  REQUIRE(first.status == 0);
  const auto reference = csv_without_wall_seconds(out + "/curves.csv");
  const fs::path runs = fs::path(out) / "runs";
  const std::string kept_record = read_text(runs / "CartPole-v1__random__s0/sweep_run.json");
  const std::string kept_record2 =
      read_text(runs / "Acrobot-v1__random__max_episode_steps-50__s0/sweep_run.json");
  // One run deleted; one left as a killed run leaves it: results but no completion record.
  fs::remove_all(runs / "CartPole-v1__expert__s0");
  const fs::path unfinished = runs / "Acrobot-v1__expert__max_episode_steps-50__s0";
  fs::remove(unfinished / "sweep_run.json");
  // What a killed attempt leaves (its partial files) stays: `ilpo run` resumes from it.
  write_text(unfinished / "stale.txt", "left over from a killed run");

  const auto status = run_ilpo("sweep status " + out);
  INFO(status.output);
  CHECK_THAT(status.output, Catch::Contains("4 runs: 2 finished, 0 running, 0 failed, "
                                            "1 interrupted, 1 not started"));
  const auto second = run_ilpo(command);
  INFO(second.output);
  REQUIRE(second.status == 0);
  CHECK_THAT(second.output, Catch::Contains("2 finished before, 2 to run"));
  CHECK(count_lines_with(second.output, "; ETA ") == 2);
  CHECK(read_text(runs / "CartPole-v1__random__s0/sweep_run.json") == kept_record);
  CHECK(read_text(runs / "Acrobot-v1__random__max_episode_steps-50__s0/sweep_run.json") ==
        kept_record2);
  CHECK(fs::exists(runs / "CartPole-v1__expert__s0/sweep_run.json"));
  CHECK(fs::exists(unfinished / "sweep_run.json"));  // redone in place, recorded again
  CHECK(csv_without_wall_seconds(out + "/curves.csv") == reference);

  // Nothing left: a third sweep starts no run.
  const auto third = run_ilpo(command);
  CHECK(third.status == 0);
  CHECK_THAT(third.output, Catch::Contains("4 finished before, 0 to run"));
  // Another sweep into the same directory is refused.
  const auto other = run_ilpo(command + " --set schedule.eval_episodes=3");
  CHECK(other.status == 2);
  CHECK_THAT(other.output, Catch::Contains("holds a different sweep"));
}

TEST_CASE("a finished run's damaged results are refused by merge and redone by the sweep",
          "[sweep][cli][reliability]") {
  TempDir dir("sweep-damaged");
  write_text(dir.path / "s.yaml", tiny_sweep_yaml(2));
  const std::string out = dir.str() + "/out";
  const std::string command = "sweep " + dir.str() + "/s.yaml --out " + out;
  const auto first = run_ilpo(command);
  INFO(first.output);
  REQUIRE(first.status == 0);
  const auto reference = csv_without_wall_seconds(out + "/curves.csv");
  const fs::path run = fs::path(out) / "runs" / "CartPole-v1__random__s0";
  const std::string curves = read_text(run / "curves.csv");
  const size_t last_line = curves.rfind('\n', curves.size() - 2) + 1;
  struct Damage {
    std::string name, curves, summary_file;
    bool remove_summary;
  };
  const std::vector<Damage> damages = {
      // Cut mid-row, inside the last number: every field still parses.
      {"cut in a number", curves.substr(0, curves.size() - 3), "", false},
      // Cut at a row boundary: the rows parse, the summary no longer matches them.
      {"cut at a row", curves.substr(0, last_line), "", false},
      {"summary missing", curves, "", true},
  };
  for (const Damage& d : damages) {
    INFO(d.name);
    write_text(run / "curves.csv", d.curves);
    if (d.remove_summary) fs::rename(run / "summary.csv", run / "summary.kept");
    const auto merge = run_ilpo("sweep merge " + out);
    INFO(merge.output);
    CHECK(merge.status == 2);
    CHECK_THAT(merge.output, Catch::Contains("CartPole-v1__random__s0 finished, but its results "
                                             "are damaged"));
    const auto status = run_ilpo("sweep status " + out);
    CHECK_THAT(status.output, Catch::Contains("failed: CartPole-v1__random__s0: results damaged"));
    const auto again = run_ilpo(command);
    INFO(again.output);
    CHECK(again.status == 0);
    CHECK_THAT(again.output, Catch::Contains("CartPole-v1__random__s0 finished, but its results "
                                             "are damaged"));
    CHECK(csv_without_wall_seconds(out + "/curves.csv") == reference);
    if (d.remove_summary) fs::remove(run / "summary.kept");
  }
}

TEST_CASE(
    "SIGTERM stops a sweep's runs at a safe point and the sweep exits 143, a second signal at once",
    "[sweep][cli][reliability]") {
  TempDir dir("sweep-signal");
  const auto sweep_yaml = [&](const std::string& training) {
    return training + "\ndemos: {generate: {steps: 2000}, cache_dir: " + dir.str() +
           "/demos}\nschedule: {interactions: 100, eval_every: 50, eval_episodes: 2}\n"
           "sweep:\n  seeds: 2\n";
  };
  const auto both_started = [](const fs::path& out) {
    return fs::exists(out / "runs/CartPole-v1__ilpo__s0/run.json") &&
           fs::exists(out / "runs/CartPole-v1__ilpo__s1/run.json");
  };
  {
    // ILPO polls between step-1 epochs: each run stops there, recorded as interrupted.
    write_text(dir.path / "ilpo.yaml", sweep_yaml("method: ilpo\nilpo: {epochs: 100000}"));
    const fs::path out = dir.path / "ilpo";
    IlpoChild sweep({"sweep", dir.str() + "/ilpo.yaml", "--jobs", "2", "--out", out.string()},
                    dir.path);
    REQUIRE(wait_until([&] { return both_started(out); }, sweep, 120));
    sweep.send(SIGTERM);
    const auto r = sweep.wait();
    INFO(r.describe() << "\n" << r.out << r.err);
    CHECK(r.exited);
    CHECK(r.exit_status == 143);
    CHECK_THAT(r.out, Catch::Contains("SIGTERM: stopping 2 running run(s)"));
    CHECK_THAT(r.err, Catch::Contains("run the same command again to resume"));
    const auto status = run_ilpo("sweep status " + out.string());
    CHECK_THAT(status.output, Catch::Contains("2 runs: 0 finished, 0 running, 0 failed, "
                                              "2 interrupted"));
    for (const char* run : {"runs/CartPole-v1__ilpo__s0", "runs/CartPole-v1__ilpo__s1"})
      CHECK_THAT(read_text(out / run / "run.json"), Catch::Contains("\"interrupted\""));
  }
  {
    // BC's training has no poll point, so the runs outlive the first request: a second one
    // ends the sweep at once (and its runs with it) with the second signal's status.
    write_text(dir.path / "bc.yaml", sweep_yaml("method: bc\nbc: {epochs: 100000}"));
    const fs::path out = dir.path / "bc";
    IlpoChild sweep({"sweep", dir.str() + "/bc.yaml", "--jobs", "2", "--out", out.string()},
                    dir.path);
    const auto started = [&] {
      return fs::exists(out / "runs/CartPole-v1__bc__s0/run.json") &&
             fs::exists(out / "runs/CartPole-v1__bc__s1/run.json");
    };
    REQUIRE(wait_until(started, sweep, 120));
    sweep.send(SIGTERM);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    sweep.send(SIGINT);
    const auto r = sweep.wait();
    INFO(r.describe() << "\n" << r.out << r.err);
    CHECK(r.exited);
    CHECK(r.exit_status == 130);
    // Its runs die with it (PR_SET_PDEATHSIG): no process keeps their locks.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    std::string status;
    do {
      status = run_ilpo("sweep status " + out.string()).output;
    } while (status.find("0 running") == std::string::npos &&
             std::chrono::steady_clock::now() < deadline);
    CHECK_THAT(status, Catch::Contains("0 running, 0 failed, 2 interrupted"));
  }
}

TEST_CASE("two shards running at once into one directory equal the whole sweep", "[sweep][cli]") {
  TempDir dir("sweep-shard");
  write_text(dir.path / "s.yaml", tiny_sweep_yaml(1));
  const std::string config = dir.str() + "/s.yaml";
  const auto whole = run_ilpo("sweep " + config + " --out " + dir.str() + "/whole");
  REQUIRE(whole.status == 0);
  CommandResult shard0, shard1;
  std::thread t0([&] {
    shard0 = run_ilpo("sweep " + config + " --shard 0/2 --out " + dir.str() + "/sharded");
  });
  std::thread t1([&] {
    shard1 = run_ilpo("sweep " + config + " --shard 1/2 --out " + dir.str() + "/sharded");
  });
  t0.join();
  t1.join();
  INFO(shard0.output << shard1.output);
  REQUIRE(shard0.status == 0);
  REQUIRE(shard1.status == 0);
  CHECK_THAT(shard0.output, Catch::Contains("shard 0/2 has 2"));
  CHECK(csv_without_wall_seconds(dir.path / "sharded/curves.csv") ==
        csv_without_wall_seconds(dir.path / "whole/curves.csv"));
  CHECK(read_text(dir.path / "sharded/summary.csv") == read_text(dir.path / "whole/summary.csv"));
}

TEST_CASE("a failing run is recorded and reported while the others finish", "[sweep][cli]") {
  TempDir dir("sweep-fail");
  const auto collect =
      run_ilpo("collect --env CartPole-v1 --expert scripted --steps 500 --seed 0 --out " +
               dir.str() + "/cartpole_demos");
  REQUIRE(collect.status == 0);
  // The second case trains ILPO on Acrobot from CartPole demonstrations: valid config, failing run.
  write_text(dir.path / "s.yaml",
             "method: random\n"
             "schedule: {interactions: 100, eval_every: 50, eval_episodes: 2}\n"
             "sweep:\n"
             "  seeds: 2\n"
             "  cases:\n"
             "    - {env.name: CartPole-v1}\n"
             "    - {env.name: Acrobot-v1, method: ilpo, demos.path: " +
                 dir.str() + "/cartpole_demos}\n");
  const std::string out = dir.str() + "/out";
  const auto r = run_ilpo("sweep " + dir.str() + "/s.yaml --out " + out);
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::Contains("2 of 4 runs finished") && Catch::Contains("2 failed"));
  CHECK(count_lines_with(r.output, "FAILED Acrobot-v1__ilpo__path-_tmp_") == 2);  // sanitized
  CHECK(count_lines_with(r.output, "recorded on CartPole-v1") >= 2);
  CHECK(text_lines(read_text(out + "/curves.csv")).size() == 1 + 2 * 3);
  const auto status = run_ilpo("sweep status " + out);
  INFO(status.output);
  CHECK_THAT(status.output, Catch::Contains("2 finished, 0 running, 2 failed"));
  CHECK(count_lines_with(status.output, "failed: Acrobot-v1__ilpo__") == 2);
  CHECK(count_lines_with(status.output, "recorded on CartPole-v1") == 2);
}

TEST_CASE("sweep status tells a running run (its lock held) from an interrupted one",
          "[sweep][cli]") {
  TempDir dir("sweep-status");
  write_text(dir.path / "s.yaml", tiny_sweep_yaml(1));
  const std::string out = dir.str() + "/out";
  // A dry run writes nothing, so status needs a sweep that has started.
  CHECK(run_ilpo("sweep status " + out).status == 2);
  REQUIRE(run_ilpo("sweep " + dir.str() + "/s.yaml --shard 0/4 --out " + out).status == 0);
  const fs::path runs = fs::path(out) / "runs";
  fs::create_directories(runs / "CartPole-v1__expert__s0");
  fs::create_directories(runs / "Acrobot-v1__random__max_episode_steps-50__s0");
  const std::string lock = (runs / "CartPole-v1__expert__s0/running.lock").string();
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX) == 0);
  const auto held = run_ilpo("sweep status " + out);
  INFO(held.output);
  CHECK_THAT(held.output, Catch::Contains("4 runs: 1 finished, 1 running, 0 failed, 1 interrupted, "
                                          "1 not started"));
  CHECK_THAT(held.output, Catch::Contains("running: CartPole-v1__expert__s0"));
  // A sweep leaves a run whose lock another process holds to that process.
  const auto sweep = run_ilpo("sweep " + dir.str() + "/s.yaml --out " + out);
  INFO(sweep.output);
  CHECK(sweep.status == 0);
  CHECK_THAT(sweep.output, Catch::Contains("1 running in another process"));
  ::close(fd);
  const auto released = run_ilpo("sweep status " + out);
  CHECK_THAT(released.output, Catch::Contains("3 finished, 0 running, 0 failed, 1 interrupted"));
}

TEST_CASE("with share_step1 a sweep trains step 1 once per grid point and every seed reuses it",
          "[sweep][cli]") {
  TempDir dir("sweep-step1");
  write_text(dir.path / "s.yaml",
             "demos: {generate: {steps: 2000}, cache_dir: " + dir.str() +
                 "/demos}\n"
                 "ilpo: {epochs: 1, share_step1: true}\n"
                 "schedule: {interactions: 100, eval_every: 50, eval_episodes: 2}\n"
                 "sweep:\n"
                 "  seeds: [4, 5]\n"
                 "  grid: {ilpo.latent_actions: [2, 3]}\n");
  const std::string out = dir.str() + "/out";
  const auto r = run_ilpo("sweep " + dir.str() + "/s.yaml --jobs 2 --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(count_lines_with(r.output, "step 1 step1__CartPole-v1__ilpo__latent_actions-") == 2);
  const fs::path step1 = fs::path(out) / "step1/CartPole-v1__ilpo__latent_actions-3/seed_4";
  CHECK(fs::exists(step1 / "ilpo_step1.pt"));
  for (const char* seed : {"4", "5"}) {
    const fs::path run =
        fs::path(out) / "runs" / ("CartPole-v1__ilpo__latent_actions-3__s" + std::string(seed));
    CHECK_THAT(
        read_text(run / "sweep_config.yaml"),
        Catch::Contains("step1_checkpoint: " + fs::absolute(step1 / "ilpo_step1.pt").string()));
    CHECK(fs::exists(run / ("seed_" + std::string(seed)) / "ilpo_step2.pt"));
  }
  // The demonstrations were generated once, by the sweep, before the runs.
  size_t datasets = 0;
  for (const auto& entry : fs::directory_iterator(dir.path / "demos"))
    datasets += entry.is_directory();
  CHECK(datasets == 1);
  CHECK(text_lines(read_text(out + "/curves.csv")).size() == 1 + 4 * 3);
}
