// One environment from Python: `ilpo._ilpo.Env`, which python/ilpo/env.py wraps as a Gymnasium
// Env. Every call returns new arrays (an observation the caller keeps is never overwritten);
// the C++ side reuses its own buffers, so stepping allocates only the returned array.
#include <optional>
#include <stdexcept>

#include "bindings.h"
#include "envs/registry.h"

namespace ilpo::python {
namespace {

class PyEnv {
 public:
  PyEnv(const std::string& name, const py::dict& params)
      : env_(envs::make_env(name, env_params(params))) {}

  const envs::EnvSpec& spec() const { return env_->spec(); }

  py::array reset(std::optional<uint64_t> seed) {
    env_->reset(seed, result_.observation);
    return observation();
  }

  py::tuple step(int action) {
    try {
      env_->step(action, result_);
    } catch (const std::out_of_range& e) {  // Python's convention: a bad value is a ValueError
      throw py::value_error(e.what());
    }
    return py::make_tuple(observation(), result_.reward, result_.terminated, result_.truncated,
                          py::dict());
  }

  py::array observation() const {
    const envs::ObservationSpace& space = spec().observation_space;
    return observation_array(space, observation_data(result_.observation, space), 1, false);
  }

  py::array_t<double> state() const {
    if (!env_->has_state_vector()) throw py::value_error(spec().name + " has no state vector");
    const std::vector<double> s = env_->state_vector();
    py::array_t<double> a(static_cast<py::ssize_t>(s.size()));
    std::copy(s.begin(), s.end(), a.mutable_data());
    return a;
  }

  py::array set_state(const std::vector<double>& state, int elapsed_steps) {
    if (!env_->has_state_vector()) throw py::value_error(spec().name + " has no state vector");
    try {
      env_->set_state_vector(state, elapsed_steps);
    } catch (const std::exception& e) {  // a vector of the wrong length
      throw py::value_error(spec().name + ": set_state: " + e.what());
    }
    env_->observe(result_.observation);
    return observation();
  }

  int elapsed_steps() const { return env_->elapsed_steps(); }

 private:
  std::unique_ptr<envs::Env> env_;
  envs::StepResult result_;
};

}  // namespace

void bind_env(py::module_& m) {
  py::class_<PyEnv>(m, "Env", "One C++ environment (wrapped by ilpo.make as a Gymnasium Env).")
      .def(py::init<const std::string&, const py::dict&>(), py::arg("name"),
           py::arg("params") = py::dict())
      .def_property_readonly("spec", [](const PyEnv& e) { return spec_dict(e.spec()); })
      .def("reset", &PyEnv::reset, py::arg("seed") = py::none(),
           "Starts an episode; with a seed the env's RNG is re-seeded first. Returns obs.")
      .def("step", &PyEnv::step, py::arg("action"),
           "(obs, reward, terminated, truncated, {}); ValueError for an action out of range.")
      .def("observation", &PyEnv::observation, "The current observation (a new array).")
      .def("state", &PyEnv::state, "The simulator's full state (float64), where it has one.")
      .def("set_state", &PyEnv::set_state, py::arg("state"), py::arg("elapsed_steps") = 0,
           "Sets the state and the step count that drives the time limit; returns obs.")
      .def_property_readonly("elapsed_steps", &PyEnv::elapsed_steps);
}

}  // namespace ilpo::python
