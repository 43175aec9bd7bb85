// Temp file + fsync + rename (see atomic_file.hpp).
#include "dancenet/core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace dancenet::core {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw std::runtime_error("cannot write '" + path + "': " + why);
}

// A temporary file beside `path`, removed on destruction unless published.
class TempFile {
 public:
  explicit TempFile(const std::string& path) : path_(path) {
    const fs::path target(path);
    if (target.filename().empty()) fail(path, "not a file name");
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::exists(folder, ec)) fail(path, "folder '" + folder.string() + "' does not exist");
    if (!fs::is_directory(folder, ec)) fail(path, "'" + folder.string() + "' is not a folder");
    if (fs::is_directory(target, ec)) fail(path, "it is a folder");
    temp_ = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();  // hidden while incomplete
    const int fd = ::mkstemp(temp_.data());
    if (fd < 0) fail(path, std::strerror(errno));
    // mkstemp creates 0600; outputs are meant to be shared (opened in Blender, copied).
    ::fchmod(fd, 0644);
    ::close(fd);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  TempFile(TempFile&& o) noexcept : path_(std::move(o.path_)), temp_(std::move(o.temp_)) { o.temp_.clear(); }
  ~TempFile() {
    if (!temp_.empty()) ::unlink(temp_.c_str());
  }

  void fill(const std::function<void(std::ostream&)>& write) {
    errno = 0;
    std::ofstream out(temp_, std::ios::binary | std::ios::trunc);
    if (!out) fail(path_, std::strerror(errno ? errno : EIO));
    write(out);
    out.flush();
    if (!out) fail(path_, errno ? std::strerror(errno) : "write failed");
    out.close();
    // fsync, so the rename never publishes data that is still only in the page cache.
    const int fd = ::open(temp_.c_str(), O_RDONLY);
    if (fd < 0 || ::fsync(fd) != 0) {
      const int err = errno;
      if (fd >= 0) ::close(fd);
      fail(path_, std::strerror(err));
    }
    ::close(fd);
  }

  void publish() {
    if (std::rename(temp_.c_str(), path_.c_str()) != 0) fail(path_, std::strerror(errno));
    temp_.clear();
  }

 private:
  std::string path_, temp_;
};

}  // namespace

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  TempFile t(path);
  try {
    t.fill(write);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.rfind("cannot write '", 0) == 0) throw;
    fail(path, what);  // the writer's own error, under the file's name
  }
  t.publish();
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  write_files_atomically({{path, bytes}});
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<TempFile> temps;
  temps.reserve(files.size());
  for (const auto& [path, bytes] : files) {
    temps.emplace_back(path);
    temps.back().fill([&b = bytes](std::ostream& out) { out.write(b.data(), std::streamsize(b.size())); });
  }
  for (TempFile& t : temps) t.publish();
}

}  // namespace dancenet::core
