// The repository stands alone: no tracked file may point outside it, to the folder beside
// the checkout that only the original team's machines had (its data, reference and design
// notes now live in data/, tests/fixtures/ and docs/design.md). A clone runs this test;
// a source tree that is not a git checkout (an unpacked archive) skips it.
#include "common/command.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using dancenet::test::CommandResult;
using dancenet::test::run_command;

TEST(Standalone, NoTrackedFileNamesAPathOutsideTheRepository) {
  const std::string git = "git -C '" DANCENET_SOURCE_DIR "' ";
  const CommandResult checkout = run_command(git + "rev-parse --is-inside-work-tree");
  if (checkout.status != 0)
    GTEST_SKIP() << DANCENET_SOURCE_DIR " is not a git checkout git can read, so there are no tracked files to "
                    "check (git said: " << checkout.err << ")";
  // Fixed strings; this file is the one that has to name them.
  const CommandResult hits = run_command(git + "grep -n -I -F -e ../shared -e /work/shared -- . ':!tests/e2e/standalone_test.cpp'");
  // git grep: 0 = found, 1 = nothing found, anything else = it could not search.
  ASSERT_TRUE(hits.status == 0 || hits.status == 1) << hits;
  EXPECT_EQ(hits.status, 1) << "tracked files point outside the repository:\n" << hits.out;
}

}  // namespace
