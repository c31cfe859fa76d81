// A method added from outside the project's sources, as a user's own program would add one:
// registered once, it is a valid `method`, its section is in the config schema with the struct's
// defaults, its validation runs at config load, and the runner drives it like a built-in one.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "cli_support.h"
#include "base/input_error.h"
#include "experiments/config/config_schema.h"
#include "experiments/config/config_tree.h"
#include "experiments/config/experiment_config.h"
#include "experiments/runner/experiment_runner.h"
#include "ilpo/methods/method_registry.h"

namespace {

using ilpo::config::ConfigTree;
namespace m = ilpo::methods;

struct ConstantOptions {
  int action = 0;
  double unused_rate = 0.25;
  int threads = 1;
};

/// Always the same action; "learns" online only so that the runner steps it.
class ConstantMethod : public m::Method {
 public:
  explicit ConstantMethod(ConstantOptions options) : options_(options) {}
  std::string name() const override { return "constant"; }
  bool learns_online() const override { return true; }
  int act_online(const ilpo::envs::Env&, const ilpo::envs::Observation&) override {
    return options_.action;
  }
  void observe_online(const m::OnlineTransition&) override { ++observed_; }
  void act_greedy(ilpo::envs::VectorEnv& envs, std::vector<int>& actions) override {
    actions.assign(envs.size(), options_.action);
  }
  std::vector<m::Metric> metrics() const override {
    return {{"observed", static_cast<double>(observed_)}};
  }

 private:
  ConstantOptions options_;
  int64_t observed_ = 0;
};

void register_constant_method() {
  if (m::method_registry().find_or_null("constant")) return;
  m::OptionBinder<ConstantOptions> keys;
  keys.add("action", &ConstantOptions::action, "the action taken at every step", 0, 100)
      .add("unused_rate", &ConstantOptions::unused_rate, "a float key, to check its default", 0, 1);
  m::MethodRegistration r;
  r.name = "constant";
  r.description = "the same action at every step (a test method)";
  r.bind(keys,
         [](ConstantOptions& o, const m::CommonSettings& common) { o.threads = common.threads; });
  r.validate = [](const std::any& any, const m::ConfigContext& context) {
    const auto& o = m::options_as<ConstantOptions>(any);
    if (o.action >= context.spec.num_actions)
      throw ilpo::InputError("constant.action: " + std::to_string(o.action) + " is not one of " +
                             context.spec.name + "'s " + std::to_string(context.spec.num_actions) +
                             " actions");
  };
  r.make = [](const std::any& any, const m::MethodSetup&) -> std::unique_ptr<m::Method> {
    return std::make_unique<ConstantMethod>(m::options_as<ConstantOptions>(any));
  };
  m::method_registry().add(std::move(r));
}

/// A second registration under a taken name, or one under a name that cannot be a section.
void register_again(const std::string& name) {
  m::MethodRegistration r;
  r.name = name;
  r.make = [](const std::any&, const m::MethodSetup&) -> std::unique_ptr<m::Method> {
    return nullptr;
  };
  m::method_registry().add(std::move(r));
}

}  // namespace

TEST_CASE("a method registered outside the project joins the schema with its struct's defaults",
          "[config][methods]") {
  register_constant_method();
  const auto* action = ilpo::config::find_key("constant.action");
  REQUIRE(action != nullptr);
  CHECK(action->default_yaml == "0");
  CHECK(action->max == 100);
  CHECK(ilpo::config::find_key("constant.unused_rate")->default_yaml == "0.25");
  const auto* method = ilpo::config::find_key("method");
  CHECK(std::find(method->choices.begin(), method->choices.end(), "constant") !=
        method->choices.end());
  CHECK_THAT(ilpo::config::describe_schema(true),
             Catch::Contains("| `constant` | none | the same action at every step"));

  const auto tree = ConfigTree::load_string("method: constant\nconstant: {action: 1}\n", "c.yaml");
  const auto config = ilpo::config::to_experiment_config(tree, "c");
  CHECK(config.options<ConstantOptions>().action == 1);
  CHECK_FALSE(config.uses_demonstrations());
  // The method's own validation, with the file named.
  CHECK_THROWS_WITH(
      ilpo::config::to_experiment_config(
          ConfigTree::load_string("method: constant\nconstant: {action: 2}\n", "c.yaml"), "c"),
      Catch::Contains("c.yaml") && Catch::Contains("constant.action: 2") &&
          Catch::Contains("2 actions"));
  // The key's declared range, checked by the config layer.
  CHECK_THROWS_WITH(ConfigTree::load_string("constant: {action: 101}\n", "c.yaml"),
                    Catch::Contains("constant.action") && Catch::Contains("0 .. 100"));
  CHECK_THROWS_AS(register_again("constant"), std::logic_error);
  CHECK_THROWS_AS(register_again("Constant-2"), std::logic_error);
  CHECK_THROWS_AS(register_again("ilpo"), std::logic_error);
}

TEST_CASE("the runner drives a method registered outside the project like a built-in one",
          "[run][methods]") {
  register_constant_method();
  TempDir dir("constant");
  auto tree = ConfigTree::load_string(
      "method: constant\nseeds: [0, 1]\nschedule: {interactions: 20, eval_every: 10, "
      "eval_episodes: 2}\n",
      "c.yaml");
  const auto config = ilpo::config::to_experiment_config(tree, "c");
  const auto result = ilpo::runner::run_experiment(config, tree.to_yaml(), dir.str() + "/out");
  REQUIRE(result.summaries.size() == 2);
  REQUIRE(result.rows.size() == 2 * 3);  // interactions 0, 10, 20 of each seed
  for (const auto& row : result.rows) {
    CHECK(row.method == "constant");
    // CartPole-v1 pushed left every step falls within a handful of steps.
    CHECK(row.return_mean < 15);
    REQUIRE(row.metrics.size() == 1);
    CHECK(row.metrics[0].value == row.interactions);
  }
  std::ifstream curves(dir.str() + "/out/curves.csv");
  std::stringstream text;
  text << curves.rdbuf();
  CHECK_THAT(text.str(), Catch::Contains("CartPole-v1,constant,1,20,"));
}
