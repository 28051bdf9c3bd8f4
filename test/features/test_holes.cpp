// Hole detection, hole verification and peg inference on generated parts (ompl_semantic/features/Features.h).
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "FeatureTestUtil.h"
#include "ompl_semantic/features/Features.h"

using namespace ompl_semantic;
using namespace ompl_semantic::features;
using feature_test::angleDeg;
using feature_test::cut;
using feature_test::periodicDiff;
using ::testing::HasSubstr;

namespace
{
    struct Case
    {
        std::string label;
        Section2D section;
        SectionFit::Kind kind;
        int sides;
        double rotation;  ///< of the generated section (regular: first vertex; rectangle: width axis)
    };

    std::vector<Case> everyKind()
    {
        const Loop2D kite = {{0, -0.006}, {0.004, 0}, {0, 0.01}, {-0.004, 0}};
        return {{"circle", Section2D::circle(0.006, 48), SectionFit::Kind::Circle, 48, 0.0},
                {"triangle", Section2D::regular(3, 0.007, 0.2), SectionFit::Kind::Regular, 3, 0.2},
                {"square", Section2D::regular(4, 0.007, 0.3), SectionFit::Kind::Regular, 4, 0.3},
                {"hexagon", Section2D::regular(6, 0.007, 0.1), SectionFit::Kind::Regular, 6, 0.1},
                {"dodecagon", Section2D::regular(12, 0.007, 0.05), SectionFit::Kind::Regular, 12, 0.05},
                {"rectangle", Section2D::rectangle(0.012, 0.006).rotated(0.4), SectionFit::Kind::Rectangle, 4, 0.4},
                {"kite", Section2D::polygon(kite), SectionFit::Kind::Convex, 4, 0.0}};
    }

    void expectHole(const HoleFeature &h, const Case &c, const Eigen::Isometry3d &pose, const Eigen::Vector3d &openingBody,
                    double depth, bool through)
    {
        SCOPED_TRACE(c.label + (through ? " through" : " blind"));
        EXPECT_EQ(h.section.kind, c.section.kind == Section2D::Kind::Circle ? SectionFit::Kind::Circle : c.kind);
        EXPECT_EQ(h.section.sides, c.sides);
        EXPECT_NEAR(h.section.area, c.section.area(), 1e-9);
        EXPECT_NEAR(h.depth, depth, 1e-9);
        EXPECT_EQ(h.through, through);
        // A through hole opens at both ends: either may be its opening.
        const bool flipped = through && angleDeg(h.openingDirection(), pose.linear() * Eigen::Vector3d::UnitZ()) > 90.0;
        const Eigen::Vector3d up = flipped ? Eigen::Vector3d(-Eigen::Vector3d::UnitZ()) : Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d opening(openingBody.x(), openingBody.y(), flipped ? openingBody.z() - depth : openingBody.z());
        EXPECT_LT(angleDeg(h.openingDirection(), pose.linear() * up), 1e-6);
        EXPECT_NEAR((h.frame.translation() - pose * opening).norm(), 0.0, 1e-8);
        // The section is the generated one, seen in the hole's frame: compare outlines in the mesh frame.
        double worst = 0.0;
        for (const auto &v : h.section.outline)
        {
            const Eigen::Vector3d w = h.frame * Eigen::Vector3d(v.x(), v.y(), 0.0);
            const Eigen::Vector3d b = pose.inverse() * w;
            worst = std::max(worst, std::abs(c.section.signedDistance(b.head<2>() - openingBody.head<2>())));
        }
        EXPECT_LT(worst, 1e-8);
    }
}  // namespace

TEST(DetectHoles, EveryKindBlindAndThroughUprightRotatedAndOnSideFaces)
{
    const Eigen::Vector3d size(0.04, 0.04, 0.03);
    std::vector<Eigen::Isometry3d> poses(3, Eigen::Isometry3d::Identity());
    poses[1].linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();  // rotated
    poses[2].linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();         // opens on -y side
    for (const Case &c : everyKind())
        for (bool through : {false, true})
            for (const auto &pose : poses)
            {
                const Eigen::Vector2d at(0.003, -0.002);
                const TriangleMesh m = makeBlockWithHoles(size, {cut(c.label, c.section, at, 0.018, through)}).transformed(pose);
                const std::vector<HoleFeature> holes = detectHoles(m);
                ASSERT_EQ(holes.size(), 1u) << c.label;
                expectHole(holes[0], c, pose, {at.x(), at.y(), size.z() / 2}, through ? size.z() : 0.018, through);
                if (c.kind == SectionFit::Kind::Regular && pose.linear().isIdentity())
                    EXPECT_LT(periodicDiff(holes[0].section.rotation, c.rotation, 2 * M_PI / c.sides), 1e-6) << c.label;
                if (c.kind == SectionFit::Kind::Rectangle && pose.linear().isIdentity())
                    EXPECT_LT(periodicDiff(holes[0].section.rotation, c.rotation, M_PI), 1e-6);
            }
}

TEST(DetectHoles, SeveralHolesNamedInOrder)
{
    const TriangleMesh m = makeBlockWithHoles(
        {0.2, 0.05, 0.04}, {cut("a", Section2D::regular(4, 0.01), {-0.06, 0}, 0.02), cut("b", Section2D::regular(6, 0.01), {0, 0}, 0.0, true),
                            cut("c", Section2D::circle(0.01, 32), {0.06, 0}, 0.03)});
    const auto holes = detectHoles(m);
    ASSERT_EQ(holes.size(), 3u);
    EXPECT_EQ(holes[0].name, "hole1");
    EXPECT_EQ(holes[0].section.sides, 4);
    EXPECT_EQ(holes[1].section.sides, 6);
    EXPECT_TRUE(holes[1].through);
    EXPECT_EQ(holes[2].section.kind, SectionFit::Kind::Circle);
    EXPECT_NEAR(holes[2].depth, 0.03, 1e-9);
}

TEST(DetectHoles, NoHoleInAClosedBoxOrAPrism)
{
    EXPECT_TRUE(detectHoles(makeBox({0.03, 0.02, 0.01})).empty());
    EXPECT_TRUE(detectHoles(makePrism(Section2D::regular(6, 0.02), 0.05)).empty());
    EXPECT_TRUE(detectHoles(makeBox({0.03, 0.02, 0.01}).transformed(Eigen::Isometry3d(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY())))).empty());
}

TEST(DetectHoles, OpenMeshIsReported)
{
    TriangleMesh m = makeBox({0.02, 0.02, 0.02});
    std::vector<std::array<int, 3>> kept;
    for (const auto &t : m.triangles)
    {
        const Eigen::Vector3d n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
        if (std::abs(n.z()) < 0.99)
            kept.push_back(t);  // only the four side walls: every section parallel to them is open
    }
    m.triangles = kept;
    // Along z the four walls make one loop of zero thickness (no cavity inside material); along x and y every
    // section is open: detection must say that it cannot work on this mesh.
    try
    {
        detectHoles(m);
        ADD_FAILURE() << "an open mesh gave a result";
    }
    catch (const FeatureError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("the mesh is open"));
    }
}

TEST(VerifyHole, AcceptsTheTrueHoleAndLocatesContradictions)
{
    const Eigen::Vector3d size(0.04, 0.04, 0.03);
    const Section2D s = Section2D::regular(6, 0.007, 0.1);
    const TriangleMesh blind = makeBlockWithHoles(size, {cut("h", s, {0.003, -0.002}, 0.018)});
    const TriangleMesh through = makeBlockWithHoles(size, {cut("h", s, {0.003, -0.002}, 0.0, true)});
    DeclaredHole d;
    d.name = "bore";
    d.frame.translation() = Eigen::Vector3d(0.003, -0.002, 0.015);
    d.section = s;
    d.depth = 0.018;
    EXPECT_NEAR(verifyHole(blind, d), 0.018, 1e-12);
    d.depth = 0.010;  // shallower than the hole: no floor there
    try
    {
        verifyHole(blind, d);
        ADD_FAILURE() << "a shallower depth was accepted";
    }
    catch (const FeatureError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("no floor at the declared depth 10.000 mm"));
    }
    d.depth = 0.025;  // deeper than the hole
    try
    {
        verifyHole(blind, d);
        ADD_FAILURE() << "a deeper hole was accepted";
    }
    catch (const FeatureError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("hole 'bore': material at depth 18.0"));
    }
    d.through = true;  // through declared on a blind hole
    try
    {
        verifyHole(blind, d);
        ADD_FAILURE() << "a through hole was accepted on a blind one";
    }
    catch (const FeatureError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("the hole is blind, not through"));
    }
    EXPECT_NEAR(verifyHole(through, d), 0.03, 1e-9);
    // Where the mesh is solid.
    DeclaredHole solid = d;
    solid.through = false;
    solid.depth = 0.01;
    solid.frame.translation() = Eigen::Vector3d(-0.012, 0.012, 0.015);
    try
    {
        verifyHole(blind, solid);
        ADD_FAILURE() << "a hole in solid material was accepted";
    }
    catch (const FeatureError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("material at depth 0.0"));
    }
    // A section larger than the hole.
    DeclaredHole big = d;
    big.through = false;
    big.depth = 0.018;
    big.section = Section2D::regular(6, 0.008, 0.1);
    EXPECT_THROW(verifyHole(blind, big), FeatureError);
    // Rotated hexagon: the walls cut into it.
    big.section = Section2D::regular(6, 0.007, 0.1 + M_PI / 6);
    EXPECT_THROW(verifyHole(blind, big), FeatureError);
    // A smaller section of the right place is fine.
    big.section = Section2D::circle(0.005, 32);
    EXPECT_NO_THROW(verifyHole(blind, big));
}

TEST(InferPeg, PrismsTippedAndRotated)
{
    for (int n : {3, 4, 6, 12})
    {
        const PegFeature p = inferPeg(makePrism(Section2D::regular(n, 0.01, 0.2), 0.08));
        EXPECT_LT(angleDeg(p.axis, Eigen::Vector3d::UnitZ()), 1e-6) << n;
        EXPECT_EQ(p.section.kind, SectionFit::Kind::Regular);
        EXPECT_EQ(p.section.sides, n);
        EXPECT_NEAR(p.prismLength, 0.08, 1e-9);
        EXPECT_LT(angleDeg(p.pointingDirection, -Eigen::Vector3d::UnitZ()), 1e-6);
        EXPECT_LT(periodicDiff(std::atan2(p.symmetricVector.y(), p.symmetricVector.x()), 0.2, 2 * M_PI / n), 1e-6);
    }
    const PegFeature pen = inferPeg(makeTippedPrism(Section2D::circle(0.005, 32), 0.14, 0.015));
    EXPECT_EQ(pen.section.kind, SectionFit::Kind::Circle);
    EXPECT_EQ(pen.shape, "cylinder");
    EXPECT_LT(angleDeg(pen.pointingDirection, Eigen::Vector3d::UnitZ()), 1e-6) << "the tip leads";
    EXPECT_NEAR(pen.prismLength, 0.125, 1e-9);
    Eigen::Isometry3d tilt = Eigen::Isometry3d::Identity();
    tilt.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
    const PegFeature r = inferPeg(makePrism(Section2D::rectangle(0.02, 0.01), 0.1).transformed(tilt));
    EXPECT_EQ(r.section.kind, SectionFit::Kind::Rectangle);
    EXPECT_LT(std::min(angleDeg(r.axis, tilt.linear().col(2)), angleDeg(-r.axis, tilt.linear().col(2))), 1e-6);
}

TEST(InferPeg, CubeAxisIsAmbiguous)
{
    try
    {
        inferPeg(makeBox({0.02, 0.02, 0.02}));
        ADD_FAILURE() << "a cube got an axis";
    }
    catch (const FeatureError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("ambiguous"));
    }
}
