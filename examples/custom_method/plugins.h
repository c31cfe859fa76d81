#pragma once
/// What this program adds to ilpo: the environment LineWalk-v0, its expert `scripted` and the
/// method `lookahead`. Registration is an explicit call made by main() before the command line
/// runs, never a static initialiser (which the linker may drop).

namespace ilpo::methods {
class MethodRegistry;
}

namespace line_walk {

void register_lookahead_method(ilpo::methods::MethodRegistry& registry);

/// Registers all three with ilpo's process-wide registries.
void register_plugins();

}  // namespace line_walk
