#include "ilpo/methods/observation_fit.h"

namespace ilpo::methods {

void check_observation_fit(const std::string& section, nets::NetKind kind, bool normalize,
                           const envs::EnvSpec& spec) {
  const bool images = spec.observation_space.dtype == envs::ObsDtype::UInt8;
  // The network family is one key for every method: the baselines share ILPO's encoders.
  if (kind == nets::NetKind::Mlp && images)
    throw InputError("ilpo.net: " + spec.name +
                     " observes images; the mlp networks read vectors (use ilpo.net: conv)");
  if (kind == nets::NetKind::Conv && !images)
    throw InputError("ilpo.net: " + spec.name +
                     " observes vectors; the conv networks read images (use ilpo.net: mlp)");
  if (images && normalize)
    throw InputError(section + ".normalize: is for vector observations (images are scaled to " +
                     "[0, 1]); set it to false");
}

}  // namespace ilpo::methods
