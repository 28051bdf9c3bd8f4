// Property test: the swept validator and the fine discrete (conservative-advancement) validator agree on random
// translations near and inside holes of every section kind, and on the NVIDIA Factory peg-in-hole meshes.
// Seeded: every failure names the seed and the motion.
#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include "ValidatorTestUtil.h"

using namespace ompl_semantic;
using namespace ompl_semantic_test;
namespace ob = ompl::base;

namespace
{
    struct Tally
    {
        int valid = 0, invalid = 0, grazes = 0;
    };

    /** Asks both validators about the translation a -> b (a valid) and checks the agreement rules:
        - the swept test never calls free what the discrete one finds in collision;
        - where the swept test finds a collision the discrete one misses, it is a graze thinner than the
          resolution (a check at a fiftieth of it, or the clearance along the motion, confirms the contact);
        - for a colliding motion the swept last valid state is valid and lies no later than the discrete one
          plus one step. */
    void agree(const Validators &v, const ob::State *a, const ob::State *b, double res, Tally &tally,
               const std::string &what)
    {
        SCOPED_TRACE(what);
        const bool swept = v.swept->checkMotion(a, b);
        const bool discrete = v.discrete->checkMotion(a, b);
        ASSERT_FALSE(swept && !discrete) << "the swept test passed a motion the discrete validator rejects";
        if (!swept && discrete)
        {
            ClearanceMotionValidator finer(v.si, v.world, res / 50.0);
            bool contact = !finer.checkMotion(a, b);
            if (!contact)
            {
                double closest = 1e300;
                ob::ScopedState<> s(v.si);
                const double length = (stateToPose(b).translation() - stateToPose(a).translation()).norm();
                const int n = std::max(2, static_cast<int>(std::ceil(10.0 * length / res)));
                for (int k = 0; k <= n; ++k)
                {
                    v.si->getStateSpace()->interpolate(a, b, double(k) / n, s.get());
                    closest = std::min(closest, v.world->distance(stateToPose(s.get())));
                }
                contact = closest < res;
            }
            ASSERT_TRUE(contact) << "the swept test rejects a motion that stays a resolution away from contact";
            ++tally.grazes;
        }
        (swept ? tally.valid : tally.invalid) += 1;
        if (!swept)
        {
            ob::ScopedState<> last(v.si);
            std::pair<ob::State *, double> ls(last.get(), -1.0), ld(nullptr, -1.0);
            ASSERT_FALSE(v.swept->checkMotion(a, b, ls));
            ASSERT_GE(ls.second, 0.0);
            ASSERT_LE(ls.second, 1.0);
            EXPECT_TRUE(v.si->isValid(last.get()));
            if (!v.discrete->checkMotion(a, b, ld))
            {
                const double length = (stateToPose(b).translation() - stateToPose(a).translation()).norm();
                EXPECT_LE(ls.second, ld.second + 1.01 * res / std::max(length, 1e-12) + 1e-12);
            }
        }
    }

    struct Fit
    {
        std::string name;
        Section2D hole, peg;
    };

    std::vector<Fit> fits()
    {
        const std::vector<Eigen::Vector2d> quad = {{-0.012, -0.008}, {0.011, -0.010}, {0.013, 0.009}, {-0.006, 0.012}};
        std::vector<Eigen::Vector2d> quadHole;
        for (const auto &p : quad)
            quadHole.push_back(p * 1.05);
        return {{"circle", Section2D::circle(0.0104, 24), Section2D::circle(0.0100, 24)},
                {"triangle", Section2D::regular(3, 0.0196), Section2D::regular(3, 0.0188)},
                {"pentagon", Section2D::regular(5, 0.0155), Section2D::regular(5, 0.0150)},
                {"hexagon", Section2D::regular(6, 0.0125), Section2D::regular(6, 0.0120)},
                {"rectangle", Section2D::rectangle(0.0208, 0.0158), Section2D::rectangle(0.0200, 0.0150)},
                {"polygon", Section2D::polygon(quadHole), Section2D::polygon(quad)}};
    }
}  // namespace

class SectionAgreement : public ::testing::TestWithParam<int>
{
};

TEST_P(SectionAgreement, RandomTranslationsNearAndInsideTheHole)
{
    const Fit fit = fits()[static_cast<std::size_t>(GetParam())];
    // A 60 x 60 x 40 mm block centred on the origin (top at z = 0.02) with a 30 mm blind hole; a 30 mm peg.
    HoleCut cut;
    cut.name = "hole";
    cut.section = fit.hole;
    cut.depth = 0.03;
    const Scene s = scene({body("block", makeBlockWithHoles({0.06, 0.06, 0.04}, {cut}), at({0, 0, 0}), false)},
                          body("peg", makePrism(fit.peg, 0.03), at({0, 0, 0.1}), true),
                          Eigen::AlignedBox3d(Eigen::Vector3d(-0.1, -0.1, -0.1), Eigen::Vector3d(0.1, 0.1, 0.15)));
    const double gap = std::max(1e-4, sectionClearance(fit.peg, fit.hole));
    const double res = gap / 4.0;
    auto v = validators(s, "peg", res, res);
    EXPECT_EQ(v.swept->pieces().kind, ConvexPieces::Kind::Convex);

    const std::uint32_t seed = 20261214u + static_cast<std::uint32_t>(GetParam());
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Tally tally;
    ob::ScopedState<> a(v.si), b(v.si);
    const int motions = 120;
    for (int m = 0, tries = 0; m < motions && tries < 100 * motions; ++tries)
    {
        // Start: aligned with the hole up to a small roll and tilt, off its axis by up to two gaps, from 5 mm
        // inside the floor's reach to well above the opening (peg centre z in [0.005, 0.06]).
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        const bool tilted = (m % 4 == 3);
        pose.linear() = (Eigen::AngleAxisd(0.02 * u(rng), Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(tilted ? 0.01 * u(rng) : 0.0, Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
        pose.translation() = Eigen::Vector3d(2 * gap * u(rng), 2 * gap * u(rng), 0.0325 + 0.0275 * u(rng));
        poseToState(pose, a.get());
        if (!v.si->isValid(a.get()))
            continue;
        // The translation: mostly along the axis, with a lateral part of up to two gaps, or now and then a
        // sideways sweep across the block.
        Eigen::Vector3d d(2 * gap * u(rng), 2 * gap * u(rng), 0.03 * u(rng));
        if (m % 5 == 4)
            d = Eigen::Vector3d(0.02 * u(rng), 0.02 * u(rng), 0.01 * u(rng));
        Eigen::Isometry3d end = pose;
        end.translation() += d;
        poseToState(end, b.get());
        agree(v, a.get(), b.get(), res, tally, fit.name + " seed " + std::to_string(seed) + " motion " + std::to_string(m));
        if (::testing::Test::HasFatalFailure())
            return;
        ++m;
    }
    RecordProperty("valid", tally.valid);
    RecordProperty("invalid", tally.invalid);
    RecordProperty("grazes", tally.grazes);
    std::printf("%s: %d valid, %d invalid, %d sub-resolution grazes caught only by the swept test\n",
                fit.name.c_str(), tally.valid, tally.invalid, tally.grazes);
    // Not vacuous: both answers occur, and the grazes are the exception.
    EXPECT_GE(tally.valid, 5);
    EXPECT_GE(tally.invalid, 5);
    EXPECT_LE(tally.grazes, (tally.valid + tally.invalid) / 5);
}

INSTANTIATE_TEST_SUITE_P(EverySectionKind, SectionAgreement, ::testing::Range(0, 6),
                         [](const auto &info) { return fits()[static_cast<std::size_t>(info.param)].name; });

class FactoryAgreement : public ::testing::TestWithParam<std::pair<std::string, std::string>>
{
};

TEST_P(FactoryAgreement, RandomTranslationsThroughTheHole)
{
    const std::string dir = std::string(OMPL_SEMANTIC_SHARED_DIR) + "/external/isaacgymenvs-factory/";
    const std::string pegFile = dir + GetParam().first, holeFile = dir + GetParam().second;
    // Missing meshes fail the test, as they fail the other Factory tests: a skip would pass unnoticed in CI.
    ASSERT_TRUE(std::filesystem::exists(pegFile) && std::filesystem::exists(holeFile))
        << "the Factory meshes are not in " << dir << " (../shared/external, see config/external/)";
    // Peg: axis +z, z in [0, 0.05]; hole part: 25 x 25 x 9 mm, a through hole on the z axis, top at z = 0.009.
    const TriangleMesh peg = loadMeshFile(pegFile), hole = loadMeshFile(holeFile);
    const Scene s = scene({body("hole", hole, at({0, 0, 0}), false)}, body("peg", peg, at({0, 0, 0.1}), true),
                          Eigen::AlignedBox3d(Eigen::Vector3d(-0.1, -0.1, -0.1), Eigen::Vector3d(0.1, 0.1, 0.15)));
    const double gap = 5e-5;
    const double res = gap / 2.0;
    auto v = validators(s, "peg", res, res);
    std::printf("%s: %s, %zu pieces, %zu hull points\n", GetParam().first.c_str(), v.swept->pieces().kindName().c_str(),
                v.swept->pieces().pieces.size(), v.swept->pieces().hull.size());

    std::mt19937 rng(7u);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Tally tally;
    ob::ScopedState<> a(v.si), b(v.si);
    const int motions = 8;
    for (int m = 0, tries = 0; m < motions && tries < 100 * motions; ++tries)
    {
        // Peg bottom from 3 mm above the hole's top down into it, off axis by up to two gaps; motions of up to
        // 6 mm along the axis with a lateral part of up to one gap.
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = Eigen::Vector3d(2 * gap * u(rng), 2 * gap * u(rng), 0.006 + 0.006 * u(rng));
        poseToState(pose, a.get());
        if (!v.si->isValid(a.get()))
            continue;
        Eigen::Isometry3d end = pose;
        end.translation() += Eigen::Vector3d(gap * u(rng), gap * u(rng), 0.006 * u(rng));
        poseToState(end, b.get());
        agree(v, a.get(), b.get(), res, tally, GetParam().first + " motion " + std::to_string(m));
        if (::testing::Test::HasFatalFailure())
            return;
        ++m;
    }
    std::printf("%s: %d valid, %d invalid, %d sub-resolution grazes\n", GetParam().first.c_str(), tally.valid,
                tally.invalid, tally.grazes);
    EXPECT_GE(tally.valid, 1);
    EXPECT_GE(tally.invalid, 1);
}

INSTANTIATE_TEST_SUITE_P(
    Factory, FactoryAgreement,
    ::testing::Values(std::make_pair(std::string("factory_round_peg_8mm_loose.obj"),
                                     std::string("factory_round_hole_8mm_subdiv_3x.obj")),
                      std::make_pair(std::string("factory_rectangular_peg_8mm_loose_subdiv_3x.obj"),
                                     std::string("factory_rectangular_hole_8mm_subdiv_3x.obj"))),
    [](const auto &info) { return info.param.first.find("round") != std::string::npos ? "round8" : "rectangular8"; });
