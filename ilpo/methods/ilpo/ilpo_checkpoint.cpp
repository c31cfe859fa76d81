#include "ilpo/methods/ilpo/ilpo_checkpoint.h"

#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <stdexcept>

#include <torch/torch.h>

#include "base/input_error.h"
#include "ilpo/checkpoint/checkpoint_format.h"

namespace ilpo::checkpoint {
namespace {

using torch::serialize::InputArchive;
using torch::serialize::OutputArchive;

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

Step1Checkpoint read_step1_parts(InputArchive& root, const std::string& path,
                                 const c10::Device& device) {
  Reader r{root, path};
  InputArchive options = r.nested("latent_model_options");
  InputArchive summary = r.nested("step1_summary");
  Step1Checkpoint c;
  c.model = nets::LatentModel(read_latent_options(Reader{options, path}));
  load_weights(*c.model, r, "latent_model");
  c.model->to(device);
  c.model->eval();
  c.summary = read_summary(Reader{summary, path});
  return c;
}

}  // namespace

void save_step1(const std::string& path, const nets::LatentModel& model,
                const methods::Step1Summary& summary) {
  OutputArchive root;
  write_checkpoint_header(root, kStep1Format);
  write_step1_parts(root, model, summary);
  save_archive_atomically(root, path);
}

Step1Checkpoint load_step1(const std::string& path, const c10::Device& device) {
  return reading(path, [&] {
    InputArchive root = open_checkpoint(path, kStep1Format);
    return read_step1_parts(root, path, device);
  });
}

void save_step2(const std::string& path, const nets::LatentModel& model,
                const methods::Step1Summary& summary, const nets::ActionRemap& remap,
                int64_t remap_updates, methods::LatentActing acting,
                const methods::OutcomeMemory* memory) {
  OutputArchive root;
  write_checkpoint_header(root, kStep2Format);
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
    InputArchive root = open_checkpoint(path, kStep2Format);
    Step1Checkpoint step1 = read_step1_parts(root, path, device);
    Reader r{root, path};
    InputArchive options = r.nested("action_remap_options");
    Step2Checkpoint c;
    c.model = step1.model;
    c.summary = step1.summary;
    c.remap = nets::ActionRemap(read_remap_options(Reader{options, path}));
    load_weights(*c.remap, r, "action_remap");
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
