// The repository stands alone: no file of the source tree may point outside it, to the folder
// beside the checkout that only the original team's machines had (its data, reference and
// design notes now live in data/, tests/fixtures/ and docs/design.md). The tree is read
// directly (no git needed, so an unpacked archive is checked too), leaving out what builds
// and installs put there: build*/, out/, node_modules/ and .git/.
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// The two spellings of the outside folder, assembled so this file does not contain them.
std::vector<std::string> outside_paths() {
  const std::string folder = std::string("sha") + "red";
  return {"../" + folder, "/work/" + folder};
}

bool generated(const fs::path& dir) {
  const std::string name = dir.filename().string();
  return name.rfind("build", 0) == 0 || name == "out" || name == "node_modules" || name == ".git";
}

// "file:line" of every line naming an outside path, in the text files below `root`.
std::vector<std::string> outside_references(const fs::path& root) {
  std::vector<std::string> hits;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    if (it->is_directory() && generated(it->path())) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    std::ifstream in(it->path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find('\0') != std::string::npos) continue;  // binary: no paths to read
    for (const std::string& p : outside_paths())
      for (size_t at = text.find(p); at != std::string::npos; at = text.find(p, at + 1))
        hits.push_back(fs::relative(it->path(), root).string() + ":" +
                       std::to_string(1 + std::count(text.begin(), text.begin() + at, '\n')));
  }
  return hits;
}

TEST(Standalone, NoFileOfTheTreeNamesAPathOutsideTheRepository) {
  const std::vector<std::string> hits = outside_references(DANCENET_SOURCE_DIR);
  std::string list;
  for (const std::string& h : hits) list += "  " + h + "\n";
  EXPECT_TRUE(hits.empty()) << "files point outside the repository:\n" << list;
}

TEST(Standalone, TheScanFindsAnOutsidePathAndSkipsBuildFolders) {
  const dancenet::test::TempDir tmp;
  const fs::path dir(tmp.path());
  fs::create_directories(dir / "src");
  fs::create_directories(dir / "build-asan");
  std::ofstream(dir / "src" / "a.cpp") << "int x;\n// see " << outside_paths()[0] << "/DESIGN.md\n";
  std::ofstream(dir / "build-asan" / "b.txt") << outside_paths()[1] << "\n";
  const std::vector<std::string> hits = outside_references(dir);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0], "src/a.cpp:2");
}

}  // namespace
