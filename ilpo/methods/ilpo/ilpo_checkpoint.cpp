#include "ilpo/methods/ilpo/ilpo_checkpoint.h"

#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <stdexcept>

#include <torch/torch.h>

#include "base/input_error.h"
#include "ilpo/checkpoint/archive_file.h"

namespace ilpo::checkpoint {
namespace {

constexpr int64_t kVersion = 1;
constexpr const char* kStep1Format = "ilpo.step1";
constexpr const char* kStep2Format = "ilpo.step2";

using torch::serialize::InputArchive;
using torch::serialize::OutputArchive;

// --- reading values back with errors that name the file and the key

struct Reader {
  InputArchive& archive;
  const std::string& path;

  c10::IValue value(const std::string& key) {
    c10::IValue v;
    if (!archive.try_read(key, v)) throw InputError(path + ": checkpoint lacks '" + key + "'");
    return v;
  }
  /// `key`'s value, which must pass `is_type` (a damaged file can hold anything under a key).
  template <typename IsType>
  c10::IValue typed(const std::string& key, IsType is_type, const char* expected) {
    c10::IValue v = value(key);
    if (!is_type(v))
      throw InputError(path + ": damaged checkpoint: '" + key + "' is not " + expected);
    return v;
  }
  /// For keys added after version 1: files written before them hold `fallback`'s behaviour.
  template <typename IsType>
  std::optional<c10::IValue> typed_or_none(const std::string& key, IsType is_type,
                                           const char* expected) {
    c10::IValue v;
    if (!archive.try_read(key, v)) return std::nullopt;
    if (!is_type(v))
      throw InputError(path + ": damaged checkpoint: '" + key + "' is not " + expected);
    return v;
  }
  static bool is_int(const c10::IValue& v) { return v.isInt(); }
  static bool is_real(const c10::IValue& v) { return v.isDouble(); }
  static bool is_bool(const c10::IValue& v) { return v.isBool(); }
  static bool is_string(const c10::IValue& v) { return v.isString(); }

  int64_t integer(const std::string& key) { return typed(key, is_int, "an integer").toInt(); }
  double real(const std::string& key) { return typed(key, is_real, "a number").toDouble(); }
  bool boolean(const std::string& key) { return typed(key, is_bool, "a boolean").toBool(); }
  std::string string(const std::string& key) {
    return typed(key, is_string, "a string").toStringRef();
  }
  bool boolean_or(const std::string& key, bool fallback) {
    const auto v = typed_or_none(key, is_bool, "a boolean");
    return v ? v->toBool() : fallback;
  }
  int64_t integer_or(const std::string& key, int64_t fallback) {
    const auto v = typed_or_none(key, is_int, "an integer");
    return v ? v->toInt() : fallback;
  }
  double real_or(const std::string& key, double fallback) {
    const auto v = typed_or_none(key, is_real, "a number");
    return v ? v->toDouble() : fallback;
  }
  std::string string_or(const std::string& key, const std::string& fallback) {
    const auto v = typed_or_none(key, is_string, "a string");
    return v ? v->toStringRef() : fallback;
  }
  std::vector<int64_t> ints(const std::string& key) {
    return typed(
               key, [](const c10::IValue& v) { return v.isIntList(); }, "a list of integers")
        .toIntVector();
  }
  /// A tensor whose stored bytes cover its shape.
  torch::Tensor tensor(const std::string& key) {
    torch::Tensor t = typed(
                          key, [](const c10::IValue& v) { return v.isTensor(); }, "a tensor")
                          .toTensor();
    check_tensor(t, path, key);
    return t;
  }
  InputArchive nested(const std::string& key) {
    InputArchive sub;
    if (!archive.try_read(key, sub)) throw InputError(path + ": checkpoint lacks '" + key + "'");
    return sub;
  }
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

// --- the outcome memory <-> an archive: its thresholds and its rows as tensors

OutputArchive write_memory(const methods::OutcomeMemory& m) {
  OutputArchive a;
  a.write("num_actions", static_cast<int64_t>(m.num_actions()));
  a.write("radius", m.radius());
  a.write("good_cost", m.good_cost());
  const int64_t rows = m.size();
  // from_blob does not copy: clone so the archive owns its data.
  a.write("embeddings", torch::from_blob(const_cast<float*>(m.embeddings().data()),
                                         {rows, m.embedding_size()}, torch::kFloat32)
                            .clone());
  std::vector<int64_t> actions(m.actions().begin(), m.actions().end());
  a.write("actions", torch::tensor(actions, torch::kInt64));
  a.write("costs", torch::tensor(m.costs(), torch::kFloat32));
  return a;
}

std::shared_ptr<const methods::OutcomeMemory> read_memory(Reader r) {
  const torch::Tensor embeddings = r.tensor("embeddings").to(torch::kFloat32).contiguous();
  const torch::Tensor actions = r.tensor("actions").to(torch::kInt64).contiguous();
  const torch::Tensor costs = r.tensor("costs").to(torch::kFloat32).contiguous();
  const int64_t num_actions = r.integer("num_actions");
  const int64_t rows = actions.numel();
  if (embeddings.dim() != 2 || embeddings.size(0) != rows || costs.numel() != rows ||
      embeddings.size(1) < 1 || num_actions < 1 ||
      (rows > 0 &&
       (actions.min().item<int64_t>() < 0 || actions.max().item<int64_t>() >= num_actions)))
    throw InputError(r.path + ": checkpoint's outcome_memory is inconsistent");
  std::shared_ptr<methods::OutcomeMemory> m;
  try {
    m = std::make_shared<methods::OutcomeMemory>(static_cast<int>(num_actions), embeddings.size(1),
                                                 r.real("radius"), r.real("good_cost"));
  } catch (const std::invalid_argument& e) {  // a negative or NaN radius
    throw InputError(r.path + ": checkpoint's outcome_memory: " + e.what());
  }
  for (int64_t i = 0; i < rows; ++i)
    m->add(embeddings.data_ptr<float>() + i * embeddings.size(1),
           static_cast<int>(actions.data_ptr<int64_t>()[i]), costs.data_ptr<float>()[i]);
  return m;
}

// --- options and summary <-> archives

OutputArchive write_options(const nets::LatentModelOptions& o) {
  OutputArchive a;
  a.write("kind", std::string(nets::to_string(o.kind)));
  a.write("observation_shape", c10::IValue(o.observation_shape));
  a.write("latents", o.latents);
  a.write("encoder_hidden", o.encoder_hidden);
  a.write("embedding", o.embedding);
  a.write("latent_embedding", o.latent_embedding);
  a.write("decoder_hidden", o.decoder_hidden);
  a.write("leak", o.leak);
  a.write("split_first_layer", o.split_first_layer);
  a.write("state_action_layer", o.state_action_layer);
  a.write("skip_connections", o.skip_connections);
  return a;
}

/// Network sizes a damaged file could set to anything: each must be a plausible layer width.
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

nets::LatentModelOptions read_latent_options(Reader r) {
  nets::LatentModelOptions o;
  o.kind = nets::parse_net_kind(r.string("kind"));
  o.observation_shape = r.ints("observation_shape");
  o.latents = r.integer("latents");
  o.encoder_hidden = r.integer("encoder_hidden");
  o.embedding = r.integer("embedding");
  o.latent_embedding = r.integer("latent_embedding");
  o.decoder_hidden = r.integer("decoder_hidden");
  o.leak = r.real("leak");
  o.split_first_layer = r.boolean("split_first_layer");
  o.state_action_layer = r.boolean_or("state_action_layer", false);  // added later
  o.skip_connections = r.boolean_or("skip_connections", false);      // older conv models had none
  check_sizes(r, "latent_model_options",
              {o.latents, o.encoder_hidden, o.embedding, o.latent_embedding, o.decoder_hidden},
              o.observation_shape);
  return o;
}

OutputArchive write_options(const nets::ActionRemapOptions& o) {
  OutputArchive a;
  a.write("kind", std::string(nets::to_string(o.kind)));
  a.write("observation_shape", c10::IValue(o.observation_shape));
  a.write("latents", o.latents);
  a.write("num_actions", o.num_actions);
  a.write("encoder_hidden", o.encoder_hidden);
  a.write("embedding", o.embedding);
  a.write("latent_embedding", o.latent_embedding);
  a.write("hidden1", o.hidden1);
  a.write("hidden2", o.hidden2);
  a.write("leak", o.leak);
  return a;
}

nets::ActionRemapOptions read_remap_options(Reader r) {
  nets::ActionRemapOptions o;
  o.kind = nets::parse_net_kind(r.string("kind"));
  o.observation_shape = r.ints("observation_shape");
  o.latents = r.integer("latents");
  o.num_actions = r.integer("num_actions");
  o.encoder_hidden = r.integer("encoder_hidden");
  o.embedding = r.integer("embedding");
  o.latent_embedding = r.integer("latent_embedding");
  o.hidden1 = r.integer("hidden1");
  o.hidden2 = r.integer("hidden2");
  o.leak = r.real("leak");
  check_sizes(r, "action_remap_options",
              {o.latents, o.num_actions, o.encoder_hidden, o.embedding, o.latent_embedding,
               o.hidden1, o.hidden2},
              o.observation_shape);
  return o;
}

OutputArchive write_summary(const methods::Step1Summary& s) {
  OutputArchive a;
  a.write("epochs", static_cast<int64_t>(s.epochs));
  a.write("steps", s.steps);
  a.write("batch_size", s.batch_size);
  a.write("lr", s.adam.lr);
  a.write("beta1", s.adam.beta1);
  a.write("beta2", s.adam.beta2);
  a.write("eps", s.adam.eps);
  a.write("normalize", s.normalize);
  a.write("seed", static_cast<int64_t>(s.seed));  // bit pattern kept; cast back on reading
  a.write("l_min", s.l_min);
  a.write("l_exp", s.l_exp);
  a.write("val_l_min", s.val_l_min);
  a.write("val_l_exp", s.val_l_exp);
  a.write("restarts", static_cast<int64_t>(s.restarts));
  a.write("restart", static_cast<int64_t>(s.restart));
  return a;
}

methods::Step1Summary read_summary(Reader r) {
  methods::Step1Summary s;
  s.epochs = static_cast<int>(r.integer("epochs"));
  s.steps = r.integer("steps");
  s.batch_size = r.integer("batch_size");
  s.adam.lr = r.real("lr");
  s.adam.beta1 = r.real("beta1");
  s.adam.beta2 = r.real("beta2");
  s.adam.eps = r.real("eps");
  s.normalize = r.boolean("normalize");
  s.seed = static_cast<uint64_t>(r.integer("seed"));
  s.l_min = r.real("l_min");
  s.l_exp = r.real("l_exp");
  s.val_l_min = r.real("val_l_min");
  s.val_l_exp = r.real_or("val_l_exp", std::numeric_limits<double>::quiet_NaN());
  s.restarts = static_cast<int>(r.integer_or("restarts", 1));
  s.restart = static_cast<int>(r.integer_or("restart", 0));
  return s;
}

// --- files

InputArchive open(const std::string& path, const std::string& format) {
  InputArchive archive = load_archive_file(path);
  Reader r{archive, path};
  c10::IValue tag;
  if (!archive.try_read("format", tag) || !tag.isString())
    throw InputError(path + ": not an ilpo checkpoint (no format tag)");
  if (tag.toStringRef() != format)
    throw InputError(path + ": checkpoint format is '" + tag.toStringRef() + "', expected '" +
                     format + "'");
  const int64_t version = r.integer("version");
  if (version != kVersion)
    throw InputError(path + ": checkpoint version " + std::to_string(version) +
                     " (this build reads version " + std::to_string(kVersion) + ")");
  return archive;
}

void write_step1_parts(OutputArchive& root, const nets::LatentModel& model,
                       const methods::Step1Summary& summary) {
  OutputArchive options = write_options(model->options());
  root.write("latent_model_options", options);
  OutputArchive weights;
  model->save(weights);
  root.write("latent_model", weights);
  OutputArchive s = write_summary(summary);
  root.write("step1_summary", s);
}

/// Loads `key`'s weights into `module`, which was built from the checkpoint's options. LibTorch
/// would take a stored tensor of any shape or type: each must be what the module was built with.
template <typename ModuleHolder>
void load_weights(ModuleHolder& module, Reader& r, const std::string& key) {
  InputArchive weights = r.nested(key);
  struct Expected {
    std::string name;
    std::vector<int64_t> shape;
    torch::ScalarType dtype;
  };
  std::vector<Expected> expected;
  for (const auto& p : module->named_parameters())
    expected.push_back({p.key(), p.value().sizes().vec(), p.value().scalar_type()});
  for (const auto& b : module->named_buffers())
    expected.push_back({b.key(), b.value().sizes().vec(), b.value().scalar_type()});
  try {
    module->load(weights);
  } catch (const c10::Error& e) {
    throw InputError(r.path + ": '" + key +
                     "' does not match its options: " + e.what_without_backtrace());
  }
  auto loaded = module->named_parameters();
  for (const auto& b : module->named_buffers()) loaded.insert(b.key(), b.value());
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

Step1Checkpoint read_step1_parts(InputArchive& root, const std::string& path,
                                 const c10::Device& device) {
  Reader r{root, path};
  InputArchive options = r.nested("latent_model_options");
  InputArchive summary = r.nested("step1_summary");
  Step1Checkpoint c;
  c.model = nets::LatentModel(read_latent_options(Reader{options, path}));
  load_weights(c.model, r, "latent_model");
  c.model->to(device);
  c.model->eval();
  c.summary = read_summary(Reader{summary, path});
  return c;
}

}  // namespace

void save_step1(const std::string& path, const nets::LatentModel& model,
                const methods::Step1Summary& summary) {
  OutputArchive root;
  root.write("format", std::string(kStep1Format));
  root.write("version", kVersion);
  write_step1_parts(root, model, summary);
  save_archive_atomically(root, path);
}

Step1Checkpoint load_step1(const std::string& path, const c10::Device& device) {
  return reading(path, [&] {
    InputArchive root = open(path, kStep1Format);
    return read_step1_parts(root, path, device);
  });
}

void save_step2(const std::string& path, const nets::LatentModel& model,
                const methods::Step1Summary& summary, const nets::ActionRemap& remap,
                int64_t remap_updates, methods::LatentActing acting,
                const methods::OutcomeMemory* memory) {
  OutputArchive root;
  root.write("format", std::string(kStep2Format));
  root.write("version", kVersion);
  write_step1_parts(root, model, summary);
  OutputArchive options = write_options(remap->options());
  root.write("action_remap_options", options);
  OutputArchive weights;
  remap->save(weights);
  root.write("action_remap", weights);
  root.write("remap_updates", remap_updates);
  root.write("acting", std::string(methods::to_string(acting)));
  if (memory != nullptr) {
    OutputArchive memory_archive = write_memory(*memory);
    root.write("outcome_memory", memory_archive);
  }
  save_archive_atomically(root, path);
}

Step2Checkpoint load_step2(const std::string& path, const c10::Device& device) {
  return reading(path, [&] {
    InputArchive root = open(path, kStep2Format);
    Step1Checkpoint step1 = read_step1_parts(root, path, device);
    Reader r{root, path};
    InputArchive options = r.nested("action_remap_options");
    Step2Checkpoint c;
    c.model = step1.model;
    c.summary = step1.summary;
    c.remap = nets::ActionRemap(read_remap_options(Reader{options, path}));
    load_weights(c.remap, r, "action_remap");
    c.remap->to(device);
    c.remap->eval();
    c.remap_updates = r.integer("remap_updates");
    try {
      c.acting = methods::parse_latent_acting(r.string_or("acting", "argmax_latent"));
    } catch (const InputError& e) {
      throw InputError(path + ": " + e.what());
    }
    InputArchive memory;
    if (root.try_read("outcome_memory", memory)) c.memory = read_memory(Reader{memory, path});
    return c;
  });
}

}  // namespace ilpo::checkpoint
