// Issue 23: pegs of parts, on any axis (scenes/parts, scripts/make_part_scenes.py). A cap with a spigot on a side
// face, off its centre or not, and a hex-head bolt are planned from their meshes and the declared pegs alone: the
// fit is computed in the peg's frame and the hole's, the goal places the peg's tip in the hole and the part where
// that puts it, the rules take the part's mating shape from its peg, and GTO inserts it straight along the axis.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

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
    // which are off the pegs' (up to 150 um for the U): only a fit that moves the peg off that axis sees 0.4 mm.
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
        // The section fit is the designed gap, the non-convex ones too: their fit searches the translation.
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

namespace
{
    /** config/parts/NAME.yaml with `depth: DEPTH` on its action, written to a scratch file. */
    std::string withDepth(const std::string &name, const std::string &depth)
    {
        std::ifstream in(source("config/parts/" + name + ".yaml"));
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string key = "constraints: [shape_aligned]}";
        text.replace(text.find(key), key.size(), "constraints: [shape_aligned], depth: " + depth + "}");
        const std::string scene = "scene: ../../scenes/";
        text.replace(text.find(scene), scene.size(), "scene: " + source("scenes/"));
        const auto dir = std::filesystem::temp_directory_path() / "ompl_semantic_test_part_depth";
        std::filesystem::create_directories(dir);
        const std::string file = (dir / (name + "_" + depth + ".yaml")).string();
        std::ofstream(file) << text;
        return file;
    }

    double depthReached(const std::string &experiment, int &status)
    {
        const std::string out = ompl_semantic_test::runCli("plan " + experiment + " --json --time 20 --out " +
                                                               std::filesystem::path(experiment).parent_path().string(),
                                                           status);
        const auto at = out.find("\"depth_reached\":");
        return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 16));
    }
}  // namespace

TEST(PartPegs, TheDepthIsSeatedFullOrGivenAndPlanSaysWhereItGot)
{
    // The cap's shoulder stops it 20 mm in (its spigot's length), 5 mm short of the hole's floor; the bolt's head
    // stops on the plate with its shank through the 12 mm plate.
    int status = -1;
    EXPECT_NEAR(depthReached(withDepth("cap_circle_offset", "seated"), status), 19.9e-3, 0.11e-3);
    EXPECT_EQ(status, 0);
    EXPECT_NEAR(depthReached(withDepth("cap_circle_offset", "0.012"), status), 12e-3, 0.11e-3);
    EXPECT_EQ(status, 0);
    EXPECT_NEAR(depthReached(withDepth("bolt", "seated"), status), 19.9e-3, 0.11e-3);
    EXPECT_EQ(status, 0);
    // Past the shoulder: a located error that says what stops the part.
    const std::string err = ompl_semantic_test::runCli("plan " + withDepth("cap_circle_offset", "0.03"), status, "&1");
    EXPECT_EQ(status, 2) << err;
    EXPECT_THAT(err, HasSubstr(":6:109: action 'insert_cap': 'depth' 30.000 mm lies past what stops cap in HOLE: the "
                               "part's shoulder against the socket's face at 20.000 mm"));
}

TEST(PartPegs, DetectedPegsAreTheDeclaredOnes)
{
    // `pegs: detect` on each part's mesh finds the peg its scene declares: the same tip, axis, section and length.
    for (const std::string name : {"cap_circle_offset", "cap_u", "cap_arrow", "bolt"})
    {
        SCOPED_TRACE(name);
        const std::string dir = source("scenes/parts/" + name);
        std::ifstream in(dir + "/scene.yaml");
        std::string text, line;
        bool skipping = false;
        while (std::getline(in, line))
        {
            if (skipping && line.find("- {name:") != std::string::npos)
                continue;  // the declared peg's entry
            skipping = false;
            for (const std::string mesh : {"socket.obj", "cap.obj", "plate.obj", "support.obj", "bolt.obj"})
                if (const auto at = line.find("file: " + mesh); at != std::string::npos)
                    line.replace(at, 6 + mesh.size(), "file: " + dir + "/" + mesh);
            if (line.find("pegs:") != std::string::npos)
            {
                line = line.substr(0, line.find("pegs:")) + "pegs: detect";
                skipping = true;
            }
            text += line + "\n";
        }
        const auto tmp = std::filesystem::temp_directory_path() / ("ompl_semantic_test_detect_" + name + ".yaml");
        std::ofstream(tmp) << text;
        const Scene detected = loadScene(tmp.string());
        const Scene declared = loadScene(dir + "/scene.yaml");
        const std::string part = name == "bolt" ? "bolt" : "cap";
        const RigidBody &a = *detected.body(part), &b = *declared.body(part);
        ASSERT_EQ(a.pegs.size(), 1u) << text;
        ASSERT_EQ(b.pegs.size(), 1u);
        EXPECT_LT((a.pegs[0].tip - b.pegs[0].tip).norm(), 1e-5);
        EXPECT_LT((a.pegs[0].direction - b.pegs[0].direction).norm(), 1e-9);
        EXPECT_NEAR(a.pegs[0].length, b.pegs[0].length, 1e-5);
        EXPECT_NEAR(a.pegs[0].section.minWidth(), b.pegs[0].section.minWidth(), 1e-5);
        EXPECT_EQ(a.pegs[0].shoulder, b.pegs[0].shoulder);
        std::filesystem::remove(tmp);
    }
}
