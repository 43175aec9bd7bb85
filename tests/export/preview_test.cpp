// Previews: the PNG codec round-trips, and a rendered rest pose reads as a person facing
// the camera (head on top, the character's left — red — on the image's right).
#include "dancenet/export/preview.hpp"

#include "export/export_test_util.hpp"

#include "common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace dancenet::exporter {
namespace {

using namespace testing;

TEST(Png, RoundTripsAndDetectsDamage) {
  Image img;
  img.width = 7;
  img.height = 5;
  for (int i = 0; i < 7 * 5 * 3; ++i) img.rgb.push_back(static_cast<std::uint8_t>(i * 37));
  const std::string png = encode_png(img);
  const Image back = decode_png(png);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgb, img.rgb);
  std::string damaged = png;
  damaged[40] ^= 0x10;
  EXPECT_THROW(decode_png(damaged), std::runtime_error);
  EXPECT_THROW(decode_png(png.substr(0, 30)), std::runtime_error);
  EXPECT_THROW(encode_png(Image{}), std::runtime_error);
}

// Centroid column of the pixels that are clearly red (left) or blue (right), and the top
// row of any body pixel, from a rendered image.
struct Layout {
  double red_x = 0, blue_x = 0;
  int red = 0, blue = 0, top_body_row = -1, top_grey_row = -1;
};

Layout layout(const Image& img) {
  Layout l;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = &img.rgb[(size_t(y) * img.width + x) * 3];
      const int r = p[0], g = p[1], b = p[2];
      const bool red = r > g + 40 && r > b + 40, blue = b > r + 40 && b > g + 20;
      if (red) { l.red_x += x; ++l.red; }
      if (blue) { l.blue_x += x; ++l.blue; }
      if ((red || blue) && l.top_body_row < 0) l.top_body_row = y;
    }
  l.red_x /= std::max(1, l.red);
  l.blue_x /= std::max(1, l.blue);
  return l;
}

TEST(Preview, RestPoseFacesTheCameraWithLeftOnTheImageRight) {
  auto m = smooth_motion(1, 30, 1, 0.0f);  // amplitude 0: the rest (T) pose
  PreviewOptions o;
  o.yaw_degrees = 0;
  o.poses = 1;
  o.tile_width = 200;
  o.tile_height = 260;
  const Image img = render_preview(m, o);
  ASSERT_EQ(img.width, 200);
  ASSERT_EQ(img.height, 260);
  const Layout l = layout(img);
  ASSERT_GT(l.red, 500);
  ASSERT_GT(l.blue, 500);
  EXPECT_GT(l.red_x, img.width * 0.6) << "the character's left should appear on the image's right";
  EXPECT_LT(l.blue_x, img.width * 0.4);
  EXPECT_NEAR(l.red, l.blue, 0.1 * l.red) << "left and right should look alike in the rest pose";
  // Up is up: the head (grey, centre) sits above every coloured limb pixel.
  int head_top = -1;
  for (int y = 0; y < img.height && head_top < 0; ++y)
    for (int x = 1; x < img.width; ++x) {
      const std::uint8_t* p = &img.rgb[(size_t(y) * img.width + x) * 3];
      if (std::abs(p[0] - p[1]) < 12 && std::abs(p[1] - p[2]) < 12 && p[0] < 170 && p[0] > 40) {
        head_top = y;
        break;
      }
    }
  ASSERT_GE(head_top, 0);
  EXPECT_LT(head_top, l.top_body_row - 20);
  EXPECT_LT(head_top, img.height / 4);
}

TEST(Preview, ContactSheetTilesThePosesAndWritesAPng) {
  const auto m = smooth_motion(90, 30, 2);
  PreviewOptions o;
  o.poses = 6;
  o.columns = 3;
  o.tile_width = 120;
  o.tile_height = 160;
  const test::TempDir tmp;
  const std::string path = tmp.file("sheet.png");
  write_preview_png(path, m, o);
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  const Image img = decode_png(bytes.str());
  EXPECT_EQ(img.width, 360);
  EXPECT_EQ(img.height, 320);
  // Different frames give different tiles.
  auto tile = [&](int i) {
    std::vector<std::uint8_t> t;
    for (int y = 0; y < 160; ++y) {
      const auto* row = &img.rgb[(size_t((i / 3) * 160 + y) * img.width + (i % 3) * 120) * 3];
      t.insert(t.end(), row, row + 120 * 3);
    }
    return t;
  };
  EXPECT_NE(tile(0), tile(5));
}

TEST(Preview, BadRequestsAreRejected) {
  const auto m = smooth_motion(10, 30, 3);
  PreviewOptions o;
  o.frames = {3, 10};
  EXPECT_THROW(render_preview(m, o), std::runtime_error);
  o.frames.clear();
  o.tile_width = 2;
  EXPECT_THROW(render_preview(m, o), std::runtime_error);
  auto empty = m;
  empty.root_positions.clear();
  empty.local_rotations.clear();
  EXPECT_THROW(render_preview(empty, {}), std::runtime_error);
}

}  // namespace
}  // namespace dancenet::exporter
