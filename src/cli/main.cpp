// Entry point of the `dancenet` command: collects the self-registered subcommands,
// parses the command line, and turns any failure (a bad command line too) into one line on stderr.
#include "cli/command.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <memory>
#include <vector>

namespace dancenet::cli {
namespace {

struct Entry {
  std::string name, description;
  int order;
  Setup setup;
};

std::vector<Entry>& registry() {
  static std::vector<Entry> entries;  // function-local: safe from static-init order
  return entries;
}

}  // namespace

Command::Command(std::string name, std::string description, int order, Setup setup) {
  registry().push_back({std::move(name), std::move(description), order, std::move(setup)});
}

}  // namespace dancenet::cli

int main(int argc, char** argv) {
  using namespace dancenet::cli;
  CLI::App app{"dancenet: music-driven 3D dance generation (DanceNet3D)", "dancenet"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "dancenet 0.1.0");

  auto& entries = registry();
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.order < b.order; });
  std::vector<std::pair<CLI::App*, Runner>> runners;
  for (auto& e : entries) {
    CLI::App* sub = app.add_subcommand(e.name, e.description);
    runners.emplace_back(sub, e.setup(*sub));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {  // a bad command line: one line, like every other error
    std::fprintf(stderr, "dancenet: %s (see --help)\n", e.what());
    return e.get_exit_code();
  }
  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dancenet: %s\n", e.what());
    return 1;
  }
  return 0;
}
