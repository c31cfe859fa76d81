// BC's and BCO's updates and BCO's relabelling, timed through the hand-written pass and through
// autograd on the same networks, with the arithmetic bound of each.
#include "experiments/cli/bench_classifiers.h"
#include "experiments/cli/bench_timing.h"

#include <algorithm>
#include <functional>
#include <memory>

#include <torch/torch.h>

#include "envs/registry.h"
#include "ilpo/methods/bc/bc_policy.h"
#include "ilpo/methods/bco/bco_networks.h"
#include "ilpo/methods/common/classifier_trainer.h"

namespace ilpo::cli {
namespace {

constexpr int64_t kBatch = 32;
constexpr int64_t kDemonstrationRows = 45000;  // Figure 3's 50,000 steps less the validation
constexpr int64_t kInteractionRows = 1000;     // BCO's buffer at the end of a run

/// FLOPs of the layout's products over `rows` rows: forward only, or forward and backward (the
/// weight gradient of every layer, the input gradient of every layer but the first).
double layout_flops(const nets::DenseClassifierLayout& layout, int64_t rows, bool backward) {
  double f = 0;
  bool first = true;
  for (const auto* part : {&layout.tower, &layout.head}) {
    const int64_t n = part == &layout.tower ? layout.inputs * rows : rows;
    for (const nets::DenseLayer& l : *part) {
      const double one = 2.0 * static_cast<double>(n * l.weight.size(0) * l.weight.size(1));
      f += one;
      if (backward) f += first ? one : 2 * one;
      first = false;
    }
  }
  return f;
}

struct Network {
  std::shared_ptr<torch::nn::Module> module;  // keeps the network alive
  methods::ClassifierNetwork network;
};

Network bc_policy(int64_t dims, int64_t actions) {
  methods::BcPolicyOptions o;
  o.observation_shape = {dims};
  o.num_actions = actions;
  auto m = methods::BcPolicy(o).ptr();
  return {m,
          {m->parameters(), [m](const auto& in) { return m->forward(in[0]); }, m->dense_layout()}};
}

methods::BcoNetworkOptions bco_options(int64_t dims, int64_t actions) {
  methods::BcoNetworkOptions o;
  o.observation_shape = {dims};
  o.num_actions = actions;
  return o;
}

Network bco_policy(int64_t dims, int64_t actions) {
  auto m = methods::BcoPolicy(bco_options(dims, actions)).ptr();
  return {m,
          {m->parameters(), [m](const auto& in) { return m->forward(in[0]); }, m->dense_layout()}};
}

Network inverse_model(int64_t dims, int64_t actions) {
  auto m = methods::InverseDynamics(bco_options(dims, actions)).ptr();
  return {m,
          {m->parameters(), [m](const auto& in) { return m->forward(in[0], in[1]); },
           m->dense_layout()}};
}

/// Microseconds per update (or per predict call) for a fresh copy of the network.
double time_network(const std::function<Network()>& make, const std::vector<torch::Tensor>& inputs,
                    const torch::Tensor& labels, bool hand_written, bool relabel, int steps,
                    int reps) {
  torch::manual_seed(0);
  Network n = make();
  methods::ClassifierTrainerOptions t;
  t.batch_size = kBatch;
  t.adam = {1e-3, 0.9, 0.999, 1e-8};
  t.hand_written_pass = hand_written;
  methods::ClassifierTrainer trainer(n.network, t);
  if (relabel) return median_us_per_call([&] { trainer.predict(inputs); }, 1, reps);
  return median_us_per_call([&] { trainer.train(inputs, labels, steps, "bench"); }, 1, reps) /
         steps;
}

}  // namespace

std::vector<ClassifierFigure> classifier_figures(int steps, int reps, double peak_gflops) {
  std::vector<ClassifierFigure> figures;
  for (const std::string env : {"CartPole-v1", "Acrobot-v1", "MountainCar-v0"}) {
    const envs::EnvSpec spec = envs::make_env(env)->spec();
    const int64_t dims = spec.observation_space.shape.at(0), actions = spec.num_actions;
    torch::manual_seed(1);
    const torch::Tensor demo_s = torch::randn({kDemonstrationRows, dims}),
                        demo_s2 = demo_s + 0.1 * torch::randn({kDemonstrationRows, dims}),
                        demo_a = torch::randint(actions, {kDemonstrationRows}, torch::kInt64);
    const torch::Tensor buffer_s = demo_s.narrow(0, 0, kInteractionRows).contiguous(),
                        buffer_s2 = demo_s2.narrow(0, 0, kInteractionRows).contiguous(),
                        buffer_a = demo_a.narrow(0, 0, kInteractionRows).contiguous();
    struct Case {
      std::string name;
      std::function<Network()> make;
      std::vector<torch::Tensor> inputs;
      torch::Tensor labels;
      bool relabel;
    };
    const auto bc = [=] { return bc_policy(dims, actions); };
    const auto policy = [=] { return bco_policy(dims, actions); };
    const auto inverse = [=] { return inverse_model(dims, actions); };
    const std::vector<Case> cases{
        {"bc_update", bc, {demo_s}, demo_a, false},
        {"bco_inverse_update", inverse, {buffer_s, buffer_s2}, buffer_a, false},
        {"bco_policy_update", policy, {demo_s}, demo_a, false},
        {"bco_relabel", inverse, {demo_s, demo_s2}, demo_a, true},
    };
    for (const Case& c : cases) {
      ClassifierFigure f;
      f.name = c.name;
      f.env = env;
      f.us = time_network(c.make, c.inputs, c.labels, true, c.relabel, steps, reps);
      f.autograd_us = time_network(c.make, c.inputs, c.labels, false, c.relabel, steps, reps);
      const Network probe = c.make();
      const double flops = c.relabel ? layout_flops(*probe.network.dense, kDemonstrationRows, false)
                                     : layout_flops(*probe.network.dense, kBatch, true);
      f.mflop = flops / 1e6;
      f.bound_us = flops / (peak_gflops * 1e3);
      figures.push_back(f);
    }
  }
  return figures;
}

}  // namespace ilpo::cli
