// Reading a whole JSON file with the project's one-line errors, for every module that reads
// one (configs, the skeleton, motion JSON, style vocabularies).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace dancenet::core {

// Parses the file at `path`. Throws std::runtime_error "PATH: cannot open WHAT",
// "PATH: empty file" or "PATH: not valid JSON (parser's reason)"; `what` names the kind of
// file for the first ("config", "skeleton file", ...).
nlohmann::json read_json_file(const std::string& path, const std::string& what);

}  // namespace dancenet::core
