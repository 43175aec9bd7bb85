// The one atomic writer: complete files or none, the old file kept on failure, no
// temporaries left behind, one-line errors naming the path.
#include "dancenet/core/atomic_file.hpp"

#include "common/files.hpp"
#include "common/one_line.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iterator>

namespace dancenet::core {
namespace {

namespace fs = std::filesystem;

using test::error_message;
using test::read_bytes;

TEST(AtomicFile, WritesReplacesAndKeepsTheOldFileWhenTheWriterFails) {
  const test::TempDir dir;
  const fs::path d = dir.path(), f = d / "a.bin";
  write_file_atomically(f.string(), std::string("first"));
  EXPECT_EQ(read_bytes(f), "first");
  EXPECT_EQ(fs::status(f).permissions() & fs::perms::others_read, fs::perms::others_read);
  write_file_atomically(f.string(), [](std::ostream& out) { out << "second"; });
  EXPECT_EQ(read_bytes(f), "second");
  const std::string err = error_message([&] {
    write_file_atomically(f.string(), [](std::ostream& out) {
      out << "half";
      throw std::runtime_error("encoder gave up");
    });
  });
  EXPECT_EQ(err, "cannot write '" + f.string() + "': encoder gave up");
  EXPECT_EQ(read_bytes(f), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1) << "a temporary was left";
  EXPECT_NE(error_message([&] { write_file_atomically((d / "no/such/x").string(), std::string("x")); }).find("does not exist"),
            std::string::npos);
  EXPECT_NE(error_message([&] { write_file_atomically(d.string(), std::string("x")); }).find("folder"), std::string::npos);
}

TEST(AtomicFile, SeveralFilesChangeTogetherOrNotAtAll) {
  const test::TempDir dir;
  const fs::path d = dir.path();
  write_files_atomically({{(d / "a").string(), "a1"}, {(d / "b").string(), "b1"}});
  EXPECT_EQ(read_bytes(d / "a") + read_bytes(d / "b"), "a1b1");
  // The second target cannot be written: the first keeps its old content.
  EXPECT_NE(error_message([&] { write_files_atomically({{(d / "a").string(), "a2"}, {(d / "x/b").string(), "b2"}}); }), "");
  EXPECT_EQ(read_bytes(d / "a"), "a1");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 2) << "a temporary was left";
}

}  // namespace
}  // namespace dancenet::core
