// The fit of non-convex sections over roll and translation (issue 23, SectionOffset.cpp), against a brute-force
// scan: a U peg in a U hole whose outline is the peg's offset by the gap has that gap once the search moves it off
// the centroids' axis (their area centroids differ), and no translation of a fine grid does better.
#include <cmath>

#include <gtest/gtest.h>

#include "ompl_semantic/environment/Section2D.h"

using namespace ompl_semantic;

namespace
{
    /** A U, w wide and h tall, with a slot s wide and d deep from its top, offset outward by g (g = 0: the peg). */
    Section2D uOutline(double w, double h, double s, double d, double g)
    {
        const double x0 = -w / 2 - g, x1 = w / 2 + g, y0 = -h / 2 - g, y1 = h / 2 + g;
        const double sx0 = -s / 2 + g, sx1 = s / 2 - g, sy = h / 2 - d + g;
        return Section2D::polygon({{x0, y0}, {x1, y0}, {x1, y1}, {sx1, y1}, {sx1, sy}, {sx0, sy}, {sx0, y1}, {x0, y1}});
    }

    double bestOnAGrid(const Section2D &peg, const Section2D &hole, double roll, double half, double step)
    {
        double best = -1e9;
        const Section2D turned = peg.rotated(roll);
        for (double x = -half; x <= half + 1e-12; x += step)
            for (double y = -half; y <= half + 1e-12; y += step)
            {
                Section2D in = turned;
                for (auto &v : in.vertices)
                    v += Eigen::Vector2d(x, y);
                best = std::max(best, sectionGap(in, hole));
            }
        return best;
    }
}  // namespace

TEST(SectionOffset, AUPegFitsItsOffsetHoleByTheWholeGapOffTheCentroidsAxis)
{
    const double gap = 0.4e-3;
    const Section2D peg = uOutline(20e-3, 20e-3, 7e-3, 12e-3, 0.0), hole = uOutline(20e-3, 20e-3, 7e-3, 12e-3, gap);
    double centredRoll = 0.0;
    const double centred = sectionClearance(peg, hole, &centredRoll);
    double roll = 0.0;
    Eigen::Vector2d offset;
    const double fit = sectionFitWithOffset(peg, hole, &roll, &offset);
    EXPECT_LT(centred, gap - 1e-5) << "the centroids differ, so the centred fit has less room";
    EXPECT_NEAR(fit, gap, 1e-7);
    EXPECT_GT(offset.norm(), 1e-5);
    // The polygons are centred on their area centroids by Section2D::polygon: the offset is the centroid shift.
    EXPECT_NEAR(sectionGap([&] {
                    Section2D in = peg.rotated(roll);
                    for (auto &v : in.vertices)
                        v += offset;
                    return in;
                }(),
                           hole),
                fit, 1e-12);
    // A 5 um grid of translations (and rolls a tenth of a degree either way) finds nothing better.
    for (double dr : {-1.7e-3, 0.0, 1.7e-3})
        EXPECT_LE(bestOnAGrid(peg, hole, roll + dr, 0.5e-3, 5e-6), fit + 1e-9);
}

TEST(SectionOffset, ATighterUFitsByItsWholeGapAndConvexPairsStayCentred)
{
    // A smaller U in a hole 0.1 mm larger all round: the search finds the whole 0.1 mm, and no grid point beats it.
    const Section2D peg = uOutline(10e-3, 10e-3, 4e-3, 6e-3, 0.0);
    const Section2D hole = uOutline(10e-3, 10e-3, 4e-3, 6e-3, 0.1e-3);
    double roll = 0.0;
    Eigen::Vector2d offset;
    const double fit = sectionFitWithOffset(peg, hole, &roll, &offset);
    EXPECT_NEAR(fit, 0.1e-3, 1e-7);
    EXPECT_GE(fit + 1e-9, bestOnAGrid(peg, hole, roll, 0.3e-3, 5e-6));
    // Convex sections: the centred fit of sectionClearance, no offset.
    double r2 = 0.0;
    const double convex = sectionFitWithOffset(Section2D::rectangle(0.03, 0.02), Section2D::rectangle(0.0308, 0.0208), &r2, &offset);
    EXPECT_NEAR(convex, 0.0004, 1e-8);
    EXPECT_EQ(offset, Eigen::Vector2d::Zero());
}
