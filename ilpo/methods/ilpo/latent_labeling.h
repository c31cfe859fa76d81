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
  std::vector<int64_t> latent_to_action;  ///< the map; -1 for latents that never occur
  std::vector<int64_t> counts;            ///< latents x actions co-occurrence counts, row-major
  int64_t rows = 0;
};
LabelAgreement label_agreement(const torch::Tensor& latents, const torch::Tensor& actions,
                               int64_t num_latents, int64_t num_actions);

}  // namespace ilpo::methods
