// The one atomic writer: complete files or none, the old file kept on failure, no
// temporaries left behind, one-line errors naming the path.
#include "dancenet/core/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace dancenet::core {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

fs::path fresh_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() / ("dancenet_atomic_" + std::string(name) + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicFile, WritesReplacesAndKeepsTheOldFileWhenTheWriterFails) {
  const fs::path d = fresh_dir("single"), f = d / "a.bin";
  write_file_atomically(f.string(), std::string("first"));
  EXPECT_EQ(slurp(f), "first");
  EXPECT_EQ(fs::status(f).permissions() & fs::perms::others_read, fs::perms::others_read);
  write_file_atomically(f.string(), [](std::ostream& out) { out << "second"; });
  EXPECT_EQ(slurp(f), "second");
  const std::string err = error_of([&] {
    write_file_atomically(f.string(), [](std::ostream& out) {
      out << "half";
      throw std::runtime_error("encoder gave up");
    });
  });
  EXPECT_EQ(err, "cannot write '" + f.string() + "': encoder gave up");
  EXPECT_EQ(slurp(f), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1) << "a temporary was left";
  EXPECT_NE(error_of([&] { write_file_atomically((d / "no/such/x").string(), std::string("x")); }).find("does not exist"),
            std::string::npos);
  EXPECT_NE(error_of([&] { write_file_atomically(d.string(), std::string("x")); }).find("folder"), std::string::npos);
}

TEST(AtomicFile, SeveralFilesChangeTogetherOrNotAtAll) {
  const fs::path d = fresh_dir("many");
  write_files_atomically({{(d / "a").string(), "a1"}, {(d / "b").string(), "b1"}});
  EXPECT_EQ(slurp(d / "a") + slurp(d / "b"), "a1b1");
  // The second target cannot be written: the first keeps its old content.
  EXPECT_NE(error_of([&] { write_files_atomically({{(d / "a").string(), "a2"}, {(d / "x/b").string(), "b2"}}); }), "");
  EXPECT_EQ(slurp(d / "a"), "a1");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 2) << "a temporary was left";
}

}  // namespace
}  // namespace dancenet::core
