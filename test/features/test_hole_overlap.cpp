// Two holes of one part whose free prisms intersect would make one region of free space two places: the overlap
// test behind the scene loader's error (corpus case mesh/bad_hole_declared_twice_overlap).
#include <cmath>

#include <gtest/gtest.h>

#include "ompl_semantic/features/HoleOverlap.h"

using ompl_semantic::features::firstOverlap;
using ompl_semantic::features::HolePrism;

namespace
{
    /** A vertical prism of a regular n-gon of circumradius r centred at (x, y), from z0 to z1, rotated by a about z. */
    HolePrism prism(double x, double y, double r, double z0, double z1, int n = 6, double a = 0.0)
    {
        HolePrism p;
        for (double z : {z0, z1})
            for (int i = 0; i < n; ++i)
            {
                const double t = a + 2.0 * M_PI * i / n;
                p.vertices.emplace_back(x + r * std::cos(t), y + r * std::sin(t), z);
            }
        return p;
    }
}  // namespace

TEST(HoleOverlap, IntersectingPrismsAreFoundInOrder)
{
    const auto pair = firstOverlap({prism(0, 0, 0.004, -0.01, 0), prism(0.02, 0, 0.004, -0.01, 0),
                                    prism(0.021, 0.001, 0.002, -0.01, 0)});
    ASSERT_TRUE(pair);
    EXPECT_EQ(pair->first, 1u);
    EXPECT_EQ(pair->second, 2u);
}

TEST(HoleOverlap, NeighboursSeparatedByAThinWallAndStackedPrismsDoNotCount)
{
    // Squares 10 mm wide, 0.2 mm of wall between them: their circumscribed circles overlap, the squares do not.
    const double r = 0.005 * std::sqrt(2.0);
    EXPECT_FALSE(firstOverlap({prism(0, 0, r, -0.01, 0, 4, M_PI / 4), prism(0.0102, 0, r, -0.01, 0, 4, M_PI / 4)}));
    // A blind hole under another one's floor, touching it face to face (a counterbore's two steps).
    EXPECT_FALSE(firstOverlap({prism(0, 0, 0.004, -0.01, 0), prism(0, 0, 0.002, -0.02, -0.01)}));
    // A cross bore: a horizontal prism through a vertical one.
    HolePrism cross;
    for (double x : {-0.02, 0.02})
        for (int i = 0; i < 8; ++i)
        {
            const double t = 2.0 * M_PI * i / 8;
            cross.vertices.emplace_back(x, 0.002 * std::cos(t), -0.005 + 0.002 * std::sin(t));
        }
    EXPECT_TRUE(firstOverlap({prism(0, 0, 0.004, -0.01, 0), cross}));
    EXPECT_FALSE(firstOverlap({}));
}
