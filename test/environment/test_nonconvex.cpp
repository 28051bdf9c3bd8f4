// Non-convex sections (issue 11): Section2D's distance, containment, width and symmetry on a cross, a U and a
// key, checked against Boost.Geometry; the fit of one section in another over the roll; prisms of such sections.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <gtest/gtest.h>

#include "ompl_semantic/environment/Mesh.h"
#include "ompl_semantic/environment/Scene.h"
#include "ompl_semantic/validators/ConvexPieces.h"

using namespace ompl_semantic;
namespace bg = boost::geometry;

namespace
{
    using BgPoint = bg::model::d2::point_xy<double>;
    using BgPolygon = bg::model::polygon<BgPoint, false, false>;  // counter-clockwise, open

    /** A plus-shaped cross: arms of width 2 hw, reaching hs from the centre. */
    std::vector<Eigen::Vector2d> crossOutline(double hw, double hs)
    {
        return {{hw, -hw}, {hs, -hw}, {hs, hw}, {hw, hw}, {hw, hs}, {-hw, hs}, {-hw, hw}, {-hs, hw},
                {-hs, -hw}, {-hw, -hw}, {-hw, -hs}, {hw, -hs}};
    }

    /** A square of side 2 h with a slot of half-width g open at +y, down to y = b. */
    std::vector<Eigen::Vector2d> uOutline(double h, double g, double b)
    {
        return {{-h, -h}, {h, -h}, {h, h}, {g, h}, {g, b}, {-g, b}, {-g, h}, {-h, h}};
    }

    /** A circle of radius r (n arc segments) with a tab of half-width g down to y = -end. */
    std::vector<Eigen::Vector2d> keyOutline(double r, double g, double end, int n = 31)
    {
        const double y = -std::sqrt(r * r - g * g);
        const double a0 = std::atan2(y, g), a1 = std::atan2(y, -g) + 2.0 * M_PI;
        std::vector<Eigen::Vector2d> v{{g, -end}, {g, y}};
        for (int i = 1; i < n; ++i)
        {
            const double a = a0 + (a1 - a0) * i / n;
            v.emplace_back(r * std::cos(a), r * std::sin(a));
        }
        v.emplace_back(-g, y);
        v.emplace_back(-g, -end);
        return v;
    }

    BgPolygon toBoost(const Section2D &s)
    {
        BgPolygon p;
        for (const auto &v : s.vertices)
            bg::append(p.outer(), BgPoint(v.x(), v.y()));
        return p;
    }

    double wrapDiff(double a, double b, double period)
    {
        double d = std::fmod(std::abs(a - b), period);
        return std::min(d, period - d);
    }
}  // namespace

TEST(NonConvexSections, SignedDistanceAndContainmentOnACross)
{
    const Section2D cross = Section2D::polygon(crossOutline(0.003, 0.009));
    EXPECT_FALSE(cross.convex);
    // The centre is nearest to the four inner corners; an arm's middle to its sides and its end; the notch
    // between two arms lies outside, 3 mm from both arms.
    EXPECT_NEAR(cross.signedDistance({0, 0}), 0.003 * std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(cross.signedDistance({0.006, 0.0}), 0.003, 1e-12);
    EXPECT_NEAR(cross.signedDistance({0.006, 0.006}), -0.003, 1e-12);
    EXPECT_NEAR(cross.signedDistance({0.0, 0.0105}), -0.0015, 1e-12);
    EXPECT_TRUE(cross.contains({0.0085, 0.0}));
    EXPECT_FALSE(cross.contains({0.0085, 0.0085}));
    // A convex test (every edge's inner side) would have called the notch's centre inside at distance 0 or
    // less than it is: the magnitude must be the distance to the nearest arm.
    EXPECT_NEAR(cross.signedDistance({0.004, 0.004}), -0.001, 1e-12);
    EXPECT_NEAR(cross.area(), 5 * 0.006 * 0.006, 1e-15);
    EXPECT_NEAR(cross.circumradius(), std::hypot(0.009, 0.003), 1e-15);
}

TEST(NonConvexSections, SignedDistanceAgreesWithBoostGeometry)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.012, 0.012);
    for (const Section2D &s : {Section2D::polygon(crossOutline(0.003, 0.009)), Section2D::polygon(uOutline(0.007, 0.002, 0.001)),
                               Section2D::polygon(keyOutline(0.005, 0.002, 0.011))})
    {
        const BgPolygon p = toBoost(s);
        ASSERT_TRUE(bg::is_valid(p));
        EXPECT_NEAR(s.area(), bg::area(p), 1e-15);
        for (int i = 0; i < 2000; ++i)
        {
            const Eigen::Vector2d q(u(rng), u(rng));
            const BgPoint bq(q.x(), q.y());
            const double d = s.signedDistance(q);
            const bool inside = bg::within(bq, p);
            EXPECT_EQ(d > 0.0, inside) << q.transpose();
            bg::model::linestring<BgPoint> ring(p.outer().begin(), p.outer().end());
            ring.push_back(p.outer().front());
            EXPECT_NEAR(std::abs(d), bg::distance(bq, ring), 1e-12) << q.transpose();
        }
    }
}

TEST(NonConvexSections, UAndKeyContainment)
{
    const Section2D u = Section2D::polygon(uOutline(0.007, 0.002, 0.001));
    const Section2D key = Section2D::polygon(keyOutline(0.005, 0.002, 0.011));
    // Both are centred on their centroid: shift the test points by it.
    const Eigen::Vector2d cu = uOutline(0.007, 0.002, 0.001)[0] - u.vertices[0];
    EXPECT_FALSE(u.contains(Eigen::Vector2d(0.0, 0.004) - cu));  // in the slot
    EXPECT_TRUE(u.contains(Eigen::Vector2d(0.0045, 0.004) - cu));  // in an arm
    EXPECT_TRUE(u.contains(Eigen::Vector2d(0.0, -0.002) - cu));   // in the base
    const Eigen::Vector2d ck = keyOutline(0.005, 0.002, 0.011)[0] - key.vertices[0];
    EXPECT_TRUE(key.contains(Eigen::Vector2d(0.0, -0.009) - ck));   // in the tab
    EXPECT_FALSE(key.contains(Eigen::Vector2d(0.003, -0.009) - ck));  // beside the tab
    EXPECT_TRUE(key.contains(Eigen::Vector2d(0.003, 0.0) - ck));    // in the circle
}

TEST(NonConvexSections, SymmetryOrdersAreMeasuredFromTheOutline)
{
    EXPECT_EQ(Section2D::polygon(crossOutline(0.003, 0.009)).symmetryOrder(), 4);
    EXPECT_EQ(Section2D::polygon(uOutline(0.007, 0.002, 0.001)).symmetryOrder(), 1);
    EXPECT_EQ(Section2D::polygon(keyOutline(0.005, 0.002, 0.011)).symmetryOrder(), 1);
    EXPECT_EQ(Section2D::polygon({{0.01, 0.01}, {-0.01, 0.01}, {-0.01, -0.01}, {0.01, -0.01}}).symmetryOrder(), 4);
    EXPECT_EQ(Section2D::polygon({{0.02, 0.01}, {-0.02, 0.01}, {-0.02, -0.01}, {0.02, -0.01}}).symmetryOrder(), 2);
    EXPECT_EQ(Section2D::polygon(Section2D::regular(6, 0.01, 0.3).vertices).symmetryOrder(), 6);
    // A cross with one arm longer has none.
    auto lopsided = crossOutline(0.003, 0.009);
    lopsided[1].x() = lopsided[2].x() = 0.010;
    EXPECT_EQ(Section2D::polygon(lopsided).symmetryOrder(), 1);
    // A three-armed star (order 3) given by its vertices, turned off the axes.
    std::vector<Eigen::Vector2d> star;
    for (int k = 0; k < 3; ++k)
        for (const auto &p : {Eigen::Vector2d(0.01, -0.002), Eigen::Vector2d(0.01, 0.002), Eigen::Vector2d(0.002, 0.003)})
            star.push_back(Eigen::Rotation2Dd(0.4 + 2.0 * M_PI * k / 3) * p);
    EXPECT_EQ(Section2D::polygon(star).symmetryOrder(), 3);
}

TEST(NonConvexSections, MinWidthIsTheThinnestPart)
{
    // A cross: the width of its arms, not its span.
    EXPECT_NEAR(Section2D::polygon(crossOutline(0.003, 0.009)).minWidth(), 0.006, 1e-12);
    // A U of side 14 mm with a 4 mm slot 6 mm deep: its arms are 5 mm thick, its base 8 mm.
    EXPECT_NEAR(Section2D::polygon(uOutline(0.007, 0.002, 0.001)).minWidth(), 0.005, 1e-12);
    // Convex sections keep the caliper width.
    EXPECT_NEAR(Section2D::rectangle(0.02, 0.01).minWidth(), 0.01, 1e-12);
}

TEST(NonConvexSections, SelfIntersectingOrZeroAreaPolygonsAreRefused)
{
    try
    {
        Section2D::polygon({{0, 0}, {0.02, 0.02}, {0.02, 0}, {0, 0.02}});
        FAIL() << "a bow tie was accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("not simple"), std::string::npos) << e.what();
    }
    EXPECT_THROW(Section2D::polygon({{0, 0}, {0.01, 0}, {0.02, 0}}), std::invalid_argument);
    // An arm folding back on itself (a spike) touches its neighbour edge.
    EXPECT_THROW(Section2D::polygon({{0, 0}, {0.02, 0}, {0.02, 0.02}, {0.01, 0.02}, {0.03, 0.02}, {0, 0.02}}),
                 std::invalid_argument);
    // Two loops touching at one vertex (a figure eight through a repeated vertex).
    EXPECT_THROW(Section2D::polygon({{0, 0}, {0.01, 0}, {0.01, 0.01}, {0.02, 0.01}, {0.02, 0.02}, {0.01, 0.02}, {0.01, 0.01}, {0, 0.01}}),
                 std::invalid_argument);
    // Clockwise input is stored counter-clockwise.
    auto cw = crossOutline(0.003, 0.009);
    std::reverse(cw.begin(), cw.end());
    EXPECT_GT(Section2D::polygon(cw).area(), 0.0);
}

TEST(NonConvexSections, CrossInALargerCrossFitsAtTheRightRoll)
{
    const double gap = 0.0002;
    const Section2D peg = Section2D::polygon(crossOutline(0.003, 0.009));
    const Section2D hole = Section2D::polygon(crossOutline(0.003 + gap, 0.009 + gap));
    double roll = -1.0;
    EXPECT_NEAR(sectionClearance(peg, hole, &roll), gap, 1e-7);
    EXPECT_LT(wrapDiff(roll, 0.0, M_PI / 2), 1e-6);
    // The hole turned by 0.3 rad: the peg must be turned by as much (modulo its quarter turn). The window in
    // which it fits at all is about +-1.3 degrees wide.
    const Section2D turned = hole.rotated(0.3);
    EXPECT_NEAR(sectionClearance(peg, turned, &roll), gap, 1e-7);
    EXPECT_LT(wrapDiff(roll, 0.3, M_PI / 2), 1e-6) << roll;
    // A twentieth of a radian off that roll it does not fit: a vertex of the peg leaves the hole.
    double worst = std::numeric_limits<double>::infinity();
    for (const auto &v : peg.rotated(roll + 0.05).vertices)
        worst = std::min(worst, turned.signedDistance(v));
    EXPECT_LT(worst, 0.0);
    double tight = 0.0;
    {
        const Section2D hairline = Section2D::polygon(crossOutline(0.003 + 1e-5, 0.009 + 1e-5)).rotated(0.7);
        EXPECT_NEAR(sectionClearance(peg, hairline, &tight), 1e-5, 1e-8);
        EXPECT_LT(wrapDiff(tight, 0.7, M_PI / 2), 1e-6) << tight;  // a window of +-0.06 degrees, under the scan step
    }
}

TEST(NonConvexSections, AFitWindowNarrowerThanTheScanStepIsFound)
{
    // A cross with one longer arm has no symmetry: its rolls are scanned every 0.05 degrees over a full turn.
    // With a gap of 2 um its fit window is about +-0.012 degrees wide, between two scan samples: the
    // edge-parallel candidate rolls and the refinement of the best local maxima must find it (either alone does
    // here: with the edge-parallel candidates switched off this still passes, the refinement climbs into it).
    auto lopsided = [](double grow) {
        auto v = crossOutline(0.003 + grow, 0.009 + grow);
        v[1].x() = v[2].x() = 0.011 + grow;
        return v;
    };
    const double gap = 2e-6, turn = 1.2345;
    const Section2D peg = Section2D::polygon(lopsided(0.0));
    const Section2D hole = Section2D::polygon(lopsided(gap)).rotated(turn);
    ASSERT_EQ(peg.symmetryOrder(), 1);
    double roll = 0.0;
    // Centred on their own centroids, which the longer arm moves by different amounts, the gap is a little
    // under the designed one (1.95 um); missing the window would give a negative clearance.
    const double c = sectionClearance(peg, hole, &roll);
    EXPECT_GT(c, 0.9 * gap);
    EXPECT_LE(c, gap + 1e-9);
    EXPECT_LT(wrapDiff(roll, turn, 2.0 * M_PI), 2e-4) << roll;
}

TEST(NonConvexSections, CrossDoesNotFitAUOrAKeyOfSimilarSize)
{
    const Section2D cross = Section2D::polygon(crossOutline(0.003, 0.009));
    const Section2D u = Section2D::polygon(uOutline(0.0092, 0.002, 0.001));  // 18.4 mm across, a 4 mm tongue
    const Section2D key = Section2D::polygon(keyOutline(0.005, 0.002, 0.011));
    EXPECT_LT(sectionClearance(cross, u), 0.0);
    EXPECT_LT(sectionClearance(cross, key), 0.0);
    // Without the tongue the U is a square that holds the cross: the tongue is what rejects it.
    const Section2D square = Section2D::rectangle(0.0184, 0.0184);
    EXPECT_GT(sectionClearance(cross, square), 0.0);
    // A bar through the centre of a U whose slot reaches the centre: its middle lies in the tongue at every
    // roll. At small rolls its ends lie in the arms and no vertex of either outline is inside the other; only
    // the crossing of the edges tells that it does not fit.
    const Section2D bar = Section2D::rectangle(0.013, 0.001);
    const Section2D tallU = Section2D::polygon(uOutline(0.007, 0.002, -0.006));
    EXPECT_FALSE(tallU.contains({0.0, 0.0}));
    EXPECT_LT(sectionClearance(bar, tallU), 0.0);
}

TEST(NonConvexSections, PrismOfACrossIsClosedAndSplitsIntoConvexPrisms)
{
    const Section2D cross = Section2D::polygon(crossOutline(0.003, 0.009));
    const TriangleMesh m = makePrism(cross, 0.04);
    EXPECT_TRUE(m.isWatertight());
    EXPECT_NEAR(m.volume(), cross.area() * 0.04, 1e-12);
    RigidBody b;
    b.mesh = m;
    b.section = cross;
    b.length = 0.04;
    const ConvexPieces pieces = convexPieces(b);
    EXPECT_EQ(pieces.kind, ConvexPieces::Kind::Prisms);
    EXPECT_GE(pieces.pieces.size(), 3u);
    EXPECT_LE(pieces.pieces.size(), 5u);
}

TEST(NonConvexSections, BlockRefusesANonConvexHole)
{
    HoleCut h;
    h.name = "u";
    h.section = Section2D::polygon(uOutline(0.007, 0.002, 0.001));
    h.depth = 0.02;
    try
    {
        makeBlockWithHoles({0.05, 0.05, 0.03}, {h});
        FAIL() << "a block with a U hole was built";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("hole 'u'"), std::string::npos) << e.what();
    }
}
