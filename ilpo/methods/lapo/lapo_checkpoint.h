#pragma once
/// LAPO's saved networks, `lapo.pt`: format tag "ilpo.lapo", the networks' options (so that the
/// file alone rebuilds them) and the four networks under "inverse_model", "forward_model",
/// "latent_policy" and "decoder". Acting needs only the last two.

#include <memory>
#include <string>

#include <c10/core/Device.h>

#include "ilpo/methods/lapo/lapo_networks.h"
#include "ilpo/methods/saved_policy.h"

namespace ilpo::methods {

constexpr const char* kLapoCheckpointFormat = "ilpo.lapo";

struct LapoNetworks {
  LapoInverseModel inverse{nullptr};
  LapoForwardModel forward{nullptr};
  LapoLatentPolicy policy{nullptr};
  LapoDecoder decoder{nullptr};
};

/// Throws ilpo::InputError when the file cannot be written.
void save_lapo_checkpoint(const std::string& path, const LapoNetworkOptions& options,
                          const LapoNetworks& networks);
/// The policy as load_policy returns it (MethodRegistration::load_policy): a = argmax of the
/// decoder at the latent policy's z. Throws ilpo::InputError naming the file when it is missing,
/// damaged or not LAPO's.
std::unique_ptr<SavedPolicy> load_lapo_policy(const std::string& path, const std::string& device);

}  // namespace ilpo::methods
