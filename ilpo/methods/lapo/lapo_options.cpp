#include "ilpo/methods/lapo/lapo_options.h"

#include "ilpo/methods/common/option_checks.h"

namespace ilpo::methods {

void validate(const LapoOptions& o) {
  const std::string m = "lapo";
  require_option(o.net_kind == nets::NetKind::Mlp, m,
                 "net_kind conv is not implemented (vector observations only; use mlp)");
  require_option(o.hidden >= 1, m, "hidden must be >= 1");
  require_option(o.latent_dim >= 1, m, "latent_dim must be >= 1");
  require_option(o.num_codebooks >= 1, m, "num_codebooks must be >= 1");
  require_option(o.latent_dim % o.num_codebooks == 0, m,
                 "latent_dim must be a multiple of num_codebooks");
  require_option(o.codebook_size >= 1, m, "codebook_size must be >= 1");
  require_option(o.commitment_cost >= 0.0, m, "commitment_cost must be >= 0");
  require_option(o.ema_decay > 0.0 && o.ema_decay < 1.0, m, "ema_decay must lie in (0, 1)");
  require_option(o.stage1_epochs >= 0, m, "stage1_epochs must be >= 0");
  require_option(o.batch_size >= 1, m, "batch_size must be >= 1");
  require_option(o.grad_clip >= 0.0, m, "grad_clip must be >= 0");
  require_option(o.policy_epochs >= 0, m, "policy_epochs must be >= 0");
  require_option(o.decoder_batch_size >= 1, m, "decoder_batch_size must be >= 1");
  require_option(o.decoder_hidden1 >= 1 && o.decoder_hidden2 >= 1, m,
                 "decoder_hidden1 and decoder_hidden2 must be >= 1");
  require_option(o.decoder_updates >= 0, m, "decoder_updates must be >= 0");
  require_option(o.epsilon >= 0.0 && o.epsilon <= 1.0, m, "epsilon must lie in [0, 1]");
  require_option(o.leak >= 0.0, m, "leak must be >= 0");
  require_option(o.threads >= 1, m, "threads must be >= 1");
  require_valid_adam(o.adam, m + " (stage 1)");
  require_valid_adam(o.policy_adam, m + " (latent policy)");
  require_valid_adam(o.decoder_adam, m + " (decoder)");
}

}  // namespace ilpo::methods
