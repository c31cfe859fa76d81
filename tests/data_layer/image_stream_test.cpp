// The image batch stream against the in-memory reader: same transitions, each exactly once per
// epoch, an order fixed by the seed, and a shuffle buffer that stays within its bound.
#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <utility>
#include <vector>

#include "base/input_error.h"
#include "ilpo/data/collect.h"
#include "ilpo/data/demo_dataset.h"
#include "ilpo/data/image_batch_stream.h"
#include "ilpo/data/image_frames.h"
#include "test_support.h"

namespace ilpo::data {
namespace {

using Source = std::pair<int64_t, int64_t>;

/// A small CoinRun dataset (64 x 64, planner with noise) in `dir`.
std::string coinrun_dataset(const testing::TempDir& dir, int64_t steps) {
  CollectOptions o;
  o.steps = steps;
  o.noise = 0.3;
  o.seed = 5;
  o.clean_eval_episodes = 0;
  const std::string out = dir / "coinrun";
  collect_demonstrations("CoinRun", {{"resolution", "64"}, {"num_levels", "4"}}, "planner", o, out,
                         false);
  return out;
}

/// Every batch of one epoch, in order.
std::vector<ImageBatch> one_epoch(ImageBatchStream& stream) {
  std::vector<ImageBatch> batches;
  ImageBatch b;
  while (stream.next(b)) batches.push_back(b);
  return batches;
}

std::vector<Source> order_of(const std::vector<ImageBatch>& batches) {
  std::vector<Source> order;
  for (const auto& b : batches) order.insert(order.end(), b.sources.begin(), b.sources.end());
  return order;
}

TEST_CASE("image stream yields every transition once per epoch, equal to the reader's",
          "[data][stream]") {
  testing::TempDir dir;
  const std::string path = coinrun_dataset(dir, 300);
  const DemoDataset dataset = DemoDataset::load(path);
  const auto& space = dataset.metadata().env_spec.observation_space;
  const FrameShape frame{space.shape[0], space.shape[1], space.shape[2]};
  const int64_t f = frame.size();

  ImageBatchStreamOptions o;
  o.dataset_dir = path;
  o.batch_size = 32;
  o.epochs = 2;
  o.seed = 11;
  o.chunk_transitions = 8;
  o.buffer_chunks = 4;
  o.drop_last = false;
  ImageBatchStream stream(o);
  REQUIRE(stream.transitions() == dataset.metadata().total_steps);

  std::vector<std::vector<Source>> epochs;
  for (int epoch = 1; epoch <= 2; ++epoch) {
    const auto batches = one_epoch(stream);
    CHECK(static_cast<int64_t>(batches.size()) == stream.batches_per_epoch());
    std::map<Source, int> seen;
    std::vector<float> expected(static_cast<size_t>(2 * f));
    for (const auto& b : batches) {
      CHECK(b.epoch == epoch);
      CHECK(b.rows <= o.batch_size);
      for (int64_t i = 0; i < b.rows; ++i) {
        const auto [e, t] = b.sources[static_cast<size_t>(i)];
        ++seen[{e, t}];
        const Episode& ep = dataset.episodes()[static_cast<size_t>(e)];
        CHECK(b.actions[static_cast<size_t>(i)] == ep.actions[static_cast<size_t>(t)]);
        hwc_to_chw_unit(ep.pixels.data() + t * f, 2, frame, expected.data());
        const bool same_s =
            std::equal(expected.begin(), expected.begin() + f, b.states.begin() + i * f);
        const bool same_s2 =
            std::equal(expected.begin() + f, expected.end(), b.next_states.begin() + i * f);
        CHECK(same_s);
        CHECK(same_s2);
      }
    }
    CHECK(static_cast<int64_t>(seen.size()) == stream.transitions());
    for (const auto& [source, count] : seen) CHECK(count == 1);
    epochs.push_back(order_of(batches));
  }
  ImageBatch b;
  CHECK_FALSE(stream.next(b));    // after the last epoch
  CHECK(epochs[0] != epochs[1]);  // reshuffled every epoch

  // The shuffle buffer never held more than its bound: K chunks of (chunk + 1) frames, plus
  // the carried-over pairs.
  CHECK(stream.peak_buffered_frames() <=
        o.buffer_chunks * (o.chunk_transitions + 1) + 2 * o.batch_size);
  CHECK(stream.peak_buffered_frames() > 0);
  // ... and the whole bound is below what the decoded dataset would take in memory.
  CHECK(stream.memory_bound_bytes() < stream.transitions() * 2 * f * int64_t{sizeof(float)});

  // The same seed gives the same order; another seed another.
  ImageBatchStream again(o);
  CHECK(order_of(one_epoch(again)) == epochs[0]);
  o.seed = 12;
  ImageBatchStream other(o);
  CHECK(order_of(one_epoch(other)) != epochs[0]);
}

TEST_CASE("image stream drops the partial batch, reads chosen episodes, rejects bad input",
          "[data][stream]") {
  testing::TempDir dir;
  const std::string path = coinrun_dataset(dir, 200);
  const DemoDataset dataset = DemoDataset::load(path);
  REQUIRE(dataset.episodes().size() >= 2);

  ImageBatchStreamOptions o;
  o.dataset_dir = path;
  o.batch_size = 16;
  o.episodes = {1};
  ImageBatchStream stream(o);
  CHECK(stream.transitions() == dataset.episodes()[1].length());
  const auto batches = one_epoch(stream);
  CHECK(static_cast<int64_t>(batches.size()) == dataset.episodes()[1].length() / 16);
  for (const auto& b : batches) {
    CHECK(b.rows == 16);
    for (const auto& s : b.sources) CHECK(s.first == 1);
  }

  o.episodes = {static_cast<int64_t>(dataset.episodes().size())};
  CHECK_THROWS_AS(ImageBatchStream(o), InputError);
  o.episodes = {};
  o.batch_size = 0;
  CHECK_THROWS_AS(ImageBatchStream(o), InputError);
  o.batch_size = 8;
  o.dataset_dir = dir / "missing";
  CHECK_THROWS_AS(ImageBatchStream(o), InputError);
}

TEST_CASE("image stream can be destroyed mid-epoch", "[data][stream]") {
  testing::TempDir dir;
  ImageBatchStreamOptions o;
  o.dataset_dir = coinrun_dataset(dir, 200);
  o.batch_size = 4;
  o.epochs = 50;
  o.queue_batches = 1;
  ImageBatchStream stream(o);
  ImageBatch b;
  CHECK(stream.next(b));
  CHECK(b.rows == 4);
}  // the destructor stops the loader blocked on its full queue

}  // namespace
}  // namespace ilpo::data
