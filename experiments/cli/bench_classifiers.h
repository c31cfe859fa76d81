#pragma once
/// `ilpo bench train --only classifiers`: BC's and BCO's network updates and BCO's relabelling
/// of the demonstrations, through the hand-written pass and through autograd, next to the
/// arithmetic bound of their matrix products. No LibTorch here.

#include <string>
#include <vector>

namespace ilpo::cli {

struct ClassifierFigure {
  std::string name;        ///< bc_update, bco_inverse_update, bco_policy_update, bco_relabel
  std::string env;         ///< whose sizes (observation dimensions, actions)
  double us = 0;           ///< per update (per relabelling of every demonstration for relabel)
  double autograd_us = 0;  ///< the same through LibTorch's autograd and forward
  double mflop = 0;        ///< its matrix products
  double bound_us = 0;     ///< those products at `peak_gflops`
};

/// Medians of `reps` repetitions after a warm-up, `steps` updates each, on the networks of the
/// Figure 3 settings (batch 32; BCO's inverse model on 1,000 interactions, its policy and BC on
/// 45,000 demonstration rows, the relabelling over those 45,000 transitions).
std::vector<ClassifierFigure> classifier_figures(int steps, int reps, double peak_gflops);

}  // namespace ilpo::cli
