#include "ilpo/methods/ilpo/ilpo_method.h"
#include "ilpo/methods/ilpo/checkpoint_policy.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include "ilpo/common/device.h"
#include "ilpo/common/observation_tensor.h"
#include "ilpo/common/seeding.h"
#include "ilpo/data/image_batch_stream.h"
#include "ilpo/methods/ilpo/ilpo_checkpoint.h"
#include "ilpo/methods/ilpo/latent_labeling.h"
#include "ilpo/methods/observation_fit.h"
#include "ilpo/seed_streams.h"

namespace ilpo::methods {
namespace {

constexpr size_t kLossWindow = 50;  // step2_loss is the mean of the last this many updates

// Rows per forward pass of the offline diagnostics: image labelling encodes B x Z predicted
// frames at once, so whole validation sets would not fit in memory.
constexpr int64_t kDiagnosticChunk = 256;

// The paper's image networks: one-hot z -> FC120, and π_ξ's head FC64 -> lrelu -> FC64 -> FC|A|.
constexpr int64_t kConvLatentEmbedding = 120, kConvRemapHidden = 64;

void check_positive(bool ok, const std::string& what) {
  if (!ok) throw InputError("ilpo: " + what);
}

}  // namespace

void validate(const IlpoOptions& o) {
  check_positive(o.latent_actions >= 0, "latent_actions must be >= 0 (0: the number of actions)");
  check_positive(o.step1_epochs >= 0, "step1_epochs must be >= 0");
  check_positive(o.step1_batch_size >= 1, "step1_batch_size must be >= 1");
  check_positive(o.step2_batch_size >= 1, "step2_batch_size must be >= 1");
  check_positive(o.epsilon >= 0.0 && o.epsilon <= 1.0, "epsilon must lie in [0, 1]");
  check_positive(o.threads >= 1, "threads must be >= 1");
  check_positive(o.step1_restarts >= 1, "step1_restarts must be >= 1");
  check_positive(o.outcome_memory || !o.remap_fitting_rows,
                 "remap_fitting_rows needs outcome_memory, whose good-fit threshold it uses");
  check_positive(o.outcome_memory || !o.reset_on_misfit,
                 "reset_on_misfit needs outcome_memory, whose fit and untried actions it uses");
  for (const auto* adam : {&o.step1_adam, &o.step2_adam}) {
    check_positive(adam->lr > 0.0, "Adam lr must be positive");
    check_positive(
        adam->beta1 >= 0.0 && adam->beta1 < 1.0 && adam->beta2 >= 0.0 && adam->beta2 < 1.0,
        "Adam betas must lie in [0, 1)");
    check_positive(adam->eps > 0.0, "Adam eps must be positive");
  }
}

IlpoMethod::IlpoMethod(IlpoOptions options, envs::EnvSpec spec,
                       data::TransitionSplit demonstrations)
    : options_(std::move(options)),
      spec_(std::move(spec)),
      demos_(std::move(demonstrations)),
      device_(common::resolve_device(options_.device)),
      explore_rng_(envs::derive_seed(options_.seed, seed_streams::kIlpoExplore)) {
  validate(options_);
  if (spec_.num_actions < 1) throw InputError("ilpo: " + spec_.name + " has no actions");
  images_ = spec_.observation_space.dtype == envs::ObsDtype::UInt8;
  check_observation_fit("ilpo", options_.net_kind, options_.normalize, spec_);
  if (options_.state_action_layer && options_.net_kind != nets::NetKind::Mlp)
    throw InputError("ilpo: state_action_layer is a layer of the mlp generator (ilpo.net: mlp)");
  options_.label_distance = resolve_label_distance(options_.label_distance, images_);
  latents_ = options_.latent_actions > 0 ? options_.latent_actions : spec_.num_actions;
  obs_shape_ = common::network_observation_shape(spec_.observation_space);
  common::set_torch_threads(options_.threads);
  common::seed_torch(options_.seed);

  nets::LatentModelOptions model_options;
  model_options.kind = options_.net_kind;
  model_options.observation_shape = obs_shape_;
  model_options.latents = latents_;
  if (images_) model_options.latent_embedding = kConvLatentEmbedding;
  model_options.skip_connections = options_.skip_connections;
  model_options.state_action_layer = options_.state_action_layer;
  model_ = nets::make_network<nets::LatentModel>(model_options, options_.init, device_);

  nets::ActionRemapOptions remap_options;
  remap_options.kind = options_.net_kind;
  remap_options.observation_shape = obs_shape_;
  remap_options.latents = latents_;
  remap_options.num_actions = spec_.num_actions;
  if (images_) {
    remap_options.latent_embedding = kConvLatentEmbedding;
    remap_options.hidden1 = remap_options.hidden2 = kConvRemapHidden;
  }
  remap_ = nets::make_network<nets::ActionRemap>(remap_options, options_.init, device_);
}

void IlpoMethod::train_offline() {
  if (trained_) throw std::logic_error("ilpo: train_offline called twice");
  // Checked before step 1, so that the error costs no training.
  if (options_.outcome_memory && demos_.validation.size() == 0)
    throw InputError(
        "ilpo.outcome_memory: needs validation demonstrations to set its thresholds (raise "
        "demos.validation_fraction, or record more episodes)");
  if (options_.step1_restarts > 1 && options_.step1_checkpoint.empty() &&
      demos_.validation.size() == 0)
    throw InputError(
        "ilpo.step1_restarts: needs validation demonstrations to choose among the restarts (raise "
        "demos.validation_fraction, or record more episodes)");
  if (!options_.step1_checkpoint.empty()) {
    checkpoint::Step1Checkpoint loaded = checkpoint::load_step1(options_.step1_checkpoint, device_);
    const auto& lo = loaded.model->options();
    if (lo.observation_shape != obs_shape_ || lo.latents != latents_ ||
        lo.kind != options_.net_kind)
      throw InputError(options_.step1_checkpoint + ": step-1 model has " +
                       std::to_string(lo.latents) + " latents of kind " + nets::to_string(lo.kind) +
                       " for a different observation shape or |Z| than this run needs (" +
                       std::to_string(latents_) + " latents, " +
                       nets::to_string(options_.net_kind) + ")");
    if (loaded.summary.normalize != options_.normalize)
      throw InputError(options_.step1_checkpoint + ": step-1 model was trained with normalize=" +
                       (loaded.summary.normalize ? "true" : "false") + ", options say " +
                       (options_.normalize ? "true" : "false"));
    model_ = loaded.model;
    step1_summary_ = loaded.summary;
    spdlog::info("ilpo: loaded step 1 from {} ({} epochs, val L_min {:.5f})",
                 options_.step1_checkpoint, step1_summary_.epochs, step1_summary_.val_l_min);
  } else {
    train_step1_with_restarts();
  }
  model_->eval();
  RemapLearnerOptions s2;
  s2.batch_size = options_.step2_batch_size;
  s2.adam = options_.step2_adam;
  s2.seed = envs::derive_seed(options_.seed, seed_streams::kIlpoReplay);
  learner_ = std::make_unique<RemapLearner>(remap_, s2);
  trained_ = true;
  compute_offline_diagnostics();
  if (options_.outcome_memory) start_outcome_memory();
}

Step1Summary IlpoMethod::train_step1(nets::LatentModel& model, uint64_t shuffle_seed) {
  Step1Options s1;
  s1.epochs = options_.step1_epochs;
  s1.batch_size = options_.step1_batch_size;
  s1.adam = options_.step1_adam;
  s1.normalize = options_.normalize;
  s1.seed = shuffle_seed;
  Step1Trainer trainer(model, s1);
  Step1Summary summary;
  if (!stream_dir_.empty()) {
    data::ImageBatchStreamOptions so;
    so.dataset_dir = stream_dir_;
    so.episodes = stream_episodes_;
    so.batch_size = s1.batch_size;
    so.epochs = s1.epochs;
    so.seed = s1.seed;
    data::ImageBatchStream stream(so);
    spdlog::info("ilpo step 1: streaming {} transitions from {} (at most {:.0f} MB buffered)",
                 stream.transitions(), stream_dir_,
                 static_cast<double>(stream.memory_bound_bytes()) / 1e6);
    summary = trainer.fit(stream, demos_.validation, epoch_callback_);
  } else {
    summary = trainer.fit(demos_.train, demos_.validation, epoch_callback_);
  }
  summary.seed = options_.seed;
  step1_history_ = trainer.history();
  return summary;
}

void IlpoMethod::train_step1_with_restarts() {
  const uint64_t shuffle = envs::derive_seed(options_.seed, seed_streams::kIlpoShuffle);
  step1_summary_ = train_step1(model_, shuffle);
  const int restarts = options_.step1_restarts;
  if (restarts <= 1) return;
  // Restart 0 is the model a single run trains (same weights, same data order), so a run with
  // restarts differs from one without only where another restart wins.
  const auto held_out = [](const Step1Summary& s) { return s.val_l_min + s.val_l_exp; };
  spdlog::info("ilpo step 1: restart 1/{} held-out L_min + L_exp {:.5f}", restarts,
               held_out(step1_summary_));
  std::vector<Step1EpochStats> best_history = step1_history_;
  int best = 0;
  for (int r = 1; r < restarts; ++r) {
    const uint64_t restart_seed = envs::derive_seed(
        envs::derive_seed(options_.seed, seed_streams::kIlpoRestart), static_cast<uint64_t>(r));
    common::seed_torch(restart_seed);
    nets::LatentModel candidate =
        nets::make_network<nets::LatentModel>(model_->options(), options_.init, device_);
    const Step1Summary summary =
        train_step1(candidate, envs::derive_seed(shuffle, static_cast<uint64_t>(r)));
    spdlog::info("ilpo step 1: restart {}/{} held-out L_min + L_exp {:.5f}", r + 1, restarts,
                 held_out(summary));
    // NaN never wins: a comparison with NaN is false.
    if (held_out(summary) < held_out(step1_summary_)) {
      model_ = candidate;
      step1_summary_ = summary;
      best_history = step1_history_;
      best = r;
    }
  }
  step1_history_ = std::move(best_history);
  step1_summary_.restarts = restarts;
  step1_summary_.restart = best;
  spdlog::info("ilpo step 1: kept restart {}/{}", best + 1, restarts);
}

void IlpoMethod::start_outcome_memory() {
  const data::Transitions& val = demos_.validation;
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> fits, closest;
  int64_t embedding_size = 0;
  for (int64_t begin = 0; begin < val.size(); begin += kDiagnosticChunk) {
    const int64_t len = std::min(kDiagnosticChunk, val.size() - begin);
    const torch::Tensor s = val.states.narrow(0, begin, len).to(device_, torch::kFloat32);
    const torch::Tensor s2 = val.next_states.narrow(0, begin, len).to(device_, torch::kFloat32);
    const torch::Tensor d = latent_distances(*model_, s, s2, options_.label_distance);
    fits.push_back(latent_policy_fit(d, latent_probabilities(*model_, s)).cpu());
    // The memory compares states in E_p's space, whatever the labels' distance is.
    const torch::Tensor de = options_.label_distance == LabelDistance::Embedding
                                 ? d
                                 : latent_distances(*model_, s, s2, LabelDistance::Embedding);
    closest.push_back(std::get<0>(de.min(1)).cpu());
    if (begin == 0) embedding_size = state_embeddings(*model_, s.narrow(0, 0, 1)).size(1);
  }
  // The demonstrator's typical transition sets both thresholds: an action is good enough when
  // its outcome fits the latent policy as well as the median demonstrated one does, and two
  // states are the same when they are no further apart than the median demonstrated outcome is
  // from its closest latent's prediction (what step 1 cannot resolve anyway).
  const auto median = [](const std::vector<torch::Tensor>& parts) {
    return torch::quantile(torch::cat(parts).to(torch::kFloat64), 0.5).item<double>();
  };
  const double good_cost = median(fits), radius = median(closest);
  memory_.emplace(static_cast<int>(spec_.num_actions), embedding_size, radius, good_cost);
  spdlog::info("ilpo step 2: outcome memory, good fit <= {:.3f}, same state within {:.3f}",
               good_cost, radius);
}

void IlpoMethod::compute_offline_diagnostics() {
  const data::Transitions& val = demos_.validation;
  if (val.size() == 0) return;
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> chosen, labels;
  for (int64_t begin = 0; begin < val.size(); begin += kDiagnosticChunk) {
    const int64_t len = std::min(kDiagnosticChunk, val.size() - begin);
    const torch::Tensor s = val.states.narrow(0, begin, len).to(device_, torch::kFloat32);
    const torch::Tensor s2 = val.next_states.narrow(0, begin, len).to(device_, torch::kFloat32);
    chosen.push_back(model_->policy_logits(model_->to_model_states(s)).argmax(1).cpu());
    labels.push_back(closest_latents(*model_, s, s2, options_.label_distance).cpu());
  }
  const torch::Tensor share =
      torch::bincount(torch::cat(chosen), {}, latents_).max().to(torch::kFloat64) /
      static_cast<double>(val.size());
  val_policy_top_share_ = share.item<double>();
  if (val.actions.defined() && val.actions.numel() == val.size()) {
    const LabelAgreement a =
        label_agreement(torch::cat(labels), val.actions, latents_, spec_.num_actions);
    val_label_agreement_ = a.agreement;
    val_label_chance_ = a.chance;
    val_label_information_ = a.information;
  }
}

void IlpoMethod::require_trained(const char* what) const {
  if (!trained_) throw std::logic_error(std::string("ilpo: ") + what + " before train_offline");
}

void IlpoMethod::stream_step1_from(std::string dataset_dir, std::vector<int64_t> train_episodes) {
  if (!images_) throw InputError("ilpo: streaming step 1 is for image observations");
  stream_dir_ = std::move(dataset_dir);
  stream_episodes_ = std::move(train_episodes);
}

torch::Tensor IlpoMethod::greedy_actions(const torch::Tensor& raw_states) {
  return greedy_ilpo_actions(*model_, *remap_, raw_states, options_.act,
                             memory_ ? &*memory_ : nullptr);
}

int IlpoMethod::act_online(const envs::Env&, const envs::Observation& observation) {
  require_trained("act_online");
  ++acted_;
  const auto greedy = [&] {
    return static_cast<int>(
        greedy_actions(common::observation_tensor(observation, 1, spec_.observation_space, device_))
            .item<int64_t>());
  };
  const double eps = options_.epsilon, uniform = eps / static_cast<double>(spec_.num_actions);
  if (explore_rng_.bernoulli(eps)) {
    ++explored_;
    last_action_ = explore_rng_.uniform_int(spec_.num_actions);
    // The greedy action's probability includes 1 - ε: needed only for the weights.
    last_action_probability_ =
        uniform + (options_.remap_importance_weights && last_action_ == greedy() ? 1.0 - eps : 0.0);
    return last_action_;
  }
  last_action_ = greedy();
  last_action_probability_ = uniform + 1.0 - eps;
  return last_action_;
}

void IlpoMethod::observe_online(const OnlineTransition& t) {
  require_trained("observe_online");
  const torch::Tensor s =
      common::observation_tensor(t.observation, 1, spec_.observation_space, device_);
  const torch::Tensor s2 =
      common::observation_tensor(t.result.observation, 1, spec_.observation_space, device_);
  {
    torch::NoGradGuard no_grad;  // labelling and the memory; the remap's update below has grads
    const torch::Tensor distances = latent_distances(*model_, s, s2, options_.label_distance);
    const int64_t z = distances.argmin(1).item<int64_t>();
    bool teaches_remap = true;
    if (memory_) {
      const float cost =
          latent_policy_fit(distances, latent_probabilities(*model_, s)).item<float>();
      const torch::Tensor embedding = state_embeddings(*model_, s);
      memory_->add(embedding.data_ptr<float>(), t.action, cost);
      teaches_remap = !options_.remap_fitting_rows || memory_->fits(cost);
      ends_episode_ = options_.reset_on_misfit && !memory_->fits(cost) &&
                      memory_->has_untried(embedding.data_ptr<float>());
      if (ends_episode_) ++misfit_resets_;
    }
    // Without act_online before (a caller feeding its own transitions), the row weighs 1.
    const double weight = options_.remap_importance_weights && t.action == last_action_
                              ? 1.0 / last_action_probability_
                              : 1.0;
    if (teaches_remap) learner_->add(model_->to_model_states(s), z, t.action, weight);
    last_action_ = -1;
  }
  if (const auto loss = learner_->update()) {
    recent_losses_.push_back(*loss);
    if (recent_losses_.size() > kLossWindow) recent_losses_.pop_front();
  }
}

void IlpoMethod::act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) {
  require_trained("act_greedy");
  const torch::Tensor a = greedy_actions(common::observation_tensor(
      envs.observations(), envs.size(), spec_.observation_space, device_));
  common::copy_actions(a, actions);
}

std::vector<Metric> IlpoMethod::metrics() const {
  std::vector<Metric> m;
  m.push_back({"step1_epochs", static_cast<double>(step1_summary_.epochs)});
  m.push_back({"step1_l_min", step1_summary_.l_min});
  m.push_back({"step1_l_exp", step1_summary_.l_exp});
  m.push_back({"step1_val_l_min", step1_summary_.val_l_min});
  m.push_back({"step1_val_l_exp", step1_summary_.val_l_exp});
  m.push_back({"step1_restart", static_cast<double>(step1_summary_.restart)});
  const double nan = std::nan("");
  m.push_back({"step1_val_label_agreement", val_label_agreement_.value_or(nan)});
  m.push_back({"step1_val_label_chance", val_label_chance_.value_or(nan)});
  m.push_back({"step1_val_label_information", val_label_information_.value_or(nan)});
  m.push_back({"step1_val_policy_top_share", val_policy_top_share_.value_or(nan)});
  const int64_t rows = learner_ ? learner_->size() : 0;
  m.push_back({"step2_buffer", static_cast<double>(rows)});
  m.push_back(
      {"step2_fitting_transitions", memory_ ? static_cast<double>(memory_->fitting_rows()) : nan});
  m.push_back({"step2_misfit_resets",
               options_.reset_on_misfit ? static_cast<double>(misfit_resets_) : nan});
  m.push_back({"step2_updates", static_cast<double>(learner_ ? learner_->updates() : 0)});
  double loss = nan;
  if (!recent_losses_.empty()) {
    loss = 0.0;
    for (double l : recent_losses_) loss += l;
    loss /= static_cast<double>(recent_losses_.size());
  }
  m.push_back({"step2_loss", loss});
  m.push_back({"step2_explore_fraction",
               acted_ > 0 ? static_cast<double>(explored_) / static_cast<double>(acted_) : nan});
  double agreement = nan, accuracy = nan, top_share = nan;
  if (rows > 0) {
    torch::NoGradGuard no_grad;
    const torch::Tensor z = learner_->latents(), a = learner_->actions();
    agreement = label_agreement(z, a, latents_, spec_.num_actions).agreement;
    top_share = torch::bincount(z, {}, latents_).max().item<double>() / static_cast<double>(rows);
    const torch::Tensor predicted =
        remap_.ptr()->forward(learner_->states().to(device_), z.to(device_)).argmax(1).cpu();
    accuracy = predicted.eq(a).to(torch::kFloat64).mean().item<double>();
  }
  m.push_back({"step2_label_agreement", agreement});
  m.push_back({"step2_label_top_share", top_share});
  m.push_back({"step2_remap_accuracy", accuracy});
  return m;
}

void IlpoMethod::save_step1(const std::string& path) const {
  require_trained("save_step1");
  checkpoint::save_step1(path, model_, step1_summary_);
}

void IlpoMethod::save_step2(const std::string& path) const {
  require_trained("save_step2");
  checkpoint::save_step2(path, model_, step1_summary_, remap_, learner_->updates(), options_.act,
                         memory_ ? &*memory_ : nullptr);
}

void IlpoMethod::save_checkpoint(const std::string& dir) const {
  if (!trained_) return;  // nothing learned yet
  const std::filesystem::path d(dir);
  save_step1((d / kStep1CheckpointFile).string());
  save_step2((d / kStep2CheckpointFile).string());
}

}  // namespace ilpo::methods
