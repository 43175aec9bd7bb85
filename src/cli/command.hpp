// The subcommand registry of the `dancenet` binary.
//
// Each subcommand lives in its own file (src/cli/<name>.cpp) and registers itself with a
// file-scope `Command` object, so adding a subcommand touches no shared file. The binary
// lists them in `--help` in DESIGN.md's order (the `order` field); a subcommand that is
// not built yet is simply absent.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace dancenet::cli {

// `setup` adds the subcommand's options to `sub` and returns the function that runs it.
// The runner returns the process exit status; it reports failure by throwing (main turns
// any exception into one line on stderr and exit status 1).
using Runner = std::function<int()>;
using Setup = std::function<Runner(CLI::App& sub)>;

struct Command {
  Command(std::string name, std::string description, int order, Setup setup);
};

// DESIGN.md's order of the subcommands, for `--help`.
enum Order : int {
  kSynth = 10, kBeats = 20, kFitBars = 25, kFeatures = 30, kFit = 40, kPrepare = 50, kTrain = 60,
  kGenerate = 70, kView = 75, kEval = 80, kInfo = 90, kBench = 100,
};

}  // namespace dancenet::cli
