#pragma once
/// Step 2's labels: which latent action best explains an observed transition (s, s'), and, for
/// diagnostics only, how well such labels agree with the true actions.

#include <cstdint>
#include <vector>

#include <torch/types.h>

#include "ilpo/methods/ilpo/ilpo_options.h"
#include "ilpo/nets/latent_model.h"

namespace ilpo::methods {

/// The squared distance between s' and each latent's prediction s + G(E_p(s), z), for raw states
/// B x ... and raw next states B x ...: float B x Z on the model's device. No gradients. See
/// LabelDistance for the metric (Auto: embedding distance for conv models, state distance for
/// mlp ones).
torch::Tensor latent_distances(nets::LatentModelImpl& model, const torch::Tensor& raw_states,
                               const torch::Tensor& raw_next_states, LabelDistance distance);

/// How well outcomes fit the latent policy: Σ_z π(z|s) log(1 + d(s', z)) over the last
/// dimension, for label distances (latent_distances) and π(z|s) of broadcastable shapes (B x Z,
/// or |A| x Z against Z for every action's outcome at one state). Lower is better. The log keeps
/// one far latent from outweighing the near ones: what matters is which prediction the outcome
/// is close to.
torch::Tensor latent_policy_fit(const torch::Tensor& distances, const torch::Tensor& latent_probs);

/// π(z|s) for raw states B x ...: B x Z on the model's device. No gradients.
torch::Tensor latent_probabilities(nets::LatentModelImpl& model, const torch::Tensor& raw_states);

/// E_p(s) for raw states B x ..., flattened to float B x embedding on the CPU: the space
/// embedding label distances, and the OutcomeMemory, compare states in.
torch::Tensor state_embeddings(nets::LatentModelImpl& model, const torch::Tensor& raw_states);

/// z_t = argmin_z distance(s', s + G(E_p(s), z)) for raw states B x ... and raw next states
/// B x ...; returns int64 B on the model's device. No gradients. See LabelDistance for the metric
/// (Auto: embedding distance for conv models, state distance for mlp ones).
torch::Tensor closest_latents(nets::LatentModelImpl& model, const torch::Tensor& raw_states,
                              const torch::Tensor& raw_next_states, LabelDistance distance);

/// Agreement between latent labels and true actions under the best latent -> action map (each
/// latent sent to the action it co-occurs with most often). Diagnostic only: ILPO never trains
/// on it.
struct LabelAgreement {
  double agreement = 0.0;  ///< fraction of rows whose mapped label equals the action
  /// The agreement labels carrying no information would get (one latent for every row): the
  /// most common action's share. Agreement is only as good as its margin over this.
  double chance = 0.0;
  /// I(z; a) / H(a) of the co-occurrences: the share of the action's uncertainty the label
  /// removes, 0 for labels independent of the action and 1 for labels that determine it (0 when
  /// every row has one action). Unlike `agreement` it sees a label that shifts the odds without
  /// changing any latent's commonest action. A plug-in estimate: with few rows per cell it is
  /// biased upwards, by about (latents - 1)(actions - 1) / (2 rows H(a)) for independent labels.
  double information = 0.0;
  std::vector<int64_t> latent_to_action;  ///< the map; -1 for latents that never occur
  std::vector<int64_t> counts;            ///< latents x actions co-occurrence counts, row-major
  int64_t rows = 0;
};
LabelAgreement label_agreement(const torch::Tensor& latents, const torch::Tensor& actions,
                               int64_t num_latents, int64_t num_actions);

}  // namespace ilpo::methods
