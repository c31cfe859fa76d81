#include "ilpo/ensemble/train_step1_ensemble.h"

#include <filesystem>
#include <set>

#include <torch/torch.h>

#include "base/input_error.h"
#include "envs/random.h"
#include "ilpo/methods/ilpo/ilpo_checkpoint.h"
#include "ilpo/common/device.h"
#include "ilpo/common/seeding.h"
#include "ilpo/ensemble/step1_ensemble_trainer.h"
#include "ilpo/methods/divergence.h"
#include "ilpo/methods/ilpo/ilpo_method.h"
#include "ilpo/seed_streams.h"

namespace ilpo::ensemble {

std::vector<TrainedStep1> train_step1_ensemble(const methods::IlpoOptions& base,
                                               const std::vector<uint64_t>& seeds,
                                               const envs::EnvSpec& spec,
                                               const data::TransitionSplit& demonstrations,
                                               const EnsembleEpochCallback& on_epoch) {
  methods::validate(base);
  if (seeds.empty()) throw InputError("ensemble: no seeds to train");
  if (std::set<uint64_t>(seeds.begin(), seeds.end()).size() != seeds.size())
    throw InputError("ensemble: seeds must be distinct");
  if (!base.step1_checkpoint.empty())
    throw InputError("ensemble: step1_checkpoint is set (" + base.step1_checkpoint +
                     "); there is no step 1 to train");
  if (base.net_kind != nets::NetKind::Mlp)
    throw InputError("ensemble: only the mlp networks can be trained as an ensemble, not " +
                     std::string(nets::to_string(base.net_kind)));
  if (spec.observation_space.dtype != envs::ObsDtype::Float32)
    throw InputError("ensemble: " + spec.name + " observes images; the mlp networks read vectors");
  if (spec.num_actions < 1) throw InputError("ensemble: " + spec.name + " has no actions");
  if (base.state_action_layer)
    throw InputError("ensemble: the generator's state_action_layer cannot be stacked");

  const c10::Device device = common::resolve_device(base.device);
  common::set_torch_threads(base.threads);
  nets::LatentModelOptions model_options;
  model_options.kind = base.net_kind;
  model_options.observation_shape = spec.observation_space.shape;
  model_options.latents = base.latent_actions > 0 ? base.latent_actions : spec.num_actions;

  std::vector<nets::LatentModel> models;
  std::vector<uint64_t> shuffle_seeds;
  for (uint64_t seed : seeds) {
    // As IlpoMethod's constructor: seed, then the latent model is the first thing drawn.
    common::seed_torch(seed);
    models.push_back(nets::make_network<nets::LatentModel>(model_options, base.init, device));
    shuffle_seeds.push_back(envs::derive_seed(seed, seed_streams::kIlpoShuffle));
  }
  methods::Step1Options options;
  options.epochs = base.step1_epochs;
  options.batch_size = base.step1_batch_size;
  options.adam = base.step1_adam;
  options.normalize = base.normalize;
  Step1EnsembleTrainer trainer(models, options, shuffle_seeds);
  const std::vector<methods::Step1Summary> summaries =
      trainer.fit(demonstrations.train, demonstrations.validation, on_epoch);

  std::vector<TrainedStep1> trained(seeds.size());
  for (size_t i = 0; i < seeds.size(); ++i) {
    trained[i].seed = seeds[i];
    trained[i].model = models[i];
    trained[i].summary = summaries[i];
    trained[i].summary.seed = seeds[i];  // IlpoMethod reports its own seed, not the stream's
    trained[i].history = trainer.history(static_cast<int64_t>(i));
    trained[i].divergence = trainer.divergence(static_cast<int64_t>(i));
  }
  return trained;
}

std::string write_step1_checkpoint(const TrainedStep1& trained, const std::string& dir) {
  if (!trained.divergence.empty())
    throw methods::DivergenceError("seed " + std::to_string(trained.seed) + ": " +
                                   trained.divergence);
  const std::string path =
      (std::filesystem::path(dir) / methods::IlpoMethod::kStep1CheckpointFile).string();
  checkpoint::save_step1(path, trained.model, trained.summary);
  return path;
}

}  // namespace ilpo::ensemble
