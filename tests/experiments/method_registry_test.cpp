// A method added from outside the project's sources, as a user's own program would add one:
// registered once, it is a valid `method`, its section is in the config schema with the struct's
// defaults, its validation runs at config load, and the runner drives it like a built-in one.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "base/input_error.h"
#include "cli_support.h"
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

namespace {
enum class Shape { Round, Square };
struct Nested {
  double rate = 0.001;
};
struct BinderOptions {
  int64_t steps = 500;
  bool flag = true;
  std::string path;
  Shape shape = Shape::Square;
  Nested nested;
};

/// A source that returns fixed values, counting what was asked for.
struct FixedSource : m::OptionSource {
  mutable std::vector<std::string> asked;
  int64_t get_int(const std::string& key) const override { return asked.push_back(key), 7; }
  double get_double(const std::string& key) const override { return asked.push_back(key), 0.5; }
  bool get_bool(const std::string& key) const override { return asked.push_back(key), false; }
  std::string get_string(const std::string& key) const override {
    asked.push_back(key);
    return key == "shape" ? "round" : "p.txt";
  }
};
}  // namespace

TEST_CASE("an option binder takes its defaults from the struct and fills it key by key",
          "[config][methods]") {
  m::OptionBinder<BinderOptions> keys;
  keys.add("steps", &BinderOptions::steps, "steps", 1, 1000)
      .add("flag", &BinderOptions::flag, "a flag")
      .add("path", &BinderOptions::path, "a path")
      .choice("shape", &BinderOptions::shape, {{"round", Shape::Round}, {"square", Shape::Square}},
              "a choice")
      .add(
          "rate", [](BinderOptions& o) -> double& { return o.nested.rate; }, "nested", 0, 1);
  const auto& decls = keys.decls();
  REQUIRE(decls.size() == 5);
  CHECK(decls[0].type == m::OptionType::Int);
  CHECK(decls[0].default_yaml == "500");
  CHECK(decls[0].max == 1000);
  CHECK(decls[1].type == m::OptionType::Bool);
  CHECK(decls[1].default_yaml == "true");
  CHECK(decls[2].type == m::OptionType::String);
  CHECK(decls[2].default_yaml == "\"\"");  // an empty string, as YAML
  CHECK(decls[3].type == m::OptionType::Choice);
  CHECK(decls[3].default_yaml == "square");
  CHECK(decls[3].choices == std::vector<std::string>{"round", "square"});
  CHECK(decls[4].type == m::OptionType::Double);
  CHECK(decls[4].default_yaml == "0.001");  // the shortest text that reads back as the value

  FixedSource source;
  const BinderOptions read = keys.read(source);
  CHECK(source.asked == std::vector<std::string>{"steps", "flag", "path", "shape", "rate"});
  CHECK(read.steps == 7);
  CHECK_FALSE(read.flag);
  CHECK(read.path == "p.txt");
  CHECK(read.shape == Shape::Round);
  CHECK(read.nested.rate == 0.5);

  // A default that is none of the choices cannot be declared.
  m::OptionBinder<BinderOptions> bad;
  CHECK_THROWS_AS(bad.choice("shape", &BinderOptions::shape, {{"round", Shape::Round}}, "only one"),
                  std::logic_error);
  CHECK(m::shortest_decimal(2e-4) == "0.0002");
  CHECK(m::shortest_decimal(0.1 + 0.2) == "0.30000000000000004");
}
