// The cut-corner rule of classifySection (docs/scene-format.md, "Features of meshes"): a convex section whose
// smallest bounding rectangle differs from it only by cut corners (chamfers or roundings, within 10 % of the
// shorter side at each corner and 2 % of the area) is classified as that rectangle. The Factory rectangular pegs
// are the only shipped parts that reach it; these sections are generated, so the expected fit is known exactly.
#include <cmath>

#include <gtest/gtest.h>

#include "ompl_semantic/features/SectionFit.h"

using namespace ompl_semantic;
using namespace ompl_semantic::features;

namespace
{
    /** A w x h rectangle centred on the origin whose corners are cut by 45-degree chamfers of leg \a c,
        counter-clockwise. */
    Loop2D chamferedRectangle(double w, double h, double c)
    {
        const double x = w / 2, y = h / 2;
        return {{x - c, -y}, {x, -y + c}, {x, y - c}, {x - c, y}, {-x + c, y}, {-x, y - c}, {-x, -y + c}, {-x + c, -y}};
    }

    /** A w x h rectangle whose corners are rounded with radius \a r, each quarter arc in \a segments segments. */
    Loop2D roundedRectangle(double w, double h, double r, int segments)
    {
        Loop2D out;
        const Eigen::Vector2d centres[] = {{w / 2 - r, -h / 2 + r}, {w / 2 - r, h / 2 - r}, {-w / 2 + r, h / 2 - r},
                                           {-w / 2 + r, -h / 2 + r}};
        for (int k = 0; k < 4; ++k)
            for (int i = 0; i <= segments; ++i)
            {
                const double a = -M_PI / 2 + k * M_PI / 2 + (M_PI / 2) * i / segments;
                out.push_back(centres[k] + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
            }
        return out;
    }

    /** A regular n-gon of circumradius \a R whose corners are cut at \a fraction of each side from the corner. */
    Loop2D chamferedRegular(int n, double R, double fraction)
    {
        const Section2D s = Section2D::regular(n, R);
        Loop2D out;
        for (int i = 0; i < n; ++i)
        {
            const Eigen::Vector2d a = s.vertices[(i + n - 1) % n], b = s.vertices[i], c = s.vertices[(i + 1) % n];
            out.push_back(b + fraction * (a - b));
            out.push_back(b + fraction * (c - b));
        }
        return out;
    }

    Loop2D placed(const Loop2D &loop, double rotation, const Eigen::Vector2d &offset)
    {
        Loop2D out;
        for (const auto &v : loop)
            out.push_back(Eigen::Rotation2Dd(rotation) * v + offset);
        return out;
    }

    double periodicDiff(double a, double b, double period)
    {
        const double d = std::fmod(std::abs(a - b), period);
        return std::min(d, period - d);
    }

    /** The fit of a cut w x h rectangle is the full rectangle's, wherever it is and however it is turned. */
    void expectFullRectangle(const Loop2D &cut, double w, double h)
    {
        for (double rot : {0.0, 0.3, 2.0})
        {
            SCOPED_TRACE(rot);
            const Eigen::Vector2d offset(0.01, -0.02);
            const SectionFit f = classifySection(placed(cut, rot, offset));
            ASSERT_EQ(f.kindName(), "rectangle");
            EXPECT_NEAR(f.size.x(), std::max(w, h), 1e-9);
            EXPECT_NEAR(f.size.y(), std::min(w, h), 1e-9);
            // A square's width axis is either of its sides.
            EXPECT_LT(periodicDiff(f.rotation, w >= h ? rot : rot + M_PI / 2, w == h ? M_PI / 2 : M_PI), 1e-9);
            EXPECT_NEAR((f.center - offset).norm(), 0.0, 1e-9);
            EXPECT_EQ(f.shapeName(), "cuboid");
        }
    }
}  // namespace

TEST(CutCorners, ChamferedRectanglesAreTheirFullRectangle)
{
    // 5 % of the shorter side on a 10 x 6 mm section (0.3 % of the area); 9 % on a 10 mm square (1.6 %).
    expectFullRectangle(chamferedRectangle(0.010, 0.006, 0.0003), 0.010, 0.006);
    expectFullRectangle(chamferedRectangle(0.010, 0.010, 0.0009), 0.010, 0.010);
    // The residual is the chamfer's distance from the corner it replaces.
    const SectionFit f = classifySection(chamferedRectangle(0.010, 0.006, 0.0003));
    EXPECT_NEAR(f.residual, 0.0003 / std::sqrt(2.0), 1e-9);
}

TEST(CutCorners, RoundedRectanglesAreTheirFullRectangle)
{
    // Radius 8.3 % of the shorter side (0.5 mm on 10 x 6 mm) and 9 % of a 10 mm square, 8 segments a quarter.
    expectFullRectangle(roundedRectangle(0.010, 0.006, 0.0005, 8), 0.010, 0.006);
    expectFullRectangle(roundedRectangle(0.010, 0.010, 0.0009, 8), 0.010, 0.010);
}

TEST(CutCorners, ChamfersBeyondTwoPercentOfTheAreaAreNotARectangle)
{
    // 11 % and 15 % of a 10 mm square take 2.4 % and 4.5 % of its area; 15 % of the shorter side of a 20 x 10
    // mm section 2.25 %. Their chamfer vertices lie on the bounding rectangle: the area limit decides.
    for (const Loop2D &l : {chamferedRectangle(0.010, 0.010, 0.0011), chamferedRectangle(0.010, 0.010, 0.0015),
                            chamferedRectangle(0.020, 0.010, 0.0015)})
    {
        const SectionFit f = classifySection(l);
        EXPECT_EQ(f.kindName(), "convex");
        EXPECT_EQ(f.sides, 8);
        EXPECT_EQ(f.shapeName(), "polygon_prism");
    }
}

TEST(CutCorners, RoundingsBeyondTenPercentOfTheShorterSideAreNotARectangle)
{
    // Radius 15 % of a 10 mm square: (4 - pi) r^2 is only 1.9 % of the area, within the area limit, but the arc
    // vertices reach 1.2 mm from the corner along a side, more than 10 % of it: the corner limit decides.
    const SectionFit f = classifySection(roundedRectangle(0.010, 0.010, 0.0015, 8));
    EXPECT_GT(f.area, 0.98 * 0.010 * 0.010);
    EXPECT_EQ(f.kindName(), "convex");
    EXPECT_EQ(f.sides, 36);
}

TEST(CutCorners, ChamferedRegularPolygons)
{
    // A hexagon or a triangle with chamfered corners is a convex polygon: far from its bounding rectangle.
    for (int n : {3, 6})
    {
        SCOPED_TRACE(n);
        const SectionFit f = classifySection(chamferedRegular(n, 0.01, 0.1));
        EXPECT_EQ(f.kindName(), "convex");
        EXPECT_EQ(f.sides, 2 * n);
    }
    // A square chamfered at 1 / (2 + sqrt 2) of its side from each corner has eight equal sides: the regular
    // octagon comes first, and the rectangle rule does not apply to it.
    const double side = 0.010, c = side / (2.0 + std::sqrt(2.0));
    const SectionFit f = classifySection(chamferedRectangle(side, side, c));
    EXPECT_EQ(f.kindName(), "regular");
    EXPECT_EQ(f.sides, 8);
    EXPECT_EQ(f.toSection2D().symmetryOrder(), 8);
}
