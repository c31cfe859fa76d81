#include "ilpo/methods/bco/bco_options.h"

#include "ilpo/methods/common/option_checks.h"

namespace ilpo::methods {

void validate(const BcoOptions& o) {
  require_option(o.pre_interactions >= 1, "bco", "pre_interactions must be >= 1");
  require_option(o.steps_per_iteration >= 1, "bco", "steps_per_iteration must be >= 1");
  require_option(o.inverse_updates >= 0, "bco", "inverse_updates must be >= 0");
  require_option(o.policy_updates >= 0, "bco", "policy_updates must be >= 0");
  require_option(o.batch_size >= 1, "bco", "batch_size must be >= 1");
  require_option(o.epsilon >= 0.0 && o.epsilon <= 1.0, "bco", "epsilon must lie in [0, 1]");
  require_option(o.threads >= 1, "bco", "threads must be >= 1");
  require_valid_adam(o.adam, "bco");
}

}  // namespace ilpo::methods
