// The polygon room (ompl_semantic/polygon): ring helpers, ear clipping and convex partition, on polygons whose
// answers are known by hand. This executable links the room alone (no OMPL, FCL or scene).
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "ompl_semantic/polygon/ConvexPartition.h"
#include "ompl_semantic/polygon/EarClipping.h"
#include "ompl_semantic/polygon/Polygon2D.h"

using namespace ompl_semantic::polygon;

namespace
{
    /** A plus-shaped cross with arms of half-width a reaching b from the centre, counter-clockwise. */
    Ring cross(double a, double b)
    {
        return {{a, -a}, {b, -a}, {b, a}, {a, a}, {a, b}, {-a, b}, {-a, a}, {-b, a}, {-b, -a}, {-a, -a}, {-a, -b}, {a, -b}};
    }

    const Ring kL = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};  ///< area 3, centroid (5/6, 5/6)

    double trianglesArea(const Ring &ring, const std::vector<std::array<int, 3>> &triangles)
    {
        double a = 0.0;
        for (const auto &t : triangles)
            a += 0.5 * turn(ring[t[0]], ring[t[1]], ring[t[2]]);
        return a;
    }
}  // namespace

TEST(Polygon2D, CrossAndTurn)
{
    EXPECT_DOUBLE_EQ(cross2({1, 0}, {0, 1}), 1.0);
    EXPECT_DOUBLE_EQ(cross2({0, 1}, {1, 0}), -1.0);
    EXPECT_DOUBLE_EQ(turn({1, 1}, {2, 1}, {1, 3}), 2.0);  // twice the area of a right triangle of legs 1 and 2
    EXPECT_DOUBLE_EQ(turn({0, 0}, {1, 1}, {2, 2}), 0.0);
}

TEST(Polygon2D, SignedAreaAndCentroid)
{
    EXPECT_DOUBLE_EQ(signedArea(kL), 3.0);
    Ring cw(kL.rbegin(), kL.rend());
    EXPECT_DOUBLE_EQ(signedArea(cw), -3.0);
    for (const Eigen::Vector2d &origin : {Eigen::Vector2d(0, 0), kL[0], Eigen::Vector2d(100, -50)})
        EXPECT_NEAR((areaCentroid(kL, origin) - Eigen::Vector2d(5.0 / 6.0, 5.0 / 6.0)).norm(), 0.0, 1e-12);
    // Zero area: the mean of the vertices.
    EXPECT_NEAR((areaCentroid({{0, 0}, {1, 1}, {2, 2}}, {0, 0}) - Eigen::Vector2d(1, 1)).norm(), 0.0, 1e-15);
}

TEST(Polygon2D, ContainsAndDistances)
{
    EXPECT_TRUE(contains(kL, {0.5, 1.5}));
    EXPECT_TRUE(contains(kL, {1.5, 0.5}));
    EXPECT_FALSE(contains(kL, {1.5, 1.5}));  // the notch
    EXPECT_FALSE(contains(kL, {-0.1, 0.5}));
    EXPECT_DOUBLE_EQ(segmentPointDistance({0, 0}, {2, 0}, {1, 3}), 3.0);
    EXPECT_DOUBLE_EQ(segmentPointDistance({0, 0}, {2, 0}, {5, 4}), 5.0);  // beyond b: to b
    EXPECT_DOUBLE_EQ(segmentPointDistance({1, 1}, {1, 1}, {4, 5}), 5.0);  // a point segment
    EXPECT_DOUBLE_EQ(boundaryDistance(kL, {1.5, 1.5}), 0.5);
    EXPECT_DOUBLE_EQ(boundaryDistance(kL, {0.5, 0.25}), 0.25);
    EXPECT_TRUE(std::isinf(boundaryDistance({}, {0, 0})));
}

TEST(Polygon2D, SimplicityAndConvexity)
{
    EXPECT_TRUE(segmentsMeet({0, 0}, {2, 2}, {0, 2}, {2, 0}, 0.0));   // crossing
    EXPECT_TRUE(segmentsMeet({0, 0}, {2, 0}, {1, 0}, {1, 5}, 0.0));   // touching
    EXPECT_FALSE(segmentsMeet({0, 0}, {2, 0}, {0, 1}, {2, 1}, 0.0));  // parallel
    EXPECT_FALSE(segmentsMeet({0, 0}, {1, 0}, {2, 0}, {3, 0}, 0.0));  // collinear, apart
    EXPECT_EQ(firstCrossing(kL), std::make_pair(-1, -1));
    const Ring bowTie = {{0, 0}, {2, 2}, {2, 0}, {0, 2}};
    EXPECT_EQ(firstCrossing(bowTie), std::make_pair(0, 2));
    const Ring foldBack = {{0, 0}, {2, 0}, {1, 0}, {1, 1}};  // edge 1 runs back over edge 0
    EXPECT_EQ(firstCrossing(foldBack), std::make_pair(0, 1));
    EXPECT_TRUE(strictlyConvex({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
    EXPECT_FALSE(strictlyConvex(kL));
    EXPECT_FALSE(strictlyConvex({{0, 0}, {1, 0}, {2, 0}, {1, 1}}));  // a straight corner
}

TEST(EarClipping, TrianglesCoverTheRingCounterClockwise)
{
    for (const Ring &ring : {kL, cross(1.0, 3.0), Ring{{0, 0}, {1, 0}, {0, 1}}})
    {
        const auto triangles = earClip(ring, 0.0);
        ASSERT_EQ(triangles.size(), ring.size() - 2);
        for (const auto &t : triangles)
            EXPECT_GT(turn(ring[t[0]], ring[t[1]], ring[t[2]]), 0.0);
        EXPECT_NEAR(trianglesArea(ring, triangles), signedArea(ring), 1e-12);
    }
}

TEST(EarClipping, ToleranceDecidesAboutStraightCorners)
{
    // A square whose first vertex lies a hair below its bottom side: exact arithmetic clips that corner first, as
    // a sliver of area 1e-14; with the caps' relative tolerance it is straight, no ear, and no sliver is made.
    const Ring ring = {{1, -1e-14}, {2, 0}, {2, 2}, {0, 2}, {0, 0}};
    const auto exact = earClip(ring, 0.0), tolerant = earClip(ring, 1e-12);
    ASSERT_EQ(exact.size(), 3u);
    ASSERT_EQ(tolerant.size(), 3u);
    EXPECT_EQ(exact[0], (std::array<int, 3>{4, 0, 1}));
    EXPECT_LT(0.5 * turn(ring[4], ring[0], ring[1]), 1e-13);
    for (const auto &t : tolerant)
        EXPECT_GT(0.5 * turn(ring[t[0]], ring[t[1]], ring[t[2]]), 0.5);
    EXPECT_NEAR(trianglesArea(ring, tolerant), signedArea(ring), 1e-12);
}

TEST(EarClipping, NoEarIsNoTriangulation)
{
    EXPECT_TRUE(earClip({{0, 0}, {0, 1}, {1, 1}, {1, 0}}, 0.0).empty());  // clockwise
    EXPECT_TRUE(earClip({{0, 0}, {1, 0}}, 0.0).empty());
}

TEST(ConvexPartition, PiecesAreConvexAndCoverThePolygon)
{
    for (const Ring &ring : {kL, cross(1.0, 3.0), Ring{{0, 0}, {1, 0}, {1, 1}, {0, 1}}})
    {
        const auto pieces = convexPartition(ring);
        double area = 0.0;
        for (const auto &p : pieces)
        {
            area += signedArea(p);
            for (std::size_t k = 0; k < p.size(); ++k)
                EXPECT_GE(turn(p[k], p[(k + 1) % p.size()], p[(k + 2) % p.size()]), -1e-15);
        }
        EXPECT_NEAR(area, signedArea(ring), 1e-12);
    }
    EXPECT_EQ(convexPartition(kL).size(), 2u);
    EXPECT_EQ(convexPartition({{0, 0}, {1, 0}, {1, 1}, {0, 1}}).size(), 1u);
    EXPECT_LE(convexPartition(cross(1.0, 3.0)).size(), 5u * 4u);  // Hertel-Mehlhorn: at most 4 x the optimum (3)
}

TEST(ConvexPartition, RefusesWhatIsNotASimpleCounterClockwisePolygon)
{
    EXPECT_THROW(convexPartition({{0, 0}, {1, 0}}), std::invalid_argument);
    EXPECT_THROW(convexPartition({{0, 0}, {0, 1}, {1, 1}, {1, 0}}), std::invalid_argument);
    try
    {
        convexPartition({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("clockwise or degenerate (signed area -1"), std::string::npos) << e.what();
    }
}
