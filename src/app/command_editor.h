#pragma once
// `handrig [RIG.json] [--size WxH]`: the editor window (main.cpp starts it when no subcommand is
// given). Without a display it says so and renders the editor's view to a PNG instead.
#include <span>
#include <string>

namespace handrig::app {

/// True when `args` are the editor's: none, a rig file (a .json) first, or --size first.
bool is_editor_invocation(std::span<const std::string> args);

/// Runs the editor on the rig `args` names (default: the bundled assets/hand.rig.json).
/// Returns the exit status; throws UsageError or InputError (a rig that does not load).
int run_editor(std::span<const std::string> args);

}  // namespace handrig::app
