// Writing a file atomically: the content goes to PATH.tmp-PID, then is renamed onto PATH,
// so readers never see a half-written file.
#pragma once

#include <string>

namespace dancenet::motion::detail {

void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace dancenet::motion::detail
