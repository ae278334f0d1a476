#include "tabletop/maps/footprint.hpp"

#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "tabletop/core/error.hpp"

namespace tabletop::maps {
namespace {

TEST(ConvexHull2d, SquareWithInteriorAndCollinearPointsKeepsTheFourCornersCounterClockwise) {
  std::vector<Eigen::Vector2d> p{{1, 1}, {0, 0}, {2, 0}, {2, 2},     {0, 2}, {1, 0},
                                 {0, 1}, {2, 1}, {1, 2}, {0.5, 1.5}, {0, 0}};
  const auto h = convex_hull_2d(p);
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h[0], Eigen::Vector2d(0, 0));
  EXPECT_EQ(h[1], Eigen::Vector2d(2, 0));
  EXPECT_EQ(h[2], Eigen::Vector2d(2, 2));
  EXPECT_EQ(h[3], Eigen::Vector2d(0, 2));
}

TEST(ConvexHull2d, FewerThanThreeDistinctPointsAreReturnedAsThey) {
  EXPECT_EQ(convex_hull_2d({{1, 1}, {1, 1}}).size(), 1u);
  EXPECT_EQ(convex_hull_2d({{1, 1}, {0, 3}}).size(), 2u);
  EXPECT_TRUE(convex_hull_2d({}).empty());
}

TEST(InConvexPolygon, InsideOnTheEdgeAndOutside) {
  const std::vector<Eigen::Vector2d> tri{{0, 0}, {4, 0}, {0, 4}};
  EXPECT_TRUE(in_convex_polygon(tri, {1, 1}));
  EXPECT_TRUE(in_convex_polygon(tri, {2, 2}));  // on the hypotenuse
  EXPECT_TRUE(in_convex_polygon(tri, {0, 0}));
  EXPECT_FALSE(in_convex_polygon(tri, {2.01, 2}));
  EXPECT_FALSE(in_convex_polygon(tri, {-0.01, 1}));
  EXPECT_FALSE(in_convex_polygon({{0, 0}, {1, 1}}, {0.5, 0.5}));  // not a polygon
}

CloudGrid grid_10x8() {
  CloudGrid g;
  g.cols = 10, g.rows = 8, g.cell_size_m = 0.01;  // table frame = sensor frame
  return g;
}

std::set<std::pair<int, int>> cells_of(const CloudGrid& g, const std::vector<std::uint8_t>& occ) {
  std::set<std::pair<int, int>> s;
  for (int v = 0; v < g.rows; ++v)
    for (int w = 0; w < g.cols; ++w)
      if (occ[static_cast<std::size_t>(g.index(w, v))]) s.insert({w, v});
  return s;
}

TEST(ObjectFootprints, ARectangleFillsTheCellsWhoseCentresItHoldsPlusTheCellsOfItsPoints) {
  const CloudGrid g = grid_10x8();
  // Object 3: the corners of [2.2, 5.8] x [3.2, 4.8] cells, 5 cm up: the centres (w + 0.5,
  // v + 0.5) inside are w = 2..5, v = 3..4. (Points sit away from cell edges: they are floats.)
  std::vector<Eigen::Vector3f> pts{{0.022f, 0.032f, 0.05f},
                                   {0.058f, 0.032f, 0.05f},
                                   {0.058f, 0.048f, 0.05f},
                                   {0.022f, 0.048f, 0.05f}};
  std::vector<int> obj{3, 3, 3, 3};
  // Object 6: a small triangle in cell (8, 0) that misses its centre: the cell of its points.
  for (const auto& p :
       {Eigen::Vector3f(0.081f, 0.001f, 0.02f), Eigen::Vector3f(0.086f, 0.001f, 0.02f),
        Eigen::Vector3f(0.081f, 0.006f, 0.02f)})
    pts.push_back(p), obj.push_back(6);
  // Not objects: the table (-1), a point above max height, a non-finite one.
  pts.push_back({0.085f, 0.015f, 0.0f}), obj.push_back(-1);
  pts.push_back({0.085f, 0.065f, 0.5f}), obj.push_back(4);
  pts.push_back({NAN, 0.015f, 0.05f}), obj.push_back(4);
  // Object 5: one point, its cell only.
  pts.push_back({0.005f, 0.075f, 0.02f}), obj.push_back(5);
  std::set<std::pair<int, int>> expected{{8, 0}, {0, 7}};
  for (int w = 2; w <= 5; ++w)
    for (int v = 3; v <= 4; ++v) expected.insert({w, v});
  EXPECT_EQ(cells_of(g, object_footprints(g, pts, obj, 0.4)), expected);
}

TEST(ObjectFootprints, AHullReachingBeyondTheGridFillsOnlyCellsInside) {
  const CloudGrid g = grid_10x8();
  const std::vector<Eigen::Vector3f> pts{
      {-0.05f, -0.05f, 0.1f}, {0.2f, -0.05f, 0.1f}, {0.2f, 0.2f, 0.1f}, {-0.05f, 0.2f, 0.1f}};
  EXPECT_EQ(cells_of(g, object_footprints(g, pts, {0, 0, 0, 0}, 0.4)).size(), 80u);
}

TEST(ObjectFootprints, ObjectIdsMustMatchThePoints) {
  EXPECT_THROW(object_footprints(grid_10x8(), {{0, 0, 0}}, {}, 0.4), DataError);
}

}  // namespace
}  // namespace tabletop::maps
