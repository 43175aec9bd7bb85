// A fresh temporary folder for one test, removed with everything in it when the object goes
// out of scope. Its name, dancenet_<Suite>_<Test>_<pid>_<n> under the system's temporary
// folder, says which test left it behind after a crash, and the pid keeps test programs
// run side by side (ctest -j) apart.
#pragma once

#include "common/files.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <filesystem>
#include <string>
#include <system_error>

namespace dancenet::test {

class TempDir {
 public:
  // Creates the folder, empty (a leftover of the same name is removed first).
  TempDir() : dir_(std::filesystem::temp_directory_path() / unique_name()) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~TempDir() {
    std::error_code ignored;  // a destructor must not throw; a leftover is named for its test
    std::filesystem::remove_all(dir_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // The folder's path, as the command lines and the libraries' path arguments take it.
  std::string path() const { return dir_.string(); }
  // The path of `name` inside the folder (nothing is created).
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  // Writes the file `name` in the folder with exactly `bytes`; returns its path.
  std::string write(const std::string& name, const std::string& bytes) const { return write_bytes(file(name), bytes); }

 private:
  // The running test's suite and name (letters, digits and '_' only, since parameterised
  // tests have '/' in theirs), then the pid and a count of the folders made so far.
  static std::string unique_name() {
    static std::atomic<int> made{0};
    std::string test = "outside_a_test";
    if (const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info())
      test = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : test)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return "dancenet_" + test + "_" + std::to_string(::getpid()) + "_" + std::to_string(made++);
  }

  std::filesystem::path dir_;
};

}  // namespace dancenet::test
