// The methods this project ships. A new method adds its registration function here (one line
// each: the declaration and the call), or registers itself from its own program.

#include "ilpo/methods/method_registry.h"

namespace ilpo::methods {

void register_ilpo_method(MethodRegistry& registry);
void register_bc_method(MethodRegistry& registry);
void register_bco_method(MethodRegistry& registry);
void register_lapo_method(MethodRegistry& registry);
void register_reference_methods(MethodRegistry& registry);

void register_builtin_methods(MethodRegistry& registry) {
  register_ilpo_method(registry);
  register_bc_method(registry);
  register_bco_method(registry);
  register_lapo_method(registry);
  register_reference_methods(registry);
}

}  // namespace ilpo::methods
