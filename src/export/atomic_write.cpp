// Temp file + rename, with one-line errors that name the path and the reason.
#include "dancenet/export/atomic_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace dancenet::exporter {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw std::runtime_error("cannot write '" + path + "': " + why);
}

// Creates and fills a temporary file beside `path`; returns its name.
std::string write_temp(const std::string& path, const std::string& bytes) {
  const fs::path target(path);
  if (target.filename().empty()) fail(path, "not a file name");
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::exists(folder, ec)) fail(path, "folder '" + folder.string() + "' does not exist");
  if (!fs::is_directory(folder, ec)) fail(path, "'" + folder.string() + "' is not a folder");
  if (fs::is_directory(target, ec)) fail(path, "it is a folder");
  std::string name = target.filename().string();
  name.insert(name.begin(), '.');  // hidden while incomplete
  name += ".tmp-XXXXXX";
  std::string temp = (folder / name).string();
  const int fd = mkstemp(temp.data());
  if (fd < 0) fail(path, std::strerror(errno));
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      ::unlink(temp.c_str());
      fail(path, std::strerror(err));
    }
    done += static_cast<size_t>(n);
  }
  // mkstemp creates 0600; outputs are meant to be shared (opened in Blender, copied), so
  // they get the usual rw-r--r-- (reading the umask would mean changing it, a race).
  ::fchmod(fd, 0644);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    fail(path, std::strerror(err));
  }
  return temp;
}

}  // namespace

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> temps;
  try {
    for (const auto& [path, bytes] : files) temps.push_back(write_temp(path, bytes));
    for (size_t i = 0; i < files.size(); ++i) {
      if (std::rename(temps[i].c_str(), files[i].first.c_str()) != 0) fail(files[i].first, std::strerror(errno));
      temps[i].clear();
    }
  } catch (...) {
    for (const auto& t : temps)
      if (!t.empty()) ::unlink(t.c_str());
    throw;
  }
}

}  // namespace dancenet::exporter
