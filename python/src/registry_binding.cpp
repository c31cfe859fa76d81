// The environment registry from Python (`ilpo.envs()`), and the conversions the other bindings
// share: keyword arguments to EnvParams, a spec to a dict, observations to numpy arrays.
#include <cstring>

#include "bindings.h"
#include "envs/registry.h"

namespace ilpo::python {

envs::EnvParams env_params(const py::dict& params) {
  envs::EnvParams out;
  for (const auto& [key, value] : params) {
    const std::string name = py::str(key);
    // Python's True prints as "True"; ParamReader reads "true". Checked before int: bool is one.
    out[name] = py::isinstance<py::bool_>(value) ? (value.cast<bool>() ? "true" : "false")
                                                 : std::string(py::str(value));
  }
  return out;
}

namespace {

py::array_t<float> bounds(const std::vector<float>& values) {
  py::array_t<float> a(static_cast<py::ssize_t>(values.size()));
  std::memcpy(a.mutable_data(), values.data(), values.size() * sizeof(float));
  return a;
}

}  // namespace

py::dict spec_dict(const envs::EnvSpec& spec) {
  const envs::ObservationSpace& space = spec.observation_space;
  py::dict d;
  d["id"] = spec.name;
  d["dtype"] = envs::to_string(space.dtype);
  py::tuple shape(space.shape.size());
  for (size_t i = 0; i < space.shape.size(); ++i) shape[i] = space.shape[i];
  d["shape"] = shape;
  d["low"] = space.low.empty() ? py::object(py::none()) : py::object(bounds(space.low));
  d["high"] = space.high.empty() ? py::object(py::none()) : py::object(bounds(space.high));
  d["num_actions"] = spec.num_actions;
  d["max_episode_steps"] = spec.max_episode_steps;
  d["reward_threshold"] =
      spec.reward_threshold ? py::object(py::float_(*spec.reward_threshold)) : py::none();
  return d;
}

const void* observation_data(const envs::Observation& observation,
                             const envs::ObservationSpace& space) {
  return space.dtype == envs::ObsDtype::Float32
             ? static_cast<const void*>(observation.values.data())
             : static_cast<const void*>(observation.pixels.data());
}

py::array observation_array(const envs::ObservationSpace& space, const void* data, int64_t rows,
                            bool batched) {
  std::vector<py::ssize_t> shape;
  if (batched) shape.push_back(rows);
  for (const int64_t d : space.shape) shape.push_back(d);
  const bool floats = space.dtype == envs::ObsDtype::Float32;
  py::array a = floats ? py::array(py::dtype::of<float>(), shape)
                       : py::array(py::dtype::of<uint8_t>(), shape);
  std::memcpy(a.mutable_data(), data, static_cast<size_t>(a.nbytes()));
  return a;
}

void bind_registry(py::module_& m) {
  m.def(
      "env_names", [] { return envs::env_registry().names(); },
      "The registered environments' names, in registration order.");
  m.def(
      "registrations",
      [] {
        py::list out;
        for (const envs::EnvRegistration& r : envs::env_registry().registrations()) {
          py::list params;
          for (const envs::ParamDecl& p : r.params)
            params.append(py::dict(py::arg("name") = p.name, py::arg("default") = p.default_value,
                                   py::arg("help") = p.help));
          out.append(py::dict(py::arg("name") = r.name, py::arg("description") = r.description,
                              py::arg("params") = params,
                              py::arg("spec") = spec_dict(envs::make_env(r.name)->spec())));
        }
        return out;
      },
      "Every registration: name, description, parameters (name, default, help) and the spec with "
      "the default parameters.");
  m.def(
      "spec",
      [](const std::string& name, const py::dict& params) {
        return spec_dict(envs::make_env(name, env_params(params))->spec());
      },
      py::arg("name"), py::arg("params") = py::dict(),
      "The spec of `name` built with `params`; ValueError for an unknown name or parameter.");
}

}  // namespace ilpo::python
