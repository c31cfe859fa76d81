// The sbatch scripts and array layout of `ilpo sweep --slurm` (no Slurm needed).
#include <catch2/catch.hpp>

#include "experiments/slurm/slurm_job.h"

using namespace ilpo::slurm;

TEST_CASE("array ranges compress sorted indices", "[slurm]") {
  CHECK(array_ranges({}) == "");
  CHECK(array_ranges({4}) == "4");
  CHECK(array_ranges({3, 0, 1, 2, 7, 9, 10, 9}) == "0-3,7,9-10");
}

TEST_CASE("one array task per run while the sweep fits MaxArraySize", "[slurm]") {
  const ArrayLayout all = array_layout(6, {0, 1, 2, 3, 4, 5}, 1001);
  CHECK(all.shards == 6);
  CHECK(all.tasks == std::vector<size_t>{0, 1, 2, 3, 4, 5});
  // A re-submission lists exactly the unfinished runs.
  const ArrayLayout rest = array_layout(6, {1, 4}, 1001);
  CHECK(rest.shards == 6);
  CHECK(rest.tasks == std::vector<size_t>{1, 4});
  CHECK(array_layout(6, {}, 1001).tasks.empty());
}

TEST_CASE("larger sweeps become MaxArraySize - 1 shards", "[slurm]") {
  const ArrayLayout layout = array_layout(10, {0, 2, 3, 5, 9}, 5);
  CHECK(layout.shards == 4);                               // indices 0..3
  CHECK(layout.tasks == std::vector<size_t>{0, 1, 2, 3});  // runs 5 and 9 are in shard 1
}

TEST_CASE("the array script runs one shard per task with the sweep's own arguments", "[slurm]") {
  SweepJob job;
  job.name = "demo";
  job.ilpo_binary = "/opt/ilpo/bin/ilpo";
  job.sweep_args = {"configs/a b.yaml", "--set", "seeds=3"};
  job.out_dir = "/scratch/out";
  job.total_runs = 6;
  job.unfinished_runs = {0, 1, 2, 5};
  SlurmOptions options;
  options.partition = "short";
  options.time = "01:00:00";
  options.cpus_per_task = 2;
  options.mem = "4G";
  options.max_parallel = 3;
  options.sbatch_args = {"--qos=low"};
  const std::string script = array_script(job, options, array_layout(6, job.unfinished_runs, 1001));
  CHECK(script.rfind("#!/bin/bash\n", 0) == 0);
  for (const char* line :
       {"#SBATCH --array=0-2,5%3\n", "#SBATCH --requeue\n", "#SBATCH --partition=short\n",
        "#SBATCH --time=01:00:00\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --mem=4G\n",
        "#SBATCH --qos=low\n", "#SBATCH --output=/scratch/out/slurm/logs/task_%a.out\n",
        "#SBATCH --open-mode=append\n"}) {
    INFO(line);
    CHECK(script.find(line) != std::string::npos);
  }
  CHECK(script.find("exec /opt/ilpo/bin/ilpo sweep 'configs/a b.yaml' --set seeds=3 --out "
                    "/scratch/out --shard \"$SLURM_ARRAY_TASK_ID/6\"") != std::string::npos);
  // #SBATCH lines are only read before the first command.
  CHECK(script.find("#SBATCH") < script.find("set -euo pipefail"));
  CHECK(script.rfind("#SBATCH") < script.find("set -euo pipefail"));

  const std::string prepare = prepare_script(job, options);
  CHECK(prepare.find("--prepare-only") != std::string::npos);
  CHECK(prepare.find("--array") == std::string::npos);
}

TEST_CASE("shell quoting survives spaces and quotes", "[slurm]") {
  CHECK(shell_quote("plain/path-1.yaml") == "plain/path-1.yaml");
  CHECK(shell_quote("a b") == "'a b'");
  CHECK(shell_quote("it's") == "'it'\\''s'");
  CHECK(shell_quote("") == "''");
}
