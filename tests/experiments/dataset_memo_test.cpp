// The per-process memo of datasets that a sweep's forked runs share: read once, and read again
// when the files change.
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "experiments/cli_support.h"
#include "experiments/runner/dataset_memo.h"
#include "experiments/runner/run_record.h"

namespace fs = std::filesystem;

TEST_CASE("a memoized dataset is read once and again after its files change", "[sweep][memo]") {
  TempDir dir("dataset-memo");
  const std::string a = dir.str() + "/a", b = dir.str() + "/b";
  for (const auto& [out, seed] : {std::pair{a, 0}, std::pair{b, 1}})
    REQUIRE(run_ilpo("collect --env CartPole-v1 --expert scripted --steps 300 --seed " +
                     std::to_string(seed) + " --out " + out)
                .status == 0);
  const auto first = ilpo::runner::memoized_dataset(a);
  CHECK(ilpo::runner::memoized_dataset(a) == first);  // the same object: not read again
  CHECK(ilpo::runner::memoized_dataset(a + "/") == first);
  const std::string checksum = ilpo::runner::memoized_checksum(a);
  CHECK(checksum == ilpo::runner::dataset_checksum(a));

  // Another dataset copied over this one (other size, later mtime): read afresh.
  for (const char* name : {"metadata.json", "main_data.hdf5"})
    fs::copy_file(fs::path(b) / "data" / name, fs::path(a) / "data" / name,
                  fs::copy_options::overwrite_existing);
  const auto second = ilpo::runner::memoized_dataset(a);
  CHECK(second != first);
  const auto first_value = [](const auto& d) { return d->episodes().at(0).observations.at(0); };
  CHECK(first_value(second) == first_value(ilpo::runner::memoized_dataset(b)));
  CHECK(first_value(second) != first_value(first));
  CHECK(ilpo::runner::memoized_checksum(a) == ilpo::runner::dataset_checksum(b));
  CHECK(ilpo::runner::memoized_checksum(a) != checksum);

  // A dataset that is gone is reported as DemoDataset::load reports it, not served from memory.
  fs::remove_all(a);
  CHECK_THROWS_AS(ilpo::runner::memoized_dataset(a), ilpo::InputError);
}
