// Saved policies from Python: `ilpo._ilpo.load_policy` over methods::load_policy, the loader
// `ilpo eval` uses, so a file that one plays the other plays the same way.
#include <memory>
#include <string>
#include <vector>

#include "bindings.h"
#include "ilpo/methods/saved_policy.h"

namespace ilpo::python {
namespace {

class PyPolicy {
 public:
  explicit PyPolicy(std::unique_ptr<methods::SavedPolicy> policy) : policy_(std::move(policy)) {}

  const methods::SavedPolicy& policy() const { return *policy_; }

  /// A batch B x shape, or one observation of the shape (then one action, not an array).
  py::object act(const py::array& observations) {
    const envs::ObservationSpace& space = policy_->observation_space();
    const auto rank = static_cast<py::ssize_t>(space.shape.size());
    const bool single = observations.ndim() == rank;
    bool fits = single || observations.ndim() == rank + 1;
    for (py::ssize_t d = 0; fits && d < rank; ++d)
      fits = observations.shape(observations.ndim() - rank + d) == space.shape[d];
    if (!fits)
      throw py::value_error(policy_->path() + ": act: observations of shape " +
                            shape_of(observations) + ", the policy reads " +
                            envs::shape_text(space.shape) + " (one) or B x that (a batch)");
    // Images are bytes: a float image (say scaled to [0, 1]) would be truncated to zeros by a
    // silent conversion, so it is refused; vectors of any real dtype are converted to float32.
    if (space.dtype == envs::ObsDtype::UInt8 && !observations.dtype().is(py::dtype::of<uint8_t>()))
      throw py::value_error(policy_->path() + ": act: the policy reads uint8 images, got dtype " +
                            std::string(py::str(observations.dtype())));
    const int64_t rows = single ? 1 : observations.shape(0);
    std::vector<int> actions;
    if (space.dtype == envs::ObsDtype::Float32)
      run(py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(observations), rows,
          actions);
    else
      run(py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(observations),
          rows, actions);
    if (single) return py::int_(actions.front());
    py::array_t<int64_t> out(static_cast<py::ssize_t>(actions.size()));
    for (size_t i = 0; i < actions.size(); ++i) out.mutable_data()[i] = actions[i];
    return std::move(out);
  }

 private:
  void run(const py::array& rows_data, int64_t rows, std::vector<int>& actions) {
    if (!rows_data) throw py::error_already_set();
    if (rows == 0) return;
    const void* data = rows_data.data();
    py::gil_scoped_release release;  // the networks run without the GIL
    policy_->act(data, rows, actions);
  }

  static std::string shape_of(const py::array& a) {
    std::vector<int64_t> shape;
    for (py::ssize_t d = 0; d < a.ndim(); ++d) shape.push_back(a.shape(d));
    return envs::shape_text(shape);
  }

  std::unique_ptr<methods::SavedPolicy> policy_;
};

}  // namespace

void bind_policy(py::module_& m) {
  py::class_<PyPolicy>(m, "Policy", "A saved policy acting greedily (ilpo.load_policy).")
      .def("act", &PyPolicy::act, py::arg("observations"),
           "Greedy actions: an int64 array for a batch B x obs_shape, an int for one observation.")
      .def_property_readonly("method", [](const PyPolicy& p) { return p.policy().method(); })
      .def_property_readonly("path", [](const PyPolicy& p) { return p.policy().path(); })
      .def_property_readonly("num_actions",
                             [](const PyPolicy& p) { return p.policy().num_actions(); })
      .def_property_readonly(
          "observation_dtype",
          [](const PyPolicy& p) { return envs::to_string(p.policy().observation_space().dtype); })
      .def_property_readonly("observation_shape", [](const PyPolicy& p) {
        py::tuple t(p.policy().observation_space().shape.size());
        for (size_t i = 0; i < t.size(); ++i) t[i] = p.policy().observation_space().shape[i];
        return t;
      });
  m.def(
      "load_policy",
      [](const std::string& path, const std::string& device) {
        return PyPolicy(methods::load_policy(path, device));
      },
      py::arg("path"), py::arg("device") = "cpu",
      "The policy saved at `path` (a checkpoint, or a run's seed directory), any method's.");
}

}  // namespace ilpo::python
