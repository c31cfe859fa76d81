#pragma once
/// A fully connected classifier described as its layers, for passes written by hand instead of
/// through autograd (methods::DenseClassifierKernel): the MLP variants of BC's policy, BCO's
/// policy and BCO's inverse model all have this shape.
///
///   x_j (rows x D) -> standardise -> tower (shared by every input j) -> concatenate over j
///      -> head -> logits
///
/// Each layer is y = x Wᵀ + b, optionally followed by a leaky ReLU. The tensors are the modules'
/// own parameters and buffers (not copies), so a pass reads the current weights and writes the
/// gradients the modules' optimiser steps.

#include <cstdint>
#include <optional>
#include <vector>

#include <torch/types.h>

namespace ilpo::nets {

struct DenseLayer {
  torch::Tensor weight;  ///< out x in (torch::nn::Linear's layout)
  torch::Tensor bias;    ///< out
  bool lrelu = false;    ///< a leaky ReLU on the output
};

struct DenseClassifierLayout {
  int64_t inputs = 1;          ///< how many row-aligned inputs the tower reads (BCO's f: s and s')
  torch::Tensor mean, stddev;  ///< (x - mean) / stddev per input dimension before the tower
  std::vector<DenseLayer> tower;
  std::vector<DenseLayer> head;  ///< reads the towers' outputs side by side; the last gives logits
  float leak = 0.2f;
};

/// An optional layout: empty when a network is not a plain MLP (conv encoders).
using MaybeDenseLayout = std::optional<DenseClassifierLayout>;

class StandardizerImpl;
class EncoderImpl;

/// The layout of standardise -> `encoder` -> lrelu (every head in this project applies one to the
/// embedding) -> `head`, with the encoder shared by `inputs` inputs. Empty when the encoder has
/// no dense layers.
MaybeDenseLayout classifier_layout(const StandardizerImpl& standardizer, const EncoderImpl& encoder,
                                   int64_t inputs, std::vector<DenseLayer> head, double leak);

}  // namespace ilpo::nets
