#include "ilpo/data/image_batch_stream.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <numeric>

#include "base/input_error.h"
#include "envs/random.h"
#include "ilpo/data/hdf5_util.h"
#include "ilpo/data/metadata_json.h"

namespace ilpo::data {

namespace {

// Thrown inside the loader thread when the stream is destroyed mid-epoch: unwinds its loops.
struct Stopped {};

template <class T>
void shuffle(std::vector<T>& items, envs::Rng& rng) {
  for (size_t i = items.size(); i > 1; --i)
    std::swap(items[i - 1], items[static_cast<size_t>(rng.uniform_int(static_cast<int>(i)))]);
}

std::string episode_name(int64_t episode) {
  return "episode_" + std::to_string(episode);
}

/// Rows [first, first + count) of an HDF5 uint8 dataset whose rows are frames of `frame_bytes`.
void read_frames(hid_t dataset, int64_t first, int64_t count, int64_t frame_bytes, uint8_t* out) {
  const auto dims = h5::dims(dataset);
  h5::Handle space(H5Dget_space(dataset), H5Sclose);
  std::vector<hsize_t> start(dims.size(), 0), size(dims);
  start[0] = static_cast<hsize_t>(first);
  size[0] = static_cast<hsize_t>(count);
  if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, size.data(),
                          nullptr) < 0)
    throw h5::Error("cannot select frames of a dataset");
  const hsize_t elements = static_cast<hsize_t>(count * frame_bytes);
  h5::Handle memory(H5Screate_simple(1, &elements, nullptr), H5Sclose);
  if (H5Dread(dataset, H5T_NATIVE_UINT8, memory.get(), space.get(), H5P_DEFAULT, out) < 0)
    throw h5::Error("cannot read frames");
}

}  // namespace

/// A transition waiting in the shuffle buffer: its frame s, with s' the frame right after it.
struct ImageBatchStream::Pending {
  const uint8_t* frames;
  int64_t episode, step, action;
};

ImageBatchStream::ImageBatchStream(ImageBatchStreamOptions options) : options_(std::move(options)) {
  const auto& o = options_;
  const std::string where = o.dataset_dir + ": image stream: ";
  if (o.batch_size < 1 || o.chunk_transitions < 1 || o.buffer_chunks < 1 || o.queue_batches < 1 ||
      o.epochs < 0)
    throw InputError(where +
                     "batch_size, chunk_transitions, buffer_chunks and queue_batches must be >= 1 "
                     "and epochs >= 0");
  const std::filesystem::path dir(o.dataset_dir);
  h5_path_ = (dir / "data" / "main_data.hdf5").string();
  const DatasetMetadata meta = read_metadata_file((dir / "data" / "metadata.json").string());
  spec_ = meta.env_spec;
  const auto& space = spec_.observation_space;
  if (space.dtype != envs::ObsDtype::UInt8 || space.shape.size() != 3)
    throw InputError(where + "the dataset's observations are not H x W x C uint8 images");
  frame_ = {space.shape[0], space.shape[1], space.shape[2]};

  std::vector<int64_t> episodes = o.episodes;
  if (episodes.empty()) {
    episodes.resize(static_cast<size_t>(meta.total_episodes));
    std::iota(episodes.begin(), episodes.end(), int64_t{0});
  }
  actions_.resize(static_cast<size_t>(meta.total_episodes));
  h5::silence_errors();
  try {
    h5::Handle file = h5::open_file_readonly(h5_path_);
    for (int64_t e : episodes) {
      if (e < 0 || e >= meta.total_episodes)
        throw InputError(where + "episode " + std::to_string(e) + " is not one of the " +
                         std::to_string(meta.total_episodes));
      if (!h5::link_exists(file.get(), episode_name(e)))
        throw InputError(h5_path_ + ": missing group " + episode_name(e));
      h5::Handle group = h5::open_group(file.get(), episode_name(e));
      h5::Handle acts = h5::open_dataset(group.get(), "actions");
      h5::Handle obs = h5::open_dataset(group.get(), "observations");
      auto& actions = actions_[static_cast<size_t>(e)];
      actions = h5::read_integers(acts.get());
      const int64_t steps = static_cast<int64_t>(actions.size());
      const auto dims = h5::dims(obs.get());
      if (dims.size() != 4 || static_cast<int64_t>(dims[0]) != steps + 1 ||
          static_cast<int64_t>(dims[1]) != frame_.height ||
          static_cast<int64_t>(dims[2]) != frame_.width ||
          static_cast<int64_t>(dims[3]) != frame_.channels)
        throw InputError(
            h5_path_ + ": " + episode_name(e) + "/observations is not (T+1) x H x W x C for its " +
            std::to_string(steps) + " actions and metadata.json's shape" +
            (dims.size() == 2 || h5::type_info(obs.get()).type_class == H5T_VLEN ? kJpegFramesHint
                                                                                 : ""));
      for (int64_t first = 0; first < steps; first += o.chunk_transitions)
        chunks_.push_back({e, first, std::min(o.chunk_transitions, steps - first)});
      transitions_ += steps;
    }
  } catch (const h5::Error& e) {
    throw InputError(h5_path_ + ": " + e.what());
  }
  if (transitions_ == 0) throw InputError(where + "no transitions in the chosen episodes");
  loader_ = std::thread([this] { produce(); });
}

ImageBatchStream::~ImageBatchStream() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  if (loader_.joinable()) loader_.join();
}

int64_t ImageBatchStream::batches_per_epoch() const {
  const int64_t b = options_.batch_size;
  return options_.drop_last ? transitions_ / b : (transitions_ + b - 1) / b;
}

int64_t ImageBatchStream::memory_bound_bytes() const {
  const int64_t f = frame_.size(), b = options_.batch_size;
  const int64_t stored = options_.buffer_chunks * (options_.chunk_transitions + 1) * f + 4 * b * f;
  const int64_t decoded = (options_.queue_batches + 2) * 2 * b * f * int64_t{sizeof(float)};
  return stored + decoded;
}

int64_t ImageBatchStream::peak_buffered_frames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return peak_frames_;
}

bool ImageBatchStream::next(ImageBatch& out) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return !queue_.empty() || error_ || !loader_running_; });
  if (queue_.empty()) {
    if (error_) std::rethrow_exception(error_);
    return false;  // after the last epoch
  }
  ImageBatch batch = std::move(queue_.front());
  queue_.pop_front();
  if (batch.rows == 0) {
    changed_.notify_all();
    return false;
  }
  if (out.states.capacity() > 0) spare_.push_back(std::move(out));
  out = std::move(batch);
  lock.unlock();
  changed_.notify_all();
  return true;
}

void ImageBatchStream::push(ImageBatch batch) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] {
    return stop_ || static_cast<int64_t>(queue_.size()) < options_.queue_batches;
  });
  if (stop_) throw Stopped{};
  queue_.push_back(std::move(batch));
  lock.unlock();
  changed_.notify_all();
}

void ImageBatchStream::produce() {
  try {
    h5::Handle file = h5::open_file_readonly(h5_path_);
    for (int epoch = 1; epoch <= options_.epochs; ++epoch) produce_epoch(epoch, file.get());
  } catch (const Stopped&) {
  } catch (const h5::Error& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = std::make_exception_ptr(InputError(h5_path_ + ": " + e.what()));
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = std::current_exception();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    loader_running_ = false;
  }
  changed_.notify_all();
}

void ImageBatchStream::produce_epoch(int epoch, int64_t file_id) {
  const auto file = static_cast<hid_t>(file_id);
  const int64_t f = frame_.size(), batch = options_.batch_size;
  envs::Rng rng(envs::derive_seed(options_.seed, static_cast<uint64_t>(epoch)));
  std::vector<size_t> order(chunks_.size());
  std::iota(order.begin(), order.end(), size_t{0});
  shuffle(order, rng);

  std::vector<uint8_t> carry;    // frame pairs (s, s') of transitions carried over
  std::vector<Pending> carried;  // pointing into `carry`
  for (size_t g = 0; g < order.size(); g += static_cast<size_t>(options_.buffer_chunks)) {
    const size_t end = std::min(order.size(), g + static_cast<size_t>(options_.buffer_chunks));
    int64_t frames = 0;
    for (size_t i = g; i < end; ++i) frames += chunks_[order[i]].count + 1;
    std::vector<uint8_t> buffer(static_cast<size_t>(frames * f));
    std::vector<Pending> pending = carried;
    uint8_t* write = buffer.data();
    for (size_t i = g; i < end; ++i) {
      const Chunk& c = chunks_[order[i]];
      h5::Handle group = h5::open_group(file, episode_name(c.episode));
      h5::Handle obs = h5::open_dataset(group.get(), "observations");
      read_frames(obs.get(), c.first, c.count + 1, f, write);  // s_first .. s_{first+count}
      const auto& actions = actions_[static_cast<size_t>(c.episode)];
      for (int64_t t = 0; t < c.count; ++t)
        pending.push_back(
            {write + t * f, c.episode, c.first + t, actions[static_cast<size_t>(c.first + t)]});
      write += (c.count + 1) * f;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      peak_frames_ = std::max(peak_frames_, frames + 2 * static_cast<int64_t>(carried.size()));
    }
    shuffle(pending, rng);
    const int64_t full = static_cast<int64_t>(pending.size()) / batch;
    for (int64_t b = 0; b < full; ++b) emit(pending, b * batch, batch, epoch);
    // Fewer than one batch is left: copy those frame pairs out so the buffer can go.
    const int64_t rest = static_cast<int64_t>(pending.size()) - full * batch;
    std::vector<uint8_t> next_carry(static_cast<size_t>(rest * 2 * f));
    std::vector<Pending> next_carried;
    for (int64_t i = 0; i < rest; ++i) {
      Pending p = pending[static_cast<size_t>(full * batch + i)];
      std::memcpy(next_carry.data() + i * 2 * f, p.frames, static_cast<size_t>(2 * f));
      p.frames = next_carry.data() + i * 2 * f;
      next_carried.push_back(p);
    }
    carry = std::move(next_carry);
    carried = std::move(next_carried);
  }
  if (!options_.drop_last && !carried.empty())
    emit(carried, 0, static_cast<int64_t>(carried.size()), epoch);
  ImageBatch end_of_epoch;
  end_of_epoch.epoch = epoch;
  push(std::move(end_of_epoch));
}

void ImageBatchStream::emit(std::vector<Pending>& pending, int64_t begin, int64_t count,
                            int epoch) {
  ImageBatch batch;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) throw Stopped{};
    if (!spare_.empty()) {
      batch = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  const int64_t f = frame_.size();
  batch.rows = count;
  batch.epoch = epoch;
  batch.states.resize(static_cast<size_t>(count * f));
  batch.next_states.resize(static_cast<size_t>(count * f));
  batch.actions.resize(static_cast<size_t>(count));
  batch.sources.resize(static_cast<size_t>(count));
  for (int64_t i = 0; i < count; ++i) {
    const Pending& p = pending[static_cast<size_t>(begin + i)];
    hwc_to_chw_unit(p.frames, 1, frame_, batch.states.data() + i * f);
    hwc_to_chw_unit(p.frames + f, 1, frame_, batch.next_states.data() + i * f);
    batch.actions[static_cast<size_t>(i)] = p.action;
    batch.sources[static_cast<size_t>(i)] = {p.episode, p.step};
  }
  push(std::move(batch));
}

}  // namespace ilpo::data
