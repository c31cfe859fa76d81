#include "ilpo/data/demo_dataset.h"

#include <spdlog/spdlog.h>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "base/input_error.h"
#include "ilpo/data/hdf5_util.h"
#include "ilpo/data/metadata_json.h"

namespace ilpo::data {

namespace fs = std::filesystem;

double Episode::total_reward() const {
  double sum = 0.0;
  for (double r : rewards) sum += r;
  return sum;
}

namespace {

std::string shape_text(const std::vector<hsize_t>& dims) {
  std::string s = "(";
  for (size_t i = 0; i < dims.size(); ++i) s += (i ? ", " : "") + std::to_string(dims[i]);
  return s + (dims.size() == 1 ? ",)" : ")");
}

/// Reads and checks one HDF5 file; every error is "FILE: what".
class EpisodeReader {
 public:
  EpisodeReader(std::string file, const DatasetMetadata& metadata)
      : file_(std::move(file)), meta_(metadata), space_(metadata.env_spec.observation_space) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(file_ + ": " + what); }

  /// "float16" or "float64" when some observations were stored so (and converted); else "".
  std::string converted_floats;

  Episode read(hid_t root, int64_t index) {
    const std::string name = "episode_" + std::to_string(index);
    if (!h5::link_exists(root, name)) fail("missing group " + name);
    if (h5::object_kind(root, name) != H5I_GROUP) fail(name + " is not a group");
    h5::Handle group = h5::open_group(root, name);
    for (const char* key : {"observations", "actions", "rewards", "terminations", "truncations"}) {
      if (!h5::link_exists(group.get(), key)) fail("missing dataset " + name + "/" + key);
      if (h5::object_kind(group.get(), key) != H5I_DATASET)
        fail(name + "/" + key + " is not a dataset (nested observation spaces are not supported)");
    }

    Episode ep;
    const int64_t steps = read_actions(group.get(), name, ep);
    read_observations(group.get(), name, steps, ep);
    read_rewards(group.get(), name, steps, ep);
    ep.terminations = read_flags(group.get(), name, "terminations", steps);
    ep.truncations = read_flags(group.get(), name, "truncations", steps);

    int64_t attr = 0;
    if (h5::read_int64_attribute(group.get(), "total_steps", attr) && attr != steps)
      fail(name + " has attribute total_steps " + std::to_string(attr) + " but " +
           std::to_string(steps) + " actions");
    if (h5::read_int64_attribute(group.get(), "id", attr) && attr != index)
      fail(name + " has attribute id " + std::to_string(attr));
    return ep;
  }

 private:
  /// Checks rank-1 shape (T,) and returns T.
  int64_t rows(hid_t dataset, const std::string& what, int64_t expected) const {
    const auto dims = h5::dims(dataset);
    if (dims.size() != 1)
      fail(what + " has shape " + shape_text(dims) + ", expected one dimension");
    const auto n = static_cast<int64_t>(dims[0]);
    if (expected >= 0 && n != expected)
      fail(what + " has " + std::to_string(n) + " rows, expected " + std::to_string(expected) +
           " (one per action)");
    return n;
  }

  int64_t read_actions(hid_t group, const std::string& name, Episode& ep) const {
    const std::string what = name + "/actions";
    h5::Handle ds = h5::open_dataset(group, "actions");
    const h5::TypeInfo type = h5::type_info(ds.get());
    if (type.type_class != H5T_INTEGER)
      fail(what + " has type " + type.describe() + ", expected integers (Discrete actions)");
    const int64_t steps = rows(ds.get(), what, -1);
    if (steps == 0) fail(name + " is empty (zero-length episode)");
    ep.actions = h5::read_integers(ds.get());
    const int n = meta_.env_spec.num_actions;
    for (size_t t = 0; t < ep.actions.size(); ++t)
      if (ep.actions[t] < 0 || ep.actions[t] >= n)
        fail(what + "[" + std::to_string(t) + "] = " + std::to_string(ep.actions[t]) +
             " is outside the action space 0.." + std::to_string(n - 1));
    return steps;
  }

  void read_observations(hid_t group, const std::string& name, int64_t steps, Episode& ep) {
    const std::string what = name + "/observations";
    h5::Handle ds = h5::open_dataset(group, "observations");
    const auto dims = h5::dims(ds.get());
    const h5::TypeInfo type = h5::type_info(ds.get());
    const bool images = space_.dtype == envs::ObsDtype::UInt8;
    std::vector<hsize_t> expected{static_cast<hsize_t>(steps + 1)};
    for (int64_t d : space_.shape) expected.push_back(static_cast<hsize_t>(d));
    if (images && (type.type_class == H5T_VLEN || dims.size() == 2))
      fail(what + " has shape " + shape_text(dims) + " of " + type.describe() +
           ", not raw frames of shape " + shape_text({expected.begin() + 1, expected.end()}) +
           kJpegFramesHint);
    if (dims.size() != expected.size() ||
        !std::equal(dims.begin() + 1, dims.end(), expected.begin() + 1))
      fail(what + " has shape " + shape_text(dims) + ", but metadata.json's observation_space " +
           "says rows of shape " + shape_text({expected.begin() + 1, expected.end()}));
    if (dims[0] != expected[0])
      fail(what + " has " + std::to_string(dims[0]) + " rows, expected " +
           std::to_string(expected[0]) + " (T+1 for T = " + std::to_string(steps) + " actions)");
    if (images) {
      if (type.type_class != H5T_INTEGER || type.size != 1 || type.is_signed)
        fail(what + " has type " + type.describe() + ", but metadata.json says uint8");
      ep.pixels = h5::read_uint8(ds.get());
      return;
    }
    if (type.type_class != H5T_FLOAT)
      fail(what + " has type " + type.describe() + ", but metadata.json says float32");
    if (type.size != 4) converted_floats = "float" + std::to_string(8 * type.size);
    ep.observations = h5::read_floats(ds.get());
    const size_t width = static_cast<size_t>(space_.size());
    for (size_t i = 0; i < ep.observations.size(); ++i)
      if (!std::isfinite(ep.observations[i]))
        fail(what + " row " + std::to_string(i / width) + " holds " +
             (std::isnan(ep.observations[i]) ? "NaN" : "inf") +
             (type.size > 4 ? " (or a float64 beyond float32's range)" : ""));
  }

  void read_rewards(hid_t group, const std::string& name, int64_t steps, Episode& ep) const {
    const std::string what = name + "/rewards";
    h5::Handle ds = h5::open_dataset(group, "rewards");
    const h5::TypeInfo type = h5::type_info(ds.get());
    if (type.type_class != H5T_FLOAT && type.type_class != H5T_INTEGER)
      fail(what + " has type " + type.describe() + ", expected numbers");
    rows(ds.get(), what, steps);
    ep.rewards = h5::read_doubles(ds.get());
    for (size_t t = 0; t < ep.rewards.size(); ++t)
      if (!std::isfinite(ep.rewards[t])) fail(what + "[" + std::to_string(t) + "] is not finite");
  }

  std::vector<uint8_t> read_flags(hid_t group, const std::string& name, const char* key,
                                  int64_t steps) const {
    const std::string what = name + "/" + key;
    h5::Handle ds = h5::open_dataset(group, key);
    const h5::TypeInfo type = h5::type_info(ds.get());
    if (type.type_class != H5T_INTEGER && type.type_class != H5T_ENUM)
      fail(what + " has type " + type.describe() + ", expected bool (enum or integer 0/1)");
    rows(ds.get(), what, steps);
    std::vector<uint8_t> flags;
    flags.reserve(static_cast<size_t>(steps));
    for (int64_t v : h5::read_integers(ds.get())) {
      if (v != 0 && v != 1)
        fail(what + "[" + std::to_string(flags.size()) + "] = " + std::to_string(v) +
             ", expected 0 or 1");
      flags.push_back(static_cast<uint8_t>(v));
    }
    return flags;
  }

  std::string file_;
  const DatasetMetadata& meta_;
  const envs::ObservationSpace& space_;
};

}  // namespace

DemoDataset DemoDataset::load(const std::string& dataset_dir) {
  const fs::path dir(dataset_dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dataset_dir + ": dataset directory not found");
  const std::string meta_path = (dir / "data" / "metadata.json").string();
  const std::string h5_path = (dir / "data" / "main_data.hdf5").string();
  if (!fs::is_regular_file(meta_path, ec)) throw InputError(meta_path + ": missing");
  if (!fs::is_regular_file(h5_path, ec)) throw InputError(h5_path + ": missing");

  DemoDataset dataset;
  dataset.metadata_ = read_metadata_file(meta_path);
  const DatasetMetadata& meta = dataset.metadata_;

  h5::silence_errors();
  if (H5Fis_hdf5(h5_path.c_str()) <= 0) throw InputError(h5_path + ": not an HDF5 file");
  try {
    h5::Handle file = h5::open_file_readonly(h5_path);
    h5::Handle root = h5::open_group(file.get(), "/");
    if (meta.total_episodes == 0) throw InputError(meta_path + ": the dataset has no episodes");
    int64_t groups = 0;
    for (const std::string& name : h5::link_names(root.get()))
      if (name.rfind("episode_", 0) == 0) ++groups;
    if (groups != meta.total_episodes)
      throw InputError(meta_path + ": total_episodes is " + std::to_string(meta.total_episodes) +
                       " but main_data.hdf5 holds " + std::to_string(groups) + " episode groups");
    EpisodeReader reader(h5_path, meta);
    int64_t steps = 0;
    for (int64_t i = 0; i < meta.total_episodes; ++i) {
      dataset.episodes_.push_back(reader.read(root.get(), i));
      steps += dataset.episodes_.back().length();
    }
    if (steps != meta.total_steps)
      throw InputError(meta_path + ": total_steps is " + std::to_string(meta.total_steps) +
                       " but the episodes in main_data.hdf5 hold " + std::to_string(steps));
    // Whatever metadata.json says: the arrays' own type is what was converted.
    if (!reader.converted_floats.empty() ||
        meta.stored_observation_dtype != envs::to_string(meta.env_spec.observation_space.dtype))
      spdlog::warn(
          "{}: observations are stored as {} (metadata.json says {}); converted to float32 "
          "(ilpo trains in float32)",
          dataset_dir,
          reader.converted_floats.empty() ? meta.stored_observation_dtype : reader.converted_floats,
          meta.stored_observation_dtype);
  } catch (const h5::Error& e) {
    throw InputError(h5_path + ": " + e.what());
  }
  return dataset;
}

}  // namespace ilpo::data
