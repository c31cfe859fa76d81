#pragma once
/// Checkpoints of ILPO's networks, each file self-describing: the options the networks were built
/// with, their weights and buffers (the normalisation statistics among them) and the step-1
/// summary, in LibTorch's archive format. Files are written to a temporary name and renamed, so
/// a reader never sees half a checkpoint. Optimiser state is not saved: a loaded model is for
/// acting and for starting step 2, not for resuming an interrupted step 1.

#include <cstdint>
#include <memory>
#include <string>

#include <c10/core/Device.h>

#include "ilpo/methods/ilpo/ilpo_options.h"
#include "ilpo/methods/ilpo/outcome_memory.h"
#include "ilpo/methods/ilpo/step1_summary.h"
#include "ilpo/nets/action_remap.h"
#include "ilpo/nets/latent_model.h"

namespace ilpo::checkpoint {

/// The format tags of the two files (checkpoint_format.h).
constexpr const char* kStep1Format = "ilpo.step1";
constexpr const char* kStep2Format = "ilpo.step2";

/// A step-1 model (E_p, G, π, normalisation) and how it was trained.
struct Step1Checkpoint {
  nets::LatentModel model{nullptr};
  methods::Step1Summary summary;
};

/// Step 1 plus the action remapping network of step 2.
struct Step2Checkpoint {
  nets::LatentModel model{nullptr};
  methods::Step1Summary summary;
  nets::ActionRemap remap{nullptr};
  int64_t remap_updates = 0;  ///< remapping steps taken when it was saved
  /// How the run that saved it acted greedily (files from before the option: ArgmaxLatent).
  methods::LatentActing acting = methods::LatentActing::ArgmaxLatent;
  /// The run's outcome memory (IlpoOptions::outcome_memory); null when it had none.
  std::shared_ptr<const methods::OutcomeMemory> memory;
};

/// Throws ilpo::InputError when the file cannot be written.
void save_step1(const std::string& path, const nets::LatentModel& model,
                const methods::Step1Summary& summary);
/// Loads onto `device`, in eval mode. Throws ilpo::InputError for a missing, truncated or foreign
/// file, or one of an unknown version.
Step1Checkpoint load_step1(const std::string& path, const c10::Device& device = c10::Device("cpu"));

void save_step2(const std::string& path, const nets::LatentModel& model,
                const methods::Step1Summary& summary, const nets::ActionRemap& remap,
                int64_t remap_updates, methods::LatentActing acting,
                const methods::OutcomeMemory* memory = nullptr);
Step2Checkpoint load_step2(const std::string& path, const c10::Device& device = c10::Device("cpu"));

}  // namespace ilpo::checkpoint
