// N copies of one environment from Python: `ilpo._ilpo.VectorEnv` over the C++ VectorEnv (its
// worker threads, its same-step autoreset), which python/ilpo/vector_env.py wraps as a Gymnasium
// vector env. The GIL is released while the copies step, so other Python threads run meanwhile.
//
// The batch buffers are the VectorEnv's own: sized once, never reallocated, so a numpy view of
// them stays valid for the object's life (copy=False hands out that view, overwritten by the next
// step). Rewards and flags are always returned as fresh arrays, as Gymnasium's vector envs do.
#include <cstring>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "bindings.h"
#include "envs/registry.h"
#include "envs/vector_env.h"

namespace ilpo::python {
namespace {

class PyVectorEnv {
 public:
  PyVectorEnv(const std::string& name, const py::dict& params, int num_envs, int num_threads) {
    if (num_envs < 1) throw py::value_error("num_envs must be at least 1");
    if (num_threads < 1) throw py::value_error("num_threads must be at least 1");
    const envs::EnvParams values = env_params(params);
    envs::make_env(name, values);  // unknown names and bad parameters fail here, in this thread
    venv_ = std::make_unique<envs::VectorEnv>([&] { return envs::make_env(name, values); },
                                              envs::VectorEnvOptions{num_envs, num_threads});
    actions_.resize(static_cast<size_t>(num_envs));
  }

  const envs::EnvSpec& spec() const { return venv_->spec(); }
  int size() const { return venv_->size(); }
  const envs::ObservationSpace& space() const { return spec().observation_space; }
  const void* batch() const { return observation_data(venv_->observations(), space()); }

  // The GIL is released while the copies step, so two Python threads could step one object at
  // once: `busy_` makes the second wait (taken without the GIL, so the first can finish).
  void reset(std::optional<uint64_t> seed) {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(busy_);
    venv_->reset(seed);
  }

  void step(const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& actions) {
    if (actions.ndim() != 1 || actions.shape(0) != size())
      throw py::value_error("step: expected " + std::to_string(size()) +
                            " actions, one per env, got shape " + shape_of(actions));
    const int64_t* a = actions.data();
    const int n = spec().num_actions;
    for (int i = 0; i < size(); ++i) {
      if (a[i] < 0 || a[i] >= n)
        throw py::value_error(spec().name + ": action " + std::to_string(a[i]) + " of env " +
                              std::to_string(i) + " outside [0, " + std::to_string(n) + ")");
      actions_[static_cast<size_t>(i)] = static_cast<int>(a[i]);
    }
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(busy_);
    venv_->step(actions_);
  }

  template <typename T, typename Source>
  py::array_t<T> copy_of(const std::vector<Source>& values) const {
    static_assert(sizeof(T) == sizeof(Source), "a bit-for-bit copy");
    py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
    std::memcpy(out.mutable_data(), values.data(), values.size() * sizeof(T));
    return out;
  }

  envs::VectorEnv& venv() { return *venv_; }
  void check_index(int i) const {
    if (i < 0 || i >= size()) throw py::index_error("no env " + std::to_string(i));
  }

 private:
  static std::string shape_of(const py::array& a) {
    std::string text = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) text += (d ? ", " : "") + std::to_string(a.shape(d));
    return text + (a.ndim() == 1 ? ",)" : ")");
  }

  std::unique_ptr<envs::VectorEnv> venv_;
  std::vector<int> actions_;
  std::mutex busy_;
};

/// The batch as a numpy view owned by `self` (the Python object), or a copy of it.
py::array batch_array(PyVectorEnv& v, const py::object& self, bool copy) {
  if (copy) return observation_array(v.space(), v.batch(), v.size(), true);
  std::vector<py::ssize_t> shape{v.size()};
  for (const int64_t d : v.space().shape) shape.push_back(d);
  const auto dtype = v.space().dtype == envs::ObsDtype::Float32 ? py::dtype::of<float>()
                                                                : py::dtype::of<uint8_t>();
  return py::array(dtype, shape, v.batch(), self);
}

}  // namespace

void bind_vector_env(py::module_& m) {
  py::class_<PyVectorEnv>(m, "VectorEnv",
                          "N copies of one C++ environment (wrapped by ilpo.make_vec).")
      .def(py::init<const std::string&, const py::dict&, int, int>(), py::arg("name"),
           py::arg("params"), py::arg("num_envs"), py::arg("num_threads") = 1)
      .def_property_readonly("spec", [](const PyVectorEnv& v) { return spec_dict(v.spec()); })
      .def_property_readonly("num_envs", &PyVectorEnv::size)
      .def(
          "reset",
          [](py::object self, std::optional<uint64_t> seed, bool copy) {
            PyVectorEnv& v = self.cast<PyVectorEnv&>();
            v.reset(seed);
            return batch_array(v, self, copy);
          },
          py::arg("seed") = py::none(), py::arg("copy") = true,
          "Resets every copy (copy i with seed + i, or each continuing its stream); returns the "
          "observations.")
      .def(
          "step",
          [](py::object self,
             const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& actions,
             bool copy) {
            PyVectorEnv& v = self.cast<PyVectorEnv&>();
            v.step(actions);
            bool any_done = false;
            for (int i = 0; i < v.size() && !any_done; ++i) any_done = v.venv().done(i);
            return py::make_tuple(batch_array(v, self, copy), v.copy_of<double>(v.venv().rewards()),
                                  v.copy_of<bool>(v.venv().terminated()),
                                  v.copy_of<bool>(v.venv().truncated()), any_done);
          },
          py::arg("actions"), py::arg("copy") = true,
          "Steps every copy: (obs, rewards, terminated, truncated, any_done); a copy whose "
          "episode ended is reset in the same step (final_observation holds its last obs).")
      .def(
          "ended",
          [](PyVectorEnv& v) {
            // One call for every copy that ended in the last step (Python would make three per
            // copy): their indices, last observations (k x obs), and returns and lengths at
            // their index (zero elsewhere), as RecordEpisodeStatistics lays them out.
            std::vector<int> ended;
            for (int i = 0; i < v.size(); ++i)
              if (v.venv().done(i)) ended.push_back(i);
            const auto k = static_cast<int64_t>(ended.size());
            const int64_t obs_size = v.space().size();
            const size_t elem = v.space().dtype == envs::ObsDtype::Float32 ? sizeof(float) : 1;
            std::vector<uint8_t> finals(static_cast<size_t>(k * obs_size) * elem);
            py::array_t<int64_t> indices(k);
            py::array_t<double> returns(v.size());
            py::array_t<int64_t> lengths(v.size());
            std::fill_n(returns.mutable_data(), v.size(), 0.0);
            std::fill_n(lengths.mutable_data(), v.size(), 0);
            for (int64_t j = 0; j < k; ++j) {
              const int i = ended[static_cast<size_t>(j)];
              indices.mutable_data()[j] = i;
              returns.mutable_data()[i] = v.venv().episode_return(i);
              lengths.mutable_data()[i] = v.venv().episode_length(i);
              std::memcpy(finals.data() + static_cast<size_t>(j * obs_size) * elem,
                          observation_data(v.venv().final_observation(i), v.space()),
                          static_cast<size_t>(obs_size) * elem);
            }
            return py::make_tuple(indices, observation_array(v.space(), finals.data(), k, true),
                                  returns, lengths);
          },
          "(indices, final observations, returns, lengths) of the copies that ended in the last "
          "step.")
      .def(
          "final_observation",
          [](PyVectorEnv& v, int i) {
            v.check_index(i);
            const envs::Observation& last = v.venv().final_observation(i);
            return observation_array(v.space(), observation_data(last, v.space()), 1, false);
          },
          py::arg("i"), "The last observation of copy i's episode that ended in the last step.")
      .def(
          "episode_return",
          [](PyVectorEnv& v, int i) {
            v.check_index(i);
            return v.venv().episode_return(i);
          },
          py::arg("i"), "The return of copy i's episode that ended in the last step.")
      .def(
          "episode_length",
          [](PyVectorEnv& v, int i) {
            v.check_index(i);
            return v.venv().episode_length(i);
          },
          py::arg("i"), "The length of copy i's episode that ended in the last step.");
}

}  // namespace ilpo::python
