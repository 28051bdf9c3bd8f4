// Feature recognition on meshes made by others (/work/shared/external): NVIDIA Factory (OBJ, metres, open
// sockets with split faces) and the AGH insertion board (STL, millimetres).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "FeatureTestUtil.h"
#include "ompl_semantic/features/Features.h"

using namespace ompl_semantic;
using namespace ompl_semantic::features;
using feature_test::angleDeg;
using feature_test::periodicDiff;

namespace
{
    std::string factory(const std::string &name)
    {
        return feature_test::sharedDir() + "/external/isaacgymenvs-factory/" + name;
    }
    std::string agh(const std::string &name)
    {
        return feature_test::sharedDir() + "/external/agh-ceai-scene_props/" + name;
    }
}  // namespace

TEST(ExternalHoles, FactoryRound8mm)
{
    const TriangleMesh m = loadMeshFile(factory("factory_round_hole_8mm_subdiv_3x.obj"));
    EXPECT_FALSE(m.isWatertight()) << "the premise of this test: the Factory socket is an open mesh";
    const auto holes = detectHoles(m);
    ASSERT_EQ(holes.size(), 1u);
    const HoleFeature &h = holes[0];
    std::printf("factory round 8 mm: %s\n", h.describe().c_str());
    EXPECT_EQ(h.section.kind, SectionFit::Kind::Circle);
    EXPECT_NEAR(2.0 * h.section.radius, 0.0081, 0.00002);  // factory_asset_info_insertion.yaml: diameter 0.0081
    EXPECT_LT(angleDeg(h.openingDirection(), Eigen::Vector3d::UnitZ()), 0.1);
    EXPECT_TRUE(h.through);
    EXPECT_NEAR(h.depth, 0.008992, 1e-5);
    EXPECT_NEAR(h.frame.translation().head<2>().norm(), 0.0, 1e-5);
}

TEST(ExternalHoles, FactoryRectangular8mm)
{
    const TriangleMesh m = loadMeshFile(factory("factory_rectangular_hole_8mm_subdiv_3x.obj"));
    const auto holes = detectHoles(m);
    ASSERT_EQ(holes.size(), 1u);
    const HoleFeature &h = holes[0];
    std::printf("factory rectangular 8 mm: %s\n", h.describe().c_str());
    ASSERT_EQ(h.section.kind, SectionFit::Kind::Rectangle);
    EXPECT_NEAR(h.section.size.x(), 0.0081444, 0.00002);  // the asset info: width 0.0081444, depth 0.0071340
    EXPECT_NEAR(h.section.size.y(), 0.0071340, 0.00002);
    EXPECT_LT(angleDeg(h.openingDirection(), Eigen::Vector3d::UnitZ()), 0.1);
}

TEST(ExternalHoles, AghInsertionBoardHasExactlyItsFourHoles)
{
    for (const char *file : {"holes/insertion_box_t5mm.stl", "holes/insertion_box_t10mm.stl"})
    {
        SCOPED_TRACE(file);
        const TriangleMesh m = loadMeshFile(agh(file), 0.001);
        const auto holes = detectHoles(m);
        ASSERT_EQ(holes.size(), 4u);
        std::vector<int> sides;
        for (const auto &h : holes)
        {
            std::printf("agh %s: %s\n", file, h.describe().c_str());
            EXPECT_EQ(h.section.kind, SectionFit::Kind::Regular);
            EXPECT_LT(angleDeg(h.openingDirection(), Eigen::Vector3d::UnitZ()), 0.1);
            sides.push_back(h.section.sides);
            // each peg's section, rotated as the peg mesh is, fits the hole of its kind
            const PegFeature peg = inferPeg(loadMeshFile(agh("pegs/" + std::to_string(h.section.sides) + "gon_peg.stl"), 0.001));
            EXPECT_EQ(peg.section.sides, h.section.sides);
            EXPECT_LT(peg.section.radius, h.section.radius);
            // The two measured rotations agree with the roll that makes the peg's section fit the hole's best.
            double roll = 0.0;
            const double gap = sectionClearance(peg.section.toSection2D(), h.section.toSection2D(), &roll);
            EXPECT_GT(gap, 0.0);
            const double period = 2 * M_PI / h.section.sides;
            EXPECT_LT(periodicDiff(roll, h.section.rotation - peg.section.rotation, period), 0.5 * M_PI / 180)
                << "peg rotation " << peg.section.rotation << " hole rotation " << h.section.rotation << " roll " << roll;
            EXPECT_LT(h.section.residual, 1e-5);
        }
        std::sort(sides.begin(), sides.end());
        EXPECT_EQ(sides, (std::vector<int>{4, 6, 8, 12}));
    }
}

TEST(ExternalPegs, FactoryAndAghPegs)
{
    const PegFeature round = inferPeg(loadMeshFile(factory("factory_round_peg_8mm_tight.obj")));
    EXPECT_EQ(round.section.kind, SectionFit::Kind::Circle);
    EXPECT_NEAR(2.0 * round.section.radius, 0.007995, 0.00002);
    EXPECT_LT(angleDeg(round.axis, Eigen::Vector3d::UnitZ()), 0.1);
    EXPECT_EQ(round.shape, "cylinder");
    const PegFeature rect = inferPeg(loadMeshFile(factory("factory_rectangular_peg_8mm_tight_subdiv_3x.obj")));
    ASSERT_EQ(rect.section.kind, SectionFit::Kind::Rectangle);
    EXPECT_NEAR(rect.section.size.x(), 0.008, 0.00002);
    EXPECT_NEAR(rect.section.size.y(), 0.007, 0.00002);
    EXPECT_LT(angleDeg(rect.axis, Eigen::Vector3d::UnitZ()), 0.1);
    for (int n : {4, 6, 8, 12})
    {
        const PegFeature p = inferPeg(loadMeshFile(agh("pegs/" + std::to_string(n) + "gon_peg.stl"), 0.001));
        EXPECT_EQ(p.section.kind, SectionFit::Kind::Regular) << n;
        EXPECT_EQ(p.section.sides, n);
        EXPECT_LT(angleDeg(p.axis, Eigen::Vector3d::UnitZ()), 0.1);
        EXPECT_NEAR(p.prismLength, 0.1, 1e-4);
    }
}

TEST(ExternalHoles, SingleHoleBoxes)
{
    for (int n : {4, 6, 8, 12})
    {
        const auto holes = detectHoles(loadMeshFile(agh("holes/" + std::to_string(n) + "gon_box_t5mm.stl"), 0.001));
        ASSERT_EQ(holes.size(), 1u) << n;
        EXPECT_EQ(holes[0].section.sides, n);
    }
}
