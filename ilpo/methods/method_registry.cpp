#include "ilpo/methods/method_registry.h"

#include <stdexcept>

#include "base/input_error.h"
#include "base/process_registry.h"

namespace ilpo::methods {

const char* to_string(DemonstrationUse use) {
  switch (use) {
    case DemonstrationUse::None:
      return "none";
    case DemonstrationUse::StatesOnly:
      return "states";
    case DemonstrationUse::StatesAndActions:
      return "states and actions";
  }
  return "?";
}

namespace {
/// A method's name is its config section and a column value: a lowercase identifier.
bool is_section_name(const std::string& name) {
  if (name.empty() || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  for (const char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}
}  // namespace

void MethodRegistry::add(MethodRegistration r) {
  if (!is_section_name(r.name))
    throw std::logic_error("method name '" + r.name + "': expected [a-z][a-z0-9_]*");
  if (find_or_null(r.name)) throw std::logic_error("method '" + r.name + "' registered twice");
  if (!r.make) throw std::logic_error("method '" + r.name + "' has no factory");
  if (!r.options.empty() && !r.read_options)
    throw std::logic_error("method '" + r.name + "' declares options without a reader (bind)");
  if (static_cast<bool>(r.can_train_offline_jointly) != static_cast<bool>(r.train_offline_jointly))
    throw std::logic_error("method '" + r.name + "': joint offline training needs both functions");
  const bool saves_policy = !r.policy_file.empty();
  if (saves_policy != !r.policy_format.empty() || saves_policy != static_cast<bool>(r.load_policy))
    throw std::logic_error("method '" + r.name +
                           "': a saved policy needs its file, its format and its loader");
  for (const auto& other : registrations_)
    if (saves_policy &&
        (other.policy_format == r.policy_format || other.policy_file == r.policy_file))
      throw std::logic_error("method '" + r.name + "': policy file or format of '" + other.name +
                             "'");
  registrations_.push_back(std::move(r));
}

const MethodRegistration* MethodRegistry::find_or_null(const std::string& name) const {
  for (const auto& r : registrations_)
    if (r.name == name) return &r;
  return nullptr;
}

const MethodRegistration& MethodRegistry::find(const std::string& name) const {
  if (const auto* r = find_or_null(name)) return *r;
  std::string known;
  for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown method '" + name + "'; registered: " + known);
}

std::vector<std::string> MethodRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& r : registrations_) out.push_back(r.name);
  return out;
}

MethodRegistry& method_registry() {
  return process_registry<MethodRegistry, register_builtin_methods>();
}

}  // namespace ilpo::methods
