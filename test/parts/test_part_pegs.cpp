// Issue 23: pegs of parts, on any axis (scenes/parts, scripts/make_part_scenes.py). A cap with a spigot on a side
// face, off its centre or not, and a hex-head bolt are planned from their meshes and the declared pegs alone: the
// fit is computed in the peg's frame and the hole's, the goal places the peg's tip in the hole and the part where
// that puts it, the rules take the part's mating shape from its peg, and GTO inserts it straight along the axis.
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "../planners/CliTestUtil.h"
#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/setup/QuerySetup.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

using namespace ompl_semantic;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using ::testing::HasSubstr;

namespace
{
    std::string source(const std::string &rel)
    {
        return std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/" + rel;
    }

    struct Part
    {
        const char *name, *object, *place;
        double gap;  ///< designed radial gap of the sections (scripts/make_part_scenes.py), metres
    };
    // The circles' facets leave 0.3991 of the 0.4 mm; the non-convex holes are centred on their area centroids,
    // which are off the pegs' (up to 150 um for the U): the centred fit sees less room there.
    const Part kParts[] = {{"cap_circle", "cap", "HOLE", 0.3991e-3},        {"cap_circle_offset", "cap", "HOLE", 0.3991e-3},
                           {"cap_cross", "cap", "HOLE", 0.4e-3},            {"cap_key", "cap", "HOLE", 0.4e-3},
                           {"cap_u", "cap", "HOLE", 0.4e-3},                {"cap_arrow", "cap", "HOLE", 0.4e-3},
                           {"bolt", "bolt", "BORE", 0.1996e-3}};
}  // namespace

TEST(PartPegs, TheFitOfAPegIsTakenInItsOwnFrameWhateverItsAxis)
{
    for (const Part &p : kParts)
    {
        SCOPED_TRACE(p.name);
        const auto setup = makeQuerySetup(source("config/parts/" + std::string(p.name) + ".yaml"));
        const Environment &env = *setup->getEnvironment();
        const RigidBody &part = *env.scene().body(p.object);
        ASSERT_EQ(part.pegs.size(), 1u);
        EXPECT_FALSE(part.section) << "a part with pegs is not a prism itself";
        EXPECT_TRUE(part.pegs[0].shoulder) << part.pegs[0].summary;
        const Clearance *c = env.clearance(p.object, p.place);
        ASSERT_NE(c, nullptr);
        EXPECT_TRUE(c->sameShape);
        // The section fit: at most the designed gap, and for the circles that gap to a micrometre.
        EXPECT_GT(c->section, 0.5 * p.gap);
        EXPECT_LE(c->section, p.gap + 1e-6);
        if (std::string(p.name).find("circle") != std::string::npos || std::string(p.name) == "bolt")
            EXPECT_NEAR(c->section, p.gap, 1e-6);
        // FCL at the inserted pose (the peg half in, the part placed where the peg puts it) agrees with the fit.
        EXPECT_GT(c->measured, 0.9 * c->section);
        EXPECT_LE(c->measured, p.gap + 1e-6);
    }
}

TEST(PartPegs, GtoInsertsEachPartStraightAlongTheHolesAxis)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    for (const Part &p : kParts)
    {
        SCOPED_TRACE(p.name);
        const auto setup = makeQuerySetup(source("config/parts/" + std::string(p.name) + ".yaml"));
        const auto &q = *setup->getQuery();
        ASSERT_EQ(q.candidates.front().place, p.place) << "the rules found the hole by the peg's shape";
        auto planner = std::static_pointer_cast<MultiLevelPlanner>(setup->allocateStrategy("GTO"));
        planner->setProblemDefinition(setup->getQuery());
        planner->setup();
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(20.0));
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
        std::string report;
        for (const auto &l : planner->stepReports())
            report += l + "\n";
        EXPECT_THAT(report, HasSubstr("straight insertion into " + std::string(p.place))) << report;
        const Environment &env = *setup->getEnvironment();
        const auto &path = *q.getSolutionPath()->as<og::PathGeometric>();
        EXPECT_TRUE(revalidatePath(env, q.object, path, env.motionResolution() / 10).valid);
        // The peg's tip ends inside the hole, and the part's face short of the socket's.
        const RigidBody &part = *env.scene().body(p.object);
        const Place &hole = *env.scene().place(p.place);
        const Eigen::Isometry3d end = stateToPose(path.getState(path.getStateCount() - 1));
        const double depth = (end * part.pegs[0].tip - hole.openingCenter()).dot(-hole.openingDirection());
        EXPECT_GT(depth, 0.4 * part.pegs[0].length);
        EXPECT_LT(depth, part.pegs[0].length);
    }
}

TEST(PartPegs, TheRulesTakeThePartsMatingShapeFromItsPeg)
{
    int status = -1;
    const std::string out =
        ompl_semantic_test::runCli("query " + source("config/parts/cap_circle_offset.yaml") +
                                       " --ask 'mating_shape(cap, ?s)' --ask 'has_peg(cap, ?g)' --ask 'peg_length(cap_spigot, ?l)'",
                                   status);
    EXPECT_EQ(status, 0) << out;
    EXPECT_THAT(out, HasSubstr("?s = cylinder"));
    EXPECT_THAT(out, HasSubstr("?g = cap_spigot"));
    EXPECT_THAT(out, HasSubstr("?l = 0.02"));
}

TEST(PartPegs, CheckListsThePegsOfEachPart)
{
    int status = -1;
    const std::string out = ompl_semantic_test::runCli("check " + source("scenes/parts/bolt/scene.yaml"), status);
    EXPECT_EQ(status, 0) << out;
    EXPECT_THAT(out, HasSubstr("bolt peg shank: declared and verified, axis (0, 0, -1)"));
    EXPECT_THAT(out, HasSubstr("on a shoulder"));
}
