// Plane slices of meshes and the classification of 2D sections (ompl_semantic/features/).
#include <cmath>

#include <gtest/gtest.h>

#include "FeatureTestUtil.h"
#include "ompl_semantic/features/SectionFit.h"
#include "ompl_semantic/features/Slice.h"

using namespace ompl_semantic;
using namespace ompl_semantic::features;
using feature_test::cut;
using feature_test::periodicDiff;

namespace
{
    /** Every triangle with its own three vertices: what an STL file holds before welding. */
    TriangleMesh unwelded(const TriangleMesh &m)
    {
        TriangleMesh out;
        for (const auto &t : m.triangles)
        {
            const int o = static_cast<int>(out.vertices.size());
            for (int k = 0; k < 3; ++k)
                out.vertices.push_back(m.vertices[t[k]]);
            out.triangles.push_back({o, o + 1, o + 2});
        }
        return out;
    }

    /** Each triangle split into three at its centroid and its edges' T-junctions kept. */
    TriangleMesh split(const TriangleMesh &m)
    {
        TriangleMesh out = m;
        out.triangles.clear();
        for (const auto &t : m.triangles)
        {
            const Eigen::Vector3d c = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
            out.vertices.push_back(c);
            const int ic = static_cast<int>(out.vertices.size()) - 1;
            for (int k = 0; k < 3; ++k)
                out.triangles.push_back({t[k], t[(k + 1) % 3], ic});
        }
        return out;
    }

    const Slice &expectBlockSlice(const Slice &s)
    {
        EXPECT_EQ(s.openChains, 0u);
        EXPECT_EQ(s.loops.size(), 2u);
        int cavities = 0;
        for (std::size_t i = 0; i < s.loops.size(); ++i)
        {
            if (!s.outer[i])
            {
                ++cavities;
                EXPECT_LT(loopArea(s.loops[i]), 0.0) << "cavity loops run clockwise";
            }
            else
                EXPECT_GT(loopArea(s.loops[i]), 0.0);
        }
        EXPECT_EQ(cavities, 1);
        return s;
    }
}  // namespace

TEST(Slice, BlockWithHoleGivesOuterAndCavityLoop)
{
    const TriangleMesh m = makeBlockWithHoles({0.05, 0.04, 0.03}, {cut("c", Section2D::circle(0.008, 32), {0.004, -0.002}, 0.02)});
    const Slice s = expectBlockSlice(sliceMesh(m, Eigen::Isometry3d::Identity(), 0.005));
    for (std::size_t i = 0; i < s.loops.size(); ++i)
        if (s.outer[i])
            EXPECT_NEAR(loopArea(s.loops[i]), 0.05 * 0.04, 1e-12);
        else
        {
            EXPECT_NEAR(loopArea(s.loops[i]), -Section2D::circle(0.008, 32).area(), 1e-12);
            EXPECT_NEAR((loopCentroid(s.loops[i]) - Eigen::Vector2d(0.004, -0.002)).norm(), 0.0, 1e-9);
        }
    EXPECT_TRUE(s.inMaterial({0.02, 0.0}));
    EXPECT_FALSE(s.inMaterial({0.004, -0.002}));
    // Below the floor the block is solid.
    const Slice below = sliceMesh(m, Eigen::Isometry3d::Identity(), -0.01);
    EXPECT_EQ(below.loops.size(), 1u);
    EXPECT_TRUE(below.inMaterial({0.004, -0.002}));
}

TEST(Slice, RobustToDuplicatedVerticesSplitFacesAndReversedTriangles)
{
    const TriangleMesh m = makeBlockWithHoles({0.05, 0.04, 0.03}, {cut("h", Section2D::regular(6, 0.007, 0.3), {0, 0}, 0.0, true)});
    expectBlockSlice(sliceMesh(unwelded(m), Eigen::Isometry3d::Identity(), 0.001));
    expectBlockSlice(sliceMesh(split(m), Eigen::Isometry3d::Identity(), 0.001));
    TriangleMesh flipped = m;
    for (std::size_t i = 0; i < flipped.triangles.size(); i += 2)
        std::swap(flipped.triangles[i][1], flipped.triangles[i][2]);
    expectBlockSlice(sliceMesh(flipped, Eigen::Isometry3d::Identity(), 0.001));
    // A slice through a vertex level (the top face, z = 0.015) counts the vertices on the plane as above: the top
    // face's triangles lie wholly "above" and give nothing, the walls below reach the plane with their top edges,
    // so the section is the top face's outline: the same outer and cavity loops as anywhere below it.
    const Slice top = expectBlockSlice(sliceMesh(m, Eigen::Isometry3d::Identity(), 0.015));
    for (std::size_t i = 0; i < top.loops.size(); ++i)
        EXPECT_NEAR(loopArea(top.loops[i]), top.outer[i] ? 0.05 * 0.04 : -Section2D::regular(6, 0.007, 0.3).area(), 1e-12);
}

TEST(Slice, OpenMeshReportsOpenChains)
{
    TriangleMesh m = makeBox({0.02, 0.02, 0.02});
    // drop the side triangles that face +x: the section at z = 0 is a U, not a loop
    std::vector<std::array<int, 3>> kept;
    for (const auto &t : m.triangles)
    {
        const Eigen::Vector3d n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
        if (n.normalized().x() < 0.99)
            kept.push_back(t);
    }
    m.triangles = kept;
    const Slice s = sliceMesh(m, Eigen::Isometry3d::Identity(), 0.0);
    EXPECT_EQ(s.loops.size(), 0u);
    EXPECT_EQ(s.openChains, 1u);
}

TEST(Slice, TiltedPlane)
{
    const TriangleMesh m = makeBox({0.02, 0.02, 0.02});
    const Eigen::Isometry3d f = frameFromAxis(Eigen::Vector3d(1, 0, 0));
    const Slice s = sliceMesh(m, f, 0.003);
    ASSERT_EQ(s.loops.size(), 1u);
    EXPECT_NEAR(loopArea(s.loops[0]), 0.02 * 0.02, 1e-12);
}

TEST(SectionFit, Circle)
{
    for (double rot : {0.0, 0.05, 1.0})
    {
        const Section2D c = Section2D::circle(0.00405, 64).rotated(rot);
        Loop2D l;
        for (const auto &v : c.vertices)
            l.push_back(v + Eigen::Vector2d(0.01, -0.02));
        const SectionFit f = classifySection(l);
        EXPECT_EQ(f.kind, SectionFit::Kind::Circle);
        EXPECT_NEAR(f.radius, 0.00405, 1e-9);
        EXPECT_EQ(f.sides, 64);
        EXPECT_NEAR((f.center - Eigen::Vector2d(0.01, -0.02)).norm(), 0.0, 1e-9);
        EXPECT_EQ(f.toSection2D().symmetryOrder(), 0);
        EXPECT_EQ(f.shapeName(), "cylinder");
    }
}

TEST(SectionFit, RegularPolygonsWithTheirRotation)
{
    for (int n = 3; n <= 12; ++n)
        for (double rot : {0.0, 0.11, 0.4})
        {
            const Section2D s = Section2D::regular(n, 0.02, rot);
            const SectionFit f = classifySection(s.vertices);
            ASSERT_EQ(f.kind, SectionFit::Kind::Regular) << n;
            EXPECT_EQ(f.sides, n);
            EXPECT_NEAR(f.radius, 0.02, 1e-9);
            EXPECT_LT(periodicDiff(f.rotation, rot, 2 * M_PI / n), 1e-9) << n << " " << rot << " " << f.rotation;
            EXPECT_EQ(f.toSection2D().symmetryOrder(), n);
            EXPECT_EQ(f.toSection2D().shapeName(), s.shapeName());
        }
}

TEST(SectionFit, RectangleWithSizeAndRotation)
{
    for (double rot : {0.0, 0.3, 2.0})
    {
        const Section2D s = Section2D::rectangle(0.0081444, 0.007134).rotated(rot);
        const SectionFit f = classifySection(s.vertices);
        ASSERT_EQ(f.kind, SectionFit::Kind::Rectangle);
        EXPECT_NEAR(f.size.x(), 0.0081444, 1e-9);
        EXPECT_NEAR(f.size.y(), 0.007134, 1e-9);
        EXPECT_LT(periodicDiff(f.rotation, rot, M_PI), 1e-9);
        EXPECT_EQ(f.toSection2D().symmetryOrder(), 2);
    }
}

TEST(SectionFit, ConvexAndNonConvexPolygons)
{
    const Loop2D kite = {{0, -0.01}, {0.006, 0}, {0, 0.02}, {-0.006, 0}};
    EXPECT_EQ(classifySection(kite).kind, SectionFit::Kind::Convex);
    EXPECT_EQ(classifySection(kite).toSection2D().symmetryOrder(), 1);
    const double a = 0.004, b = 0.012;
    const Loop2D cross = {{a, -a}, {b, -a}, {b, a}, {a, a}, {a, b}, {-a, b}, {-a, a}, {-b, a}, {-b, -a}, {-a, -a}, {-a, -b}, {a, -b}};
    const SectionFit fc = classifySection(cross);
    EXPECT_EQ(fc.kind, SectionFit::Kind::NonConvex);
    EXPECT_EQ(fc.toSection2D().symmetryOrder(), 4);
    // Since issue 11 a non-convex fit is a Section2D too: its outline, centred, with its measured symmetry.
    const Section2D sc = fc.toSection2D();
    EXPECT_FALSE(sc.convex);
    EXPECT_EQ(sc.symmetryOrder(), 4);
    EXPECT_NEAR(sc.area(), 5 * (2 * a) * (2 * a), 1e-12);
    const Loop2D u = {{-0.01, -0.01}, {0.01, -0.01}, {0.01, 0.01}, {0.005, 0.01}, {0.005, -0.005}, {-0.005, -0.005}, {-0.005, 0.01}, {-0.01, 0.01}};
    const SectionFit fu = classifySection(u);
    EXPECT_EQ(fu.kind, SectionFit::Kind::NonConvex);
    EXPECT_EQ(fu.toSection2D().symmetryOrder(), 1);
}

TEST(SectionFit, CollinearAndDuplicatePointsAreIgnored)
{
    // A square whose sides carry extra points (slices of split faces) is still a square.
    Loop2D l;
    const Section2D sq = Section2D::regular(4, 0.01, 0.2);
    for (std::size_t i = 0; i < 4; ++i)
        for (int k = 0; k < 5; ++k)
            l.push_back(sq.vertices[i] + (sq.vertices[(i + 1) % 4] - sq.vertices[i]) * (k / 5.0));
    l.push_back(l.back());
    const SectionFit f = classifySection(l);
    EXPECT_EQ(f.kind, SectionFit::Kind::Regular);
    EXPECT_EQ(f.sides, 4);
}
