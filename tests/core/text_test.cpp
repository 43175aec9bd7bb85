// The shared string helpers: how every reader and writer recognises a file's format.
#include "dancenet/core/text.hpp"

#include <gtest/gtest.h>

namespace dancenet::core {
namespace {

TEST(Text, ToLowerChangesAsciiLettersOnly) {
  EXPECT_EQ(to_lower("Bip01 L Thigh_1"), "bip01 l thigh_1");
  EXPECT_EQ(to_lower("Tänzer"), "tänzer");  // UTF-8 bytes pass through
  EXPECT_EQ(to_lower(""), "");
}

TEST(Text, LowerExtensionOfTheFileNameOnly) {
  EXPECT_EQ(lower_extension("out/Dance.GLB"), ".glb");
  EXPECT_EQ(lower_extension("Song.Mp3"), ".mp3");
  EXPECT_EQ(lower_extension("a.tar.GZ"), ".gz");
  EXPECT_EQ(lower_extension("takes.v2/dance"), "");  // a dot in a folder is not an extension
  EXPECT_EQ(lower_extension("mocap/.bvh"), "");      // nor is a leading dot
  EXPECT_EQ(lower_extension("noext"), "");
}

}  // namespace
}  // namespace dancenet::core
