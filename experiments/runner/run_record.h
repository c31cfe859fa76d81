#pragma once
/// run.json: what a results directory holds and how it came about. Written atomically when the
/// run starts (status "running"), after every finished seed, and at the end.
///
///   status            running | finished | failed | interrupted | diverged
///   reason            one line, when the status is not running or finished
///   config            the resolved config (config.yaml in the same directory), the config file
///                     named on the command line and the --set overrides
///   build             project version, git commit of the source tree, LibTorch version, BLAS
///   dataset           id, path and checksum of the demonstrations (methods that use them)
///   seeds             every seed of the config; finished_seeds those whose rows are final;
///                     step1_saved_seeds those whose seed_S/ilpo_step1.pt this run wrote
///   host              hostname, CPU model, thread settings, the device the networks ran on
///                     (cpu, cuda:N) and for CUDA the GPU's model and what this LibTorch sees
///   started / ended   ISO 8601 UTC
///
/// The dataset checksum is "fnv1a64w:" and 16 hex digits: 64-bit FNV-1a over the dataset's
/// files (data/metadata.json, then data/main_data.hdf5), each contributing its name, its size
/// and its bytes taken as little-endian 64-bit words (the last word zero-padded). Words instead
/// of bytes make it about eight times faster than byte-wise FNV-1a (image datasets run to GBs);
/// it detects changed data, it is no defence against deliberate collisions.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ilpo::runner {

struct RunRecord {
  std::string status = "running";
  std::string reason;
  std::string config_path;         ///< results directory's config.yaml
  std::string source_config_path;  ///< the file named on the command line ("" for defaults)
  std::vector<std::string> overrides;
  std::string project_version;
  std::string git_commit;  ///< "unknown" when the source tree is not found
  std::string torch_version;
  std::string blas;  ///< common::blas_description()
  std::string dataset_id;
  std::string dataset_path;
  std::string dataset_checksum;
  std::vector<uint64_t> seeds;
  std::vector<uint64_t> finished_seeds;
  std::vector<uint64_t> step1_saved_seeds;
  std::string hostname;
  std::string cpu_model;
  int threads = 1;               ///< the config's thread count (LibTorch intra-op threads)
  std::string omp_threads;       ///< OMP_NUM_THREADS as set in the environment ("" if unset)
  std::string openblas_threads;  ///< OPENBLAS_NUM_THREADS
  std::string device;            ///< the config's device resolved: "cpu", "cuda:0", ...
  std::string gpu;               ///< the CUDA device's model ("" on the CPU or when unknown)
  std::string cuda;              ///< common::cuda_description(): "none" without CUDA
  std::string started;
  std::string ended;
  /// Wall seconds by phase (runner::PhaseTimes), written when the run ends; empty before.
  std::map<std::string, double> phase_seconds;
};

/// Fills the build and host fields (version, commit, LibTorch, BLAS, hostname, CPU, thread
/// variables, and the device that `device_name` ("cpu", "cuda", "auto", ...) resolves to).
void describe_build_and_host(RunRecord& record, const std::string& device_name);

std::string to_json(const RunRecord& record);
/// Reads a run.json written by to_json; nullopt when it is missing or unreadable (a damaged
/// record is treated as no record: the run then starts afresh).
std::optional<RunRecord> read_run_record(const std::string& path);

/// Now, as "2024-05-01T12:00:00Z".
std::string utc_now_iso8601();

/// The checksum described above of the dataset directory's data files. Throws ilpo::InputError
/// naming the file when one cannot be read.
std::string dataset_checksum(const std::string& dataset_dir);

/// The git commit checked out in the source tree this binary was built from (found through the
/// path of this source file), read from .git without running git; "unknown" when not found.
std::string source_git_commit();

/// What a dataset's Minari code_permalink says by default: "ilpo VERSION, git commit SHA" (the
/// project has no public URL to link to; `ilpo collect --code-permalink URL` sets one).
std::string default_code_permalink();

}  // namespace ilpo::runner
