#include "ilpo/methods/bc/bc_options.h"

#include "ilpo/methods/common/option_checks.h"

namespace ilpo::methods {

void validate(const BcOptions& o) {
  require_option(o.epochs >= 0, "bc", "epochs must be >= 0");
  require_option(o.batch_size >= 1, "bc", "batch_size must be >= 1");
  require_option(o.threads >= 1, "bc", "threads must be >= 1");
  require_valid_adam(o.adam, "bc");
}

}  // namespace ilpo::methods
