#include "ilpo/checkpoint/archive_file.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <set>
#include <system_error>
#include <utility>
#include <vector>

#include "base/input_error.h"
#include "ilpo/checkpoint/zip_integrity.h"
#include "base/atomic_file.h"

namespace ilpo::checkpoint {
namespace {

std::string serialise(torch::serialize::OutputArchive& archive) {
  std::string bytes;
  // Into memory: LibTorch's file writer throws from its destructor when a write fails (a full
  // disk), which terminates the process; appending to a string cannot fail that way.
  archive.save_to([&bytes](const void* data, size_t size) {
    bytes.append(static_cast<const char*>(data), size);
    return size;
  });
  return bytes;
}

// LibTorch's messages run over many lines (source excerpts); an error is one line.
std::string first_line(const std::string& text) {
  const size_t start = text.find_first_not_of("\n ");
  if (start == std::string::npos) return text;
  return text.substr(start, text.find('\n', start) - start);
}

// Every tensor an archive holds, at any depth (a module's parameters and the values written),
// with its key path ("latent_model.policy.weight").
void collect_tensors(torch::serialize::InputArchive& archive, const std::string& prefix,
                     std::vector<std::pair<std::string, torch::Tensor>>& out) {
  for (const std::string& key : archive.keys()) {
    c10::IValue value;
    if (!archive.try_read(key, value)) continue;
    if (value.isTensor()) {
      out.emplace_back(prefix + key, value.toTensor());
    } else if (value.isObject()) {
      torch::serialize::InputArchive nested;
      if (archive.try_read(key, nested)) collect_tensors(nested, prefix + key + ".", out);
    }
  }
}

/// LibTorch sizes a tensor's storage by what the file's pickle declares, not by the bytes its
/// data record holds, so a record cut short (in a zip rewritten with valid CRCs) is read past its
/// end. Each storage's declared size must be the size of one data record (LibTorch writes one
/// record per storage, of exactly its size).
void check_storages_against_records(torch::serialize::InputArchive& archive,
                                    const std::vector<ZipRecord>& zip, const std::string& path) {
  std::vector<std::pair<std::string, torch::Tensor>> tensors;
  collect_tensors(archive, "", tensors);
  std::multiset<uint64_t> records;
  for (const ZipRecord& r : zip) {
    const size_t slash = r.name.find('/');  // "archive/data/0"
    if (slash != std::string::npos && r.name.compare(slash + 1, 5, "data/") == 0)
      records.insert(r.size);
  }
  std::vector<const void*> seen;
  for (const auto& [key, t] : tensors) {
    if (!t.defined() || !t.has_storage()) continue;
    const void* storage = t.storage().unsafeGetStorageImpl();
    if (std::find(seen.begin(), seen.end(), storage) != seen.end()) continue;
    seen.push_back(storage);
    const auto match = records.find(t.storage().nbytes());
    if (match == records.end())
      throw InputError(path + ": damaged checkpoint: '" + key + "' declares " +
                       std::to_string(t.storage().nbytes()) +
                       " bytes of data, but no data record of the file has that size");
    records.erase(match);
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path + ": cannot read checkpoint");
  return bytes;
}

}  // namespace

void save_archive_atomically(torch::serialize::OutputArchive& archive, const std::string& path) {
  namespace fs = std::filesystem;
  const std::string contents = serialise(archive);
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  ilpo::write_file_atomically(path, contents);
}

torch::serialize::InputArchive load_archive_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec == std::errc::no_such_file_or_directory || (!ec && !fs::exists(status)))
    throw InputError(path + ": no such checkpoint file");
  if (ec) throw InputError(path + ": cannot open checkpoint: " + ec.message());  // a link loop
  if (!fs::is_regular_file(status))
    throw InputError(path + ": not a checkpoint file (" +
                     (fs::is_directory(status) ? "a directory" : "not a regular file") + ")");
  const std::string bytes = read_file(path);
  const std::vector<ZipRecord> records = check_zip_integrity(bytes, path);
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(bytes.data(), bytes.size(), c10::Device("cpu"));
    check_storages_against_records(archive, records, path);
    return archive;
  } catch (...) {
    rethrow_as_damaged(path, "not a readable checkpoint");
  }
}

void rethrow_as_damaged(const std::string& path, const std::string& what) {
  try {
    throw;
  } catch (const InputError&) {
    throw;
  } catch (const c10::Error& e) {
    throw InputError(path + ": " + what + ": " + first_line(e.what_without_backtrace()));
  } catch (const std::bad_alloc&) {
    throw InputError(path + ": " + what + ": its sizes ask for more memory than there is");
  } catch (const std::exception& e) {  // TorchScript's parser throws its own ErrorReport
    throw InputError(path + ": " + what + ": " + first_line(e.what()));
  }
}

void check_tensor(const torch::Tensor& tensor, const std::string& path, const std::string& key) {
  if (!tensor.defined()) throw InputError(path + ": damaged checkpoint: '" + key + "' is empty");
  if (tensor.numel() == 0) return;
  if (!tensor.has_storage() || tensor.storage_offset() < 0 || tensor.storage().data() == nullptr)
    throw InputError(path + ": damaged checkpoint: '" + key + "' has no stored data");
  // The last element addressed (strides of a stored tensor are never negative), computed with
  // overflow checks: a damaged shape can be anything.
  int64_t last = tensor.storage_offset();
  bool overflow = false;
  for (int64_t d = 0; d < tensor.dim(); ++d) {
    int64_t span = 0;
    overflow = overflow || tensor.stride(d) < 0 ||
               __builtin_mul_overflow(tensor.size(d) - 1, tensor.stride(d), &span) ||
               __builtin_add_overflow(last, span, &last);
  }
  uint64_t needed = 0;
  overflow =
      overflow || __builtin_mul_overflow(static_cast<uint64_t>(last) + 1,
                                         static_cast<uint64_t>(tensor.element_size()), &needed);
  if (overflow)
    throw InputError(path + ": damaged checkpoint: '" + key + "' has an impossible shape");
  if (needed > tensor.storage().nbytes())
    throw InputError(path + ": damaged checkpoint: '" + key + "' needs " + std::to_string(needed) +
                     " bytes, its stored data holds " + std::to_string(tensor.storage().nbytes()));
}

}  // namespace ilpo::checkpoint
