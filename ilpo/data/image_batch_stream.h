#pragma once
/// Shuffled minibatches of image transitions (s, s', a) read straight from a dataset's HDF5 file
/// with bounded memory, decoded to float CHW in [0, 1] on a background thread (no LibTorch here).
///
/// How it shuffles: the chosen episodes' transitions are cut into chunks of `chunk_transitions`
/// consecutive rows. Every epoch the chunk order is shuffled; chunks are then read `buffer_chunks`
/// at a time into a shuffle buffer, whose transitions (plus fewer than one batch carried over
/// from the previous buffer) are shuffled and cut into batches. Every transition appears exactly
/// once per epoch; the order depends only on the seed and the epoch.
///
/// Memory (frames of F bytes, batch B): at most buffer_chunks x (chunk_transitions + 1) stored
/// frames in the shuffle buffer, 4 x B carried frames (the old and the new carry while one is
/// copied), and (queue_batches + 2) decoded batches
/// of 2 x B x F x 4 bytes (queued, being filled, held by the consumer). ImageBatchStream::
/// memory_bound_bytes() reports it; with the defaults and B = 100: about 51 MB at 64 x 64 x 3,
/// 203 MB at 128 x 128 x 3 (mostly the decoded float batches).
///
/// The background thread is the only one touching the HDF5 file while the stream lives.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "envs/env_spec.h"
#include "ilpo/data/image_frames.h"

namespace ilpo::data {

struct ImageBatchStreamOptions {
  std::string dataset_dir;
  std::vector<int64_t> episodes;  ///< which episodes (e.g. a training split); empty: all
  int64_t batch_size = 100;
  int epochs = 1;
  uint64_t seed = 0;
  int64_t chunk_transitions = 32;  ///< consecutive transitions read as one piece
  int64_t buffer_chunks = 16;      ///< chunks shuffled together
  int64_t queue_batches = 2;       ///< decoded batches waiting for the consumer
  /// Drop each epoch's last partial batch (as the in-memory step 1 does); false yields it.
  bool drop_last = true;
};

/// One minibatch: `rows` transitions, states and next states as rows x C x H x W floats.
struct ImageBatch {
  int64_t rows = 0;
  int epoch = 0;  ///< 1-based
  std::vector<float> states;
  std::vector<float> next_states;
  std::vector<int64_t> actions;
  /// Which transitions these are, as (episode, step) pairs, for checks and diagnostics.
  std::vector<std::pair<int64_t, int64_t>> sources;
};

class ImageBatchStream {
 public:
  /// Opens the dataset and reads its episode lengths and actions (not its frames); starts the
  /// loader thread. Throws ilpo::InputError, "FILE: what", for a dataset that is not an image
  /// dataset, a missing episode, or an options field out of range.
  explicit ImageBatchStream(ImageBatchStreamOptions options);
  ~ImageBatchStream();
  ImageBatchStream(const ImageBatchStream&) = delete;
  ImageBatchStream& operator=(const ImageBatchStream&) = delete;

  /// The next batch of the current epoch into `out` (its buffers are reused); false at the end
  /// of an epoch (the next call starts the next epoch) and after the last one. Rethrows what the
  /// loader thread threw.
  bool next(ImageBatch& out);

  const envs::EnvSpec& spec() const { return spec_; }
  const FrameShape& frame() const { return frame_; }
  /// {C, H, W}: the shape of one decoded state.
  std::vector<int64_t> chw_shape() const { return {frame_.channels, frame_.height, frame_.width}; }
  int64_t transitions() const { return transitions_; }
  /// Batches per epoch (counting a partial one when drop_last is false).
  int64_t batches_per_epoch() const;
  /// The most bytes of frames and decoded batches the stream holds at once (see the header).
  int64_t memory_bound_bytes() const;
  /// The most frames the shuffle buffer held so far (the measured side of memory_bound_bytes).
  int64_t peak_buffered_frames() const;

 private:
  struct Chunk {
    int64_t episode, first, count;
  };
  struct Pending;
  void produce();
  void produce_epoch(int epoch, int64_t file_id);  ///< file_id: the open HDF5 file's hid_t
  void emit(std::vector<Pending>& pending, int64_t begin, int64_t count, int epoch);
  void push(ImageBatch batch);

  ImageBatchStreamOptions options_;
  std::string h5_path_;
  envs::EnvSpec spec_;
  FrameShape frame_;
  std::vector<Chunk> chunks_;
  std::vector<std::vector<int64_t>> actions_;  ///< per dataset episode (empty when not chosen)
  int64_t transitions_ = 0;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<ImageBatch> queue_;   ///< rows == 0 marks the end of an epoch
  std::vector<ImageBatch> spare_;  ///< consumed batches whose buffers the loader reuses
  std::exception_ptr error_;
  bool stop_ = false;
  bool loader_running_ = true;
  int64_t peak_frames_ = 0;
  std::thread loader_;
};

}  // namespace ilpo::data
