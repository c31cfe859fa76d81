#pragma once
/// Adam's hyperparameters as a plain struct (no LibTorch), for option structs.

namespace ilpo::common {

struct AdamConfig {
  double lr = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;
};

}  // namespace ilpo::common
