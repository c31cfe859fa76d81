#pragma once
// The pieces of the compiled module `ilpo._ilpo`, one file each; module.cpp calls every bind_*.
// No LibTorch here: only policy_binding.cpp reaches it, through methods/saved_policy.h.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>  // std::optional seeds, std::vector arguments and results

#include <cstdint>
#include <vector>

#include "envs/env.h"
#include "envs/env_params.h"
#include "envs/env_spec.h"

namespace ilpo::python {

namespace py = pybind11;

void bind_registry(py::module_& m);    // registry_binding.cpp
void bind_env(py::module_& m);         // env_binding.cpp
void bind_vector_env(py::module_& m);  // vector_env_binding.cpp
void bind_policy(py::module_& m);      // policy_binding.cpp

/// Keyword arguments as the registry takes them: every value as its text (bools as true/false,
/// the spelling ParamReader reads), so that bad values get the command line's own messages.
envs::EnvParams env_params(const py::dict& params);

/// The spec as a dict: id, dtype ("float32"/"uint8"), shape, low, high (float32 arrays, or None
/// for images), num_actions, max_episode_steps, reward_threshold (None when unset).
py::dict spec_dict(const envs::EnvSpec& spec);

/// A new numpy array of `rows` observations of `space` copied from `data` (shape rows x
/// space.shape, or space.shape alone when `batched` is false).
py::array observation_array(const envs::ObservationSpace& space, const void* data, int64_t rows,
                            bool batched);
/// The buffer of an Observation that `space` uses (values or pixels).
const void* observation_data(const envs::Observation& observation,
                             const envs::ObservationSpace& space);

}  // namespace ilpo::python
