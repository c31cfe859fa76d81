// Compiled into ilpo_core (it makes tensors); the reading is ImageBatchStream's.
#include <algorithm>

#include "ilpo/data/image_batch_stream.h"
#include "ilpo/data/image_subset.h"

namespace ilpo::data {

Transitions load_image_transitions(const std::string& dataset_dir,
                                   const std::vector<int64_t>& episodes, int64_t max_rows,
                                   uint64_t seed) {
  ImageBatchStreamOptions o;
  o.dataset_dir = dataset_dir;
  o.episodes = episodes;
  o.seed = seed;
  o.drop_last = false;
  ImageBatchStream stream(o);
  const int64_t rows = std::min(max_rows, stream.transitions());
  std::vector<int64_t> shape{rows};
  for (int64_t d : stream.chw_shape()) shape.push_back(d);
  Transitions out;
  out.states = torch::empty(shape, torch::kFloat32);
  out.next_states = torch::empty(shape, torch::kFloat32);
  out.actions = torch::empty({rows}, torch::kInt64);
  out.rewards = torch::zeros({rows}, torch::kFloat32);  // streams do not carry rewards
  const int64_t f = stream.frame().size();
  ImageBatch batch;
  int64_t filled = 0;
  while (filled < rows && stream.next(batch)) {
    const int64_t take = std::min(batch.rows, rows - filled);
    std::copy_n(batch.states.data(), take * f, out.states.data_ptr<float>() + filled * f);
    std::copy_n(batch.next_states.data(), take * f, out.next_states.data_ptr<float>() + filled * f);
    std::copy_n(batch.actions.data(), take, out.actions.data_ptr<int64_t>() + filled);
    filled += take;
  }
  return out;
}

}  // namespace ilpo::data
