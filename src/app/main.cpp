// handrig's command line (DESIGN.md §5): dispatches to the subcommands and is the edge where
// errors become messages and exit statuses: 0 success, 1 bad input, 2 bad usage.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/command_editor.h"
#include "app/command_line.h"
#include "app/commands.h"
#include "dffd/error.h"
#include "exchange/mesh_formats.h"
#include "handrig/version.h"

namespace handrig::app {
namespace {

const Command* const kCommands[] = {&kDeformCommand,  &kPoseCommand,  &kRenderCommand,   &kValidateCommand,
                                    &kAutorigCommand, &kSkeletonCommand, &kMorphCommand, &kMakeHandCommand,
                                    &kScriptCommand, &kExportCommand, &kRomCommand,
                                    &kQualityCommand};

std::string help_text() {
  std::string text =
      std::string("handrig ") + kVersion + ": rig hands with Dirichlet free-form deformations (DFFD)\n\nusage:\n";
  const auto line = [&](const std::string& usage, const std::string& summary) {
    // A usage too long for the column puts its summary on the next line.
    text += "  " + usage + (usage.size() < 40 ? std::string(40 - usage.size(), ' ') : "\n" + std::string(42, ' ')) + summary + "\n";
  };
  line("handrig [RIG.json] [--size WxH]", "the editor window (default: the bundled hand); no display: a picture");
  for (const Command* c : kCommands) line(c->usage, c->summary);
  line("handrig --help", "show this help");
  line("handrig --version", "show the version");
  text +=
      "\n'handrig COMMAND --help' describes a command.\n"
      "Exit status: 0 success, 1 bad input (the message is on stderr), 2 bad usage.\n";
  return text;
}

/// Messages are one line on stderr: a multi-line message from a library is joined.
std::string one_line(std::string message) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  while (!message.empty() && message.back() == ' ') message.pop_back();
  return message;
}

int dispatch(const std::vector<std::string>& args) {
  if (is_editor_invocation(args)) return run_editor(args);  // `handrig [RIG.json]`: the editor window
  const std::string& first = args[0];
  if (first == "--help" || first == "-h") {
    std::cout << help_text();
    return 0;
  }
  if (first == "--version") {
    std::cout << "handrig " << kVersion << "\n";
    return 0;
  }
  if (first.starts_with("-")) throw UsageError("unknown option " + first, help_text());
  for (const Command* c : kCommands)
    if (first == c->name) return c->run(std::span<const std::string>(args).subspan(1));
  throw UsageError("unknown command \"" + first + "\"", help_text());
}

}  // namespace
}  // namespace handrig::app

int main(int argc, char** argv) {
  using namespace handrig;
  try {
    exchange::register_exchange_formats();  // glTF, FBX, ... wherever a mesh is read
    return app::dispatch(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const app::UsageError& e) {
    std::cerr << "handrig: " << app::one_line(e.what()) << "\n" << e.usage();
    return 2;
  } catch (const InputError& e) {
    std::cerr << app::one_line(e.what()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "handrig: internal error: " << app::one_line(e.what()) << "\n";
    return 1;
  } catch (...) {
    std::cerr << "handrig: internal error: unknown exception\n";
    return 1;
  }
}
