#pragma once
/// BC's saved policy, `bc.pt`: format tag "ilpo.bc", the policy's options (so that the file alone
/// rebuilds the network) and its weights under "policy".

#include <memory>
#include <string>

#include <c10/core/Device.h>

#include "ilpo/methods/bc/bc_policy.h"
#include "ilpo/methods/saved_policy.h"

namespace ilpo::methods {

constexpr const char* kBcCheckpointFormat = "ilpo.bc";

/// Throws ilpo::InputError when the file cannot be written.
void save_bc_checkpoint(const std::string& path, const BcPolicy& policy);
/// Loads onto `device`, in eval mode. Throws ilpo::InputError naming the file when it is missing,
/// damaged or not BC's.
BcPolicy load_bc_checkpoint(const std::string& path, const c10::Device& device);
/// The policy as load_policy returns it (MethodRegistration::load_policy).
std::unique_ptr<SavedPolicy> load_bc_policy(const std::string& path, const std::string& device);

}  // namespace ilpo::methods
