// The repository stands alone: no tracked file may point outside it, to the folder beside
// the checkout that only the original team's machines had (its data, reference and design
// notes now live in data/, tests/fixtures/ and docs/design.md). A clone runs this test;
// a source tree that is not a git checkout (an unpacked archive) skips it.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace {

struct Shell {
  int status;
  std::string out;
};

Shell shell(const std::string& cmd) {
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(Standalone, NoTrackedFileNamesAPathOutsideTheRepository) {
  const std::string git = "git -C '" DANCENET_SOURCE_DIR "' ";
  const Shell checkout = shell(git + "rev-parse --is-inside-work-tree");
  if (checkout.status != 0)
    GTEST_SKIP() << DANCENET_SOURCE_DIR " is not a git checkout git can read, so there are no tracked files to "
                    "check (git said: " << checkout.out << ")";
  // Fixed strings; this file is the one that has to name them.
  const Shell hits = shell(git + "grep -n -I -F -e ../shared -e /work/shared -- . ':!tests/e2e/standalone_test.cpp'");
  // git grep: 0 = found, 1 = nothing found, anything else = it could not search.
  ASSERT_TRUE(hits.status == 0 || hits.status == 1) << hits.out;
  EXPECT_EQ(hits.status, 1) << "tracked files point outside the repository:\n" << hits.out;
}

}  // namespace
