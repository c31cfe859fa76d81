#include "ilpo/data/dataset_writer.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <stdexcept>

#include "base/input_error.h"
#include "ilpo/data/hdf5_util.h"
#include "ilpo/data/metadata_json.h"

namespace ilpo::data {

namespace fs = std::filesystem;

struct DatasetWriter::File {
  std::string path;
  h5::Handle file;
  h5::Handle bool_type;
};

namespace {

bool looks_like_dataset(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec) || fs::is_symlink(dir, ec)) return false;
  if (fs::is_empty(dir, ec)) return true;
  return fs::exists(dir / "data" / "metadata.json", ec) ||
         fs::exists(dir / "data" / "main_data.hdf5", ec);
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

}  // namespace

DatasetWriter::DatasetWriter(std::string dataset_dir, const envs::EnvSpec& spec, bool overwrite)
    : dataset_dir_(std::move(dataset_dir)), spec_(spec) {
  if (dataset_dir_.empty()) throw InputError("dataset directory: empty path");
  std::error_code ec;
  fs::path target = fs::absolute(dataset_dir_, ec).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();  // "out/" -> "out"
  final_dir_ = target.string();

  if (fs::exists(fs::symlink_status(target, ec))) {
    if (!overwrite) throw InputError(dataset_dir_ + " exists; pass --overwrite");
    if (!looks_like_dataset(target))
      throw InputError(dataset_dir_ +
                       " exists and does not look like a dataset (no data/metadata.json); "
                       "refusing to replace it");
    replace_existing_ = true;
  }

  const fs::path parent = target.parent_path();
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    throw InputError(dataset_dir_ + ": cannot create the parent directory " + parent.string() +
                     (ec ? " (" + ec.message() + ")" : ""));
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw InputError(dataset_dir_ + ": the parent directory " + parent.string() +
                     " is not writable (" + std::strerror(errno) + ")");

  const fs::path temp =
      parent / (target.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(temp, ec);  // a stale one of ours (same name, same pid)
  ec.clear();
  if (!fs::create_directories(temp / "data", ec) || ec)
    throw InputError(dataset_dir_ + ": cannot create " + temp.string() +
                     (ec ? " (" + ec.message() + ")" : ""));
  temp_dir_ = temp.string();

  file_ = std::make_unique<File>();
  file_->path = (temp / "data" / "main_data.hdf5").string();
  try {
    file_->file = h5::create_file(file_->path);
    file_->bool_type = h5::make_bool_type();
  } catch (const h5::Error& e) {
    discard();
    throw InputError(dataset_dir_ + ": " + e.what());
  }
}

DatasetWriter::~DatasetWriter() {
  if (!finished_) discard();
}

void DatasetWriter::discard() noexcept {
  if (file_) {
    file_->bool_type.reset();
    file_->file.reset();
    file_.reset();
  }
  if (!temp_dir_.empty()) {
    std::error_code ec;
    fs::remove_all(temp_dir_, ec);
    temp_dir_.clear();
  }
}

void DatasetWriter::validate(const Episode& ep) const {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("DatasetWriter::add_episode (episode " + std::to_string(episodes_) +
                                "): " + what);
  };
  const int64_t steps = ep.length();
  if (steps == 0) fail("zero-length episode");
  const auto rows = static_cast<size_t>(steps + 1);
  const auto width = static_cast<size_t>(spec_.observation_space.size());
  if (ep.rewards.size() != ep.actions.size() || ep.terminations.size() != ep.actions.size() ||
      ep.truncations.size() != ep.actions.size())
    fail("rewards, terminations and truncations must have one entry per action");
  if (spec_.observation_space.dtype == envs::ObsDtype::UInt8) {
    if (ep.pixels.size() != rows * width || !ep.observations.empty())
      fail("expected " + std::to_string(rows) + " image frames in `pixels` (T+1), got " +
           std::to_string(ep.pixels.size()) + " bytes");
  } else {
    if (ep.observations.size() != rows * width || !ep.pixels.empty())
      fail("expected " + std::to_string(rows) + " observation rows (T+1), got " +
           std::to_string(ep.observations.size()) + " values of width " + std::to_string(width));
    for (float v : ep.observations)
      if (!std::isfinite(v)) fail("non-finite observation");
  }
  for (int64_t a : ep.actions)
    if (a < 0 || a >= spec_.num_actions) fail("action " + std::to_string(a) + " out of range");
  for (size_t t = 0; t < ep.actions.size(); ++t)
    if (ep.terminations[t] > 1 || ep.truncations[t] > 1) fail("flags must be 0 or 1");
}

void DatasetWriter::add_episode(const Episode& ep) {
  if (finished_ || !file_) throw std::logic_error("DatasetWriter::add_episode after finish");
  validate(ep);
  const auto steps = static_cast<hsize_t>(ep.length());
  const std::string name = "episode_" + std::to_string(episodes_);
  try {
    h5::Handle group = h5::create_group(file_->file.get(), name);
    h5::write_int64_attribute(group.get(), "id", episodes_);
    h5::write_int64_attribute(group.get(), "total_steps", ep.length());

    std::vector<hsize_t> shape{steps + 1};
    for (int64_t d : spec_.observation_space.shape) shape.push_back(static_cast<hsize_t>(d));
    if (spec_.observation_space.dtype == envs::ObsDtype::UInt8) {
      h5::DatasetLayout layout{shape, 4};
      layout.chunk[0] = 1;  // one frame per chunk
      h5::write_dataset(group.get(), "observations", H5T_STD_U8LE, H5T_NATIVE_UINT8, shape,
                        ep.pixels.data(), layout);
    } else {
      h5::write_dataset(group.get(), "observations", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, shape,
                        ep.observations.data());
    }
    h5::write_dataset(group.get(), "actions", H5T_STD_I64LE, H5T_NATIVE_INT64, {steps},
                      ep.actions.data());
    h5::write_dataset(group.get(), "rewards", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {steps},
                      ep.rewards.data());
    // uint8 0/1 has the same bytes as the int8 enum values FALSE/TRUE.
    const hid_t flag = file_->bool_type.get();
    h5::write_dataset(group.get(), "terminations", flag, flag, {steps}, ep.terminations.data());
    h5::write_dataset(group.get(), "truncations", flag, flag, {steps}, ep.truncations.data());
    if (!group.close() || H5Fflush(file_->file.get(), H5F_SCOPE_LOCAL) < 0)
      throw h5::Error("cannot flush " + name + " (disk full?)");
  } catch (const h5::Error& e) {
    throw InputError(file_->path + ": " + e.what());
  }
  ++episodes_;
  steps_ += ep.length();
}

void DatasetWriter::finish(const DatasetProvenance& provenance) {
  if (finished_ || !file_) throw std::logic_error("DatasetWriter::finish called twice");
  if (episodes_ == 0) throw std::logic_error("DatasetWriter::finish: no episodes were added");
  struct Cleanup {  // the writer is finished whatever happens below
    DatasetWriter* w;
    ~Cleanup() {
      w->discard();
      w->finished_ = true;
    }
  } cleanup{this};

  file_->bool_type.reset();
  if (!file_->file.close()) throw InputError(file_->path + ": cannot close (disk full?)");

  DatasetMetadata meta;
  meta.provenance = provenance;
  if (meta.provenance.env_name.empty()) meta.provenance.env_name = spec_.name;
  std::string& id = meta.provenance.dataset_id;
  if (id.empty()) id = "ilpo/" + minari_id_part(spec_.name, /*drop_version=*/true) + "-v0";
  if (!is_minari_dataset_id(id))
    throw std::invalid_argument("DatasetWriter::finish: dataset_id '" + id +
                                "' is not of Minari's form NAMESPACE/NAME-vN");
  meta.provenance.ilpo_version = ilpo_version();
  meta.provenance.created = utc_now();
  meta.env_spec = spec_;
  meta.total_episodes = episodes_;
  meta.total_steps = steps_;
  write_metadata_file((fs::path(temp_dir_) / "data" / "metadata.json").string(), meta);

  std::error_code ec;
  const fs::path target(final_dir_);
  fs::path old;
  if (replace_existing_ && fs::exists(fs::symlink_status(target, ec))) {
    old =
        target.parent_path() / (target.filename().string() + ".old-" + std::to_string(::getpid()));
    fs::remove_all(old, ec);
    fs::rename(target, old, ec);
    if (ec)
      throw InputError(dataset_dir_ + ": cannot move the old dataset aside (" + ec.message() + ")");
  }
  fs::rename(temp_dir_, target, ec);
  if (ec) {
    std::error_code restore;
    if (!old.empty()) fs::rename(old, target, restore);
    throw InputError(dataset_dir_ + ": cannot move the new dataset into place (" + ec.message() +
                     ")");
  }
  temp_dir_.clear();  // now the dataset itself: Cleanup must not delete it
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace ilpo::data
