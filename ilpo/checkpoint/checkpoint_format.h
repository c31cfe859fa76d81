#pragma once
/// ilpo's self-describing checkpoints (ILPO's step 1 and step 2, BC, BCO, LAPO): each file holds
/// a format tag, a version, the options its networks were built with and their weights. Values are
/// read by key with errors that name the file and the key, since a damaged file can hold anything
/// under any key; weights are checked against the module the options build, since LibTorch would
/// take a stored tensor of any shape or type.

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "base/input_error.h"
#include "ilpo/checkpoint/archive_file.h"

namespace ilpo::checkpoint {

/// The version every format tag is written with; a file of another one is refused.
constexpr int64_t kCheckpointVersion = 1;

struct Reader {
  torch::serialize::InputArchive& archive;
  const std::string& path;

  c10::IValue value(const std::string& key);
  /// `key`'s value, which must pass `is_type`.
  template <typename IsType>
  c10::IValue typed(const std::string& key, IsType is_type, const char* expected) {
    c10::IValue v = value(key);
    if (!is_type(v))
      throw InputError(path + ": damaged checkpoint: '" + key + "' is not " + expected);
    return v;
  }
  /// For keys added after version 1: files written before them hold the fallback's behaviour.
  template <typename IsType>
  std::optional<c10::IValue> typed_or_none(const std::string& key, IsType is_type,
                                           const char* expected) {
    c10::IValue v;
    if (!archive.try_read(key, v)) return std::nullopt;
    if (!is_type(v))
      throw InputError(path + ": damaged checkpoint: '" + key + "' is not " + expected);
    return v;
  }

  int64_t integer(const std::string& key);
  double real(const std::string& key);
  bool boolean(const std::string& key);
  std::string string(const std::string& key);
  bool boolean_or(const std::string& key, bool fallback);
  int64_t integer_or(const std::string& key, int64_t fallback);
  double real_or(const std::string& key, double fallback);
  std::string string_or(const std::string& key, const std::string& fallback);
  std::vector<int64_t> ints(const std::string& key);
  /// A tensor whose stored bytes cover its shape.
  torch::Tensor tensor(const std::string& key);
  torch::serialize::InputArchive nested(const std::string& key);
};

/// Runs `read`, reporting any error it meets other than ilpo::InputError as a damaged `path`.
template <typename Read>
auto reading(const std::string& path, Read read) {
  try {
    return read();
  } catch (...) {
    rethrow_as_damaged(path, "damaged checkpoint");
  }
}

/// The format tag of an opened archive, "" when it has none (not written by ilpo, or by a
/// version that did not tag it).
std::string format_tag(torch::serialize::InputArchive& archive);

/// Opens `path` (load_archive_file) and checks that it is a checkpoint of `format` and of
/// kCheckpointVersion; throws InputError naming the file otherwise.
torch::serialize::InputArchive open_checkpoint(const std::string& path, const std::string& format);

/// Writes the format tag and kCheckpointVersion into a checkpoint's root archive.
void write_checkpoint_header(torch::serialize::OutputArchive& root, const std::string& format);

/// Network sizes a damaged file could set to anything: each must be a plausible layer width, and
/// the observation shape plausible too. Throws InputError naming `what`.
void check_sizes(const Reader& r, const std::string& what, std::initializer_list<int64_t> sizes,
                 const std::vector<int64_t>& observation_shape);

/// Loads `key`'s weights into `module`, which was built from the checkpoint's options: every
/// parameter and buffer must be there with the shape and type the module was built with.
void load_weights(torch::nn::Module& module, Reader& r, const std::string& key);

/// Networks built from one options archive, as BC, BCO and LAPO save them: the header, `options`
/// under `options_key` and each module's weights under its name. Written atomically; throws
/// ilpo::InputError when the file cannot be written.
void save_modules_checkpoint(
    const std::string& path, const std::string& format, const std::string& options_key,
    torch::serialize::OutputArchive& options,
    const std::vector<std::pair<std::string, const torch::nn::Module*>>& modules);

/// The other way: opens a checkpoint of `format`, reads the options under `options_key` with
/// `read_options(Reader)`, builds a `ModuleHolder` from them and loads its weights from
/// `weights_key`; on `device`, in eval mode. Throws ilpo::InputError naming the file.
template <typename ModuleHolder, typename ReadOptions>
ModuleHolder load_module(const std::string& path, const std::string& format,
                         const std::string& options_key, const std::string& weights_key,
                         ReadOptions read_options, const c10::Device& device) {
  return reading(path, [&] {
    torch::serialize::InputArchive root = open_checkpoint(path, format);
    Reader r{root, path};
    torch::serialize::InputArchive options = r.nested(options_key);
    ModuleHolder module(read_options(Reader{options, path}));
    load_weights(*module, r, weights_key);
    module->to(device);
    module->eval();
    return module;
  });
}

}  // namespace ilpo::checkpoint
