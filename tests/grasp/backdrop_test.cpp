// The object on a bright backdrop: Otsu's threshold on hand-made histograms, and a constructed
// photograph (dark floor, a white board, a black object and a smaller grey smudge on it, a dark
// patch of floor cut into the board's edge) whose object mask is known exactly.
#include <gtest/gtest.h>

#include "tabletop/grasp/backdrop.hpp"

namespace tabletop::grasp {
namespace {

TEST(Otsu, SplitsTwoSpikesBetweenThem) {
  std::vector<std::size_t> h(256, 0);
  h[40] = 100;
  h[200] = 300;
  // Any t in [40, 199] separates them perfectly: the lowest maximiser.
  EXPECT_EQ(otsu_threshold(h), 40);
  std::vector<std::size_t> flat(256, 0);
  flat[7] = 5;
  EXPECT_EQ(otsu_threshold(flat), 0);  // one level: nothing to split
  EXPECT_THROW(otsu_threshold(std::vector<std::size_t>(10, 1)), std::invalid_argument);
}

void fill(RgbImage& im, int x0, int y0, int x1, int y1, std::uint8_t v) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int k = 0; k < 3; ++k) im.rgb[im.index(x, y) + static_cast<std::size_t>(k)] = v;
}

TEST(ObjectOnBackdrop, FindsTheLargestDarkRegionTheBoardEncloses) {
  RgbImage im;
  im.width = 120, im.height = 90;
  im.rgb.assign(3 * 120 * 90, 60);  // the floor
  fill(im, 10, 10, 110, 85, 235);   // the board
  fill(im, 50, 30, 62, 70, 20);     // the object: 12 x 40
  fill(im, 80, 20, 84, 24, 90);     // a smudge: 4 x 4, smaller
  fill(im, 100, 40, 110, 50, 60);   // floor cut into the board's edge: not enclosed
  const Mask m = object_on_backdrop(im);
  std::size_t n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const bool in = x >= 50 && x < 62 && y >= 30 && y < 70;
      EXPECT_EQ(m.at(x, y), in ? 1 : 0) << x << "," << y;
      n += m.at(x, y);
    }
  EXPECT_EQ(n, 12u * 40u);
  // A board without anything on it: no object.
  fill(im, 10, 10, 110, 85, 235);
  std::size_t none = 0;
  for (auto v : object_on_backdrop(im).data) none += v;
  EXPECT_EQ(none, 0u);
}

}  // namespace
}  // namespace tabletop::grasp
