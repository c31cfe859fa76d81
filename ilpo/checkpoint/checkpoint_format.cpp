#include "ilpo/checkpoint/checkpoint_format.h"

namespace ilpo::checkpoint {
namespace {

bool holds_int(const c10::IValue& v) {
  return v.isInt();
}
bool holds_real(const c10::IValue& v) {
  return v.isDouble();
}
bool holds_bool(const c10::IValue& v) {
  return v.isBool();
}
bool holds_string(const c10::IValue& v) {
  return v.isString();
}

}  // namespace

c10::IValue Reader::value(const std::string& key) {
  c10::IValue v;
  if (!archive.try_read(key, v)) throw InputError(path + ": checkpoint lacks '" + key + "'");
  return v;
}

int64_t Reader::integer(const std::string& key) {
  return typed(key, holds_int, "an integer").toInt();
}
double Reader::real(const std::string& key) {
  return typed(key, holds_real, "a number").toDouble();
}
bool Reader::boolean(const std::string& key) {
  return typed(key, holds_bool, "a boolean").toBool();
}
std::string Reader::string(const std::string& key) {
  return typed(key, holds_string, "a string").toStringRef();
}
bool Reader::boolean_or(const std::string& key, bool fallback) {
  const auto v = typed_or_none(key, holds_bool, "a boolean");
  return v ? v->toBool() : fallback;
}
int64_t Reader::integer_or(const std::string& key, int64_t fallback) {
  const auto v = typed_or_none(key, holds_int, "an integer");
  return v ? v->toInt() : fallback;
}
double Reader::real_or(const std::string& key, double fallback) {
  const auto v = typed_or_none(key, holds_real, "a number");
  return v ? v->toDouble() : fallback;
}
std::string Reader::string_or(const std::string& key, const std::string& fallback) {
  const auto v = typed_or_none(key, holds_string, "a string");
  return v ? v->toStringRef() : fallback;
}
std::vector<int64_t> Reader::ints(const std::string& key) {
  return typed(
             key, [](const c10::IValue& v) { return v.isIntList(); }, "a list of integers")
      .toIntVector();
}
torch::Tensor Reader::tensor(const std::string& key) {
  torch::Tensor t = typed(
                        key, [](const c10::IValue& v) { return v.isTensor(); }, "a tensor")
                        .toTensor();
  check_tensor(t, path, key);
  return t;
}
torch::serialize::InputArchive Reader::nested(const std::string& key) {
  torch::serialize::InputArchive sub;
  if (!archive.try_read(key, sub)) throw InputError(path + ": checkpoint lacks '" + key + "'");
  return sub;
}

std::string format_tag(torch::serialize::InputArchive& archive) {
  c10::IValue tag;
  if (!archive.try_read("format", tag) || !tag.isString()) return "";
  return tag.toStringRef();
}

torch::serialize::InputArchive open_checkpoint(const std::string& path, const std::string& format) {
  torch::serialize::InputArchive archive = load_archive_file(path);
  const std::string tag = format_tag(archive);
  if (tag.empty()) throw InputError(path + ": not an ilpo checkpoint (no format tag)");
  if (tag != format)
    throw InputError(path + ": checkpoint format is '" + tag + "', expected '" + format + "'");
  Reader r{archive, path};
  const int64_t version = r.integer("version");
  if (version != kCheckpointVersion)
    throw InputError(path + ": checkpoint version " + std::to_string(version) +
                     " (this build reads version " + std::to_string(kCheckpointVersion) + ")");
  return archive;
}

void write_checkpoint_header(torch::serialize::OutputArchive& root, const std::string& format) {
  root.write("format", format);
  root.write("version", kCheckpointVersion);
}

void check_sizes(const Reader& r, const std::string& what, std::initializer_list<int64_t> sizes,
                 const std::vector<int64_t>& observation_shape) {
  constexpr int64_t kMaxWidth = int64_t{1} << 20;
  bool ok = !observation_shape.empty() && observation_shape.size() <= 3;
  int64_t observation_size = 1;
  for (const int64_t d : observation_shape) {
    ok = ok && d >= 1 && d <= kMaxWidth;
    if (ok) observation_size *= d;
  }
  ok = ok && observation_size <= (int64_t{1} << 26);
  for (const int64_t size : sizes) ok = ok && size >= 0 && size <= kMaxWidth;
  if (!ok) throw InputError(r.path + ": damaged checkpoint: '" + what + "' holds impossible sizes");
}

void load_weights(torch::nn::Module& module, Reader& r, const std::string& key) {
  torch::serialize::InputArchive weights = r.nested(key);
  struct Expected {
    std::string name;
    std::vector<int64_t> shape;
    torch::ScalarType dtype;
  };
  std::vector<Expected> expected;
  for (const auto& p : module.named_parameters())
    expected.push_back({p.key(), p.value().sizes().vec(), p.value().scalar_type()});
  for (const auto& b : module.named_buffers())
    expected.push_back({b.key(), b.value().sizes().vec(), b.value().scalar_type()});
  try {
    module.load(weights);
  } catch (const c10::Error& e) {
    throw InputError(r.path + ": '" + key +
                     "' does not match its options: " + e.what_without_backtrace());
  }
  auto loaded = module.named_parameters();
  for (const auto& b : module.named_buffers()) loaded.insert(b.key(), b.value());
  for (const Expected& e : expected) {
    const std::string entry = key + "." + e.name;
    const torch::Tensor* t = loaded.find(e.name);
    if (t == nullptr || t->sizes().vec() != e.shape || t->scalar_type() != e.dtype)
      throw InputError(r.path + ": damaged checkpoint: '" + entry + "' is not the " +
                       c10::toString(e.dtype) + " tensor of shape " +
                       c10::str(c10::IntArrayRef(e.shape)) + " its options give");
    check_tensor(*t, r.path, entry);
  }
}

void save_modules_checkpoint(
    const std::string& path, const std::string& format, const std::string& options_key,
    torch::serialize::OutputArchive& options,
    const std::vector<std::pair<std::string, const torch::nn::Module*>>& modules) {
  torch::serialize::OutputArchive root;
  write_checkpoint_header(root, format);
  root.write(options_key, options);
  for (const auto& [name, module] : modules) {
    torch::serialize::OutputArchive weights;
    module->save(weights);
    root.write(name, weights);
  }
  save_archive_atomically(root, path);
}

}  // namespace ilpo::checkpoint
