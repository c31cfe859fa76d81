#pragma once
/// The arithmetic of an image step-1 step, for `ilpo bench train --only conv`'s bound. No
/// LibTorch here.

#include <cstdint>

namespace ilpo::cli {

/// The FLOPs (2 per multiply-add) of one conv step-1 step as Step1Trainer takes it for
/// 3 x size x size frames with winners_only_backward:
/// - E_p forward and backward on the batch (no input gradient at its first level);
/// - G's no-graph forward over all batch x latents frames, its skip deconvolutions once per row
///   and its first deconvolution split into a part per row and a part per latent;
/// - G forward and backward over the batch's winning latents (the same split).
/// A 4x4 stride-2 (de)convolution costs 2 x 16 x C_in x C_out per pixel of its smaller side; a
/// backward costs its forward twice (input and weight gradients). π, the losses and elementwise
/// work are left out (under 0.1% of a step). Throws ilpo::InputError for a side the conv stack
/// cannot take (nets::conv_layout).
double conv_step1_flops(int64_t size, int64_t latents, int64_t batch, int64_t latent_embedding);

}  // namespace ilpo::cli
