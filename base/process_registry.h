#pragma once
/// The one process-wide instance of a registry (environments, experts, methods), built on first
/// use with its built-in entries: not a static initialiser, which the linker may drop from a
/// static library, and never destroyed, so that it outlives every other static that uses it.

namespace ilpo {

template <class Registry, void (*AddBuiltins)(Registry&)>
Registry& process_registry() {
  static Registry* registry = [] {
    auto* created = new Registry();
    AddBuiltins(*created);
    return created;
  }();
  return *registry;
}

}  // namespace ilpo
