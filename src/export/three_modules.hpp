// The three.js ES modules a web page needs, found where tools/setup installs the npm package
// (core::resource_path), their relative imports rewritten to bare specifiers so that one
// import map of data: URLs serves them all from inside a single file.
#pragma once

#include <string>
#include <vector>

namespace dancenet::exporter {

struct ScriptModule {
  std::string specifier;  // "three" for build/three.module.js, else "three/<path in the package>"
  std::string source;     // the module's code, its relative imports now bare specifiers
};

// The three package's folder (tools/consumers/node_modules/three below core::resource_path's
// roots). Throws naming `what` when three.js is not installed there.
std::string three_root(const std::string& what);

// `entries` (paths inside the three package, e.g. "examples/jsm/loaders/GLTFLoader.js") and
// every module they import, transitively. Throws std::runtime_error naming `what` (the file
// being written) when three.js is not installed or a module it imports is missing.
std::vector<ScriptModule> three_modules(const std::vector<std::string>& entries, const std::string& what);

// The page's <script type="importmap"> body: every module as a base64 data: URL.
std::string import_map(const std::vector<ScriptModule>& modules);

}  // namespace dancenet::exporter
