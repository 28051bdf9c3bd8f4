// GTO's corridors: the face adjacency of a place's free cells, the lazy search over their centres, and the steps
// it makes in scenes where the key configuration is out of sight (behind a wall and under a roof, under a shelf).
#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "../environment/TestUtil.h"
#include "ompl_semantic/corridor/CellCorridor.h"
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

    const Environment &clutteredSorter()
    {
        return ompl_semantic_test::cachedEnvironment(source("scenes/generality/cluttered_sorter/scene.yaml"));
    }

    int placeIndex(const Scene &scene, const std::string &name)
    {
        for (std::size_t i = 0; i < scene.places.size(); ++i)
            if (scene.places[i].name == name)
                return static_cast<int>(i);
        return -1;
    }

    /** Two boxes share a patch of a face of positive area. */
    bool faceAdjacent(const Eigen::AlignedBox3d &a, const Eigen::AlignedBox3d &b)
    {
        const double eps = 1e-9;
        int touching = -1;
        for (int k = 0; k < 3; ++k)
            if (std::abs(a.max()[k] - b.min()[k]) < eps || std::abs(b.max()[k] - a.min()[k]) < eps)
                touching = k;
        if (touching < 0)
            return false;
        for (int k = 0; k < 3; ++k)
            if (k != touching && std::min(a.max()[k], b.max()[k]) - std::max(a.min()[k], b.min()[k]) <= eps)
                return false;
        return true;
    }

    struct Planned
    {
        ob::PlannerStatus status;
        std::shared_ptr<MultiLevelPlanner> planner;
        QuerySetupPtr setup;
    };

    Planned plan(const std::string &experimentFile, int action, bool corridor, double seconds, std::uint32_t seed = 1)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        Planned r;
        r.setup = makeQuerySetup(experimentFile, static_cast<std::size_t>(action), seed);
        r.planner = std::static_pointer_cast<MultiLevelPlanner>(r.setup->allocateStrategy("GTO"));
        r.planner->setCorridor(corridor);
        r.planner->setProblemDefinition(r.setup->getQuery());
        r.planner->setup();
        r.status = r.planner->solve(ob::timedPlannerTerminationCondition(seconds));
        return r;
    }

    std::string joined(const std::vector<std::string> &lines)
    {
        std::string s;
        for (const auto &l : lines)
            s += l + "\n";
        return s;
    }

    bool revalidated(const Planned &r)
    {
        const Environment &env = *r.setup->getEnvironment();
        const auto &path = *r.setup->getQuery()->getSolutionPath()->as<og::PathGeometric>();
        return revalidatePath(env, r.setup->getQuery()->object, path, env.motionResolution() / 10).valid;
    }

    std::string property(const Planned &r, const std::string &name)
    {
        const auto &p = r.planner->runProperties();
        const auto it = p.find(name);
        return it == p.end() ? "" : it->second;
    }
}  // namespace

TEST(Corridor, NeighboursAreExactlyTheFreeCellsOfThePlaceSharingAFacePatch)
{
    const Environment &env = clutteredSorter();
    const FreeSpace &fs = env.freeSpace();
    const int p1 = placeIndex(env.scene(), "P1");
    ASSERT_GE(p1, 0);
    const corridor::PlaceCellGraph graph(fs, env.scene().workspace, p1);
    const std::vector<int> &cells = graph.cells();
    ASSERT_GT(cells.size(), 1000u);
    // Every 60th cell against all of the place's (brute force), cells of every depth among them.
    std::set<int> depths;
    for (std::size_t i = 0; i < cells.size(); i += 60)
    {
        const int c = cells[i];
        depths.insert(fs.cells()[static_cast<std::size_t>(c)].depth);
        std::vector<int> expected;
        for (int d : cells)
            if (d != c && faceAdjacent(fs.cells()[static_cast<std::size_t>(c)].box, fs.cells()[static_cast<std::size_t>(d)].box))
                expected.push_back(d);
        EXPECT_EQ(graph.neighbours(c), expected) << "cell " << c;
        for (int d : graph.neighbours(c))
        {
            const auto back = graph.neighbours(d);
            EXPECT_TRUE(std::binary_search(back.begin(), back.end(), c)) << c << " - " << d;
        }
    }
    EXPECT_GE(depths.size(), 3u);
}

TEST(Corridor, SearchEndsEmptyWhenStoppedOrWhenNoCellCentreIsValid)
{
    const Environment &env = clutteredSorter();
    const FreeSpace &fs = env.freeSpace();
    const corridor::PlaceCellGraph graph(fs, env.scene().workspace, placeIndex(env.scene(), "P1"));
    corridor::CorridorRequest request;
    request.from = {0.2, -0.15, 0.08};
    request.to = {-0.09, -0.05, 0.1};
    request.segmentValid = [](const Eigen::Vector3d &, const Eigen::Vector3d &, bool) { return true; };
    request.pointValid = [](const Eigen::Vector3d &) { return true; };
    request.stop = [] { return true; };
    EXPECT_TRUE(corridor::findCorridor(fs, graph, request).empty());

    request.stop = [] { return false; };
    request.pointValid = [](const Eigen::Vector3d &) { return false; };
    corridor::CorridorStats stats;
    EXPECT_TRUE(corridor::findCorridor(fs, graph, request, &stats).empty());
    EXPECT_EQ(stats.segmentChecks, 0u);

    // Everything valid: one search, one straight segment after the shortcuts.
    request.pointValid = [](const Eigen::Vector3d &) { return true; };
    const auto line = corridor::findCorridor(fs, graph, request);
    ASSERT_EQ(line.size(), 2u);
    EXPECT_EQ(line.front(), request.from);
    EXPECT_EQ(line.back(), request.to);
}

TEST(Corridor, AWallOnTheWayIsGoneRoundThroughTheCellsNotThroughTheWall)
{
    // Segments through the wall's slab (x in [0.135, 0.145] below its top, z < 0.2) are invalid: the corridor
    // must go over it, and every one of its segments must be valid.
    const Environment &env = clutteredSorter();
    const FreeSpace &fs = env.freeSpace();
    const corridor::PlaceCellGraph graph(fs, env.scene().workspace, placeIndex(env.scene(), "P1"));
    auto crossesWall = [](const Eigen::Vector3d &a, const Eigen::Vector3d &b) {
        for (int k = 0; k <= 200; ++k)
        {
            const Eigen::Vector3d p = a + (b - a) * (k / 200.0);
            if (p.x() > 0.13 && p.x() < 0.15 && p.z() < 0.21)
                return true;
        }
        return false;
    };
    corridor::CorridorRequest request;
    request.from = {0.2, -0.15, 0.08};
    request.to = {-0.09, -0.05, 0.1};
    request.pointValid = [](const Eigen::Vector3d &) { return true; };
    request.segmentValid = [&](const Eigen::Vector3d &a, const Eigen::Vector3d &b, bool) { return !crossesWall(a, b); };
    request.stop = [] { return false; };
    corridor::CorridorStats stats;
    const auto points = corridor::findCorridor(fs, graph, request, &stats);
    ASSERT_GE(points.size(), 3u);
    EXPECT_GT(stats.searches, 1u);
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
        EXPECT_FALSE(crossesWall(points[i], points[i + 1]));
    const double highest = std::max_element(points.begin(), points.end(), [](const auto &a, const auto &b) {
                               return a.z() < b.z();
                           })->z();
    EXPECT_GT(highest, 0.21);
}

TEST(Corridor, GtoReachesAKeyConfigurationBehindAWallAndUnderARoofWithoutItsInnerPlanner)
{
    // The cuboid (1.5 % clearance) starts behind a wall; its hole is under a low roof.
    const Planned r = plan(source("config/generality/cluttered_sorter.yaml"), 2, true, 30.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << joined(r.planner->stepReports());
    EXPECT_THAT(r.planner->stepReports().front(), HasSubstr("through the free cells of P1"));
    EXPECT_EQ(property(r, "corridor steps INTEGER"), "1");
    EXPECT_EQ(property(r, "inner planner steps INTEGER"), "0");
    EXPECT_TRUE(revalidated(r));

}

TEST(Corridor, WithoutTheCorridorTheInnerPlannerTakesTheStep)
{
    const Planned r = plan(source("config/generality/cluttered_sorter.yaml"), 2, false, 60.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << joined(r.planner->stepReports());
    EXPECT_THAT(r.planner->stepReports().front(), HasSubstr("with RRTConnect"));
    EXPECT_EQ(property(r, "inner planner steps INTEGER"), "1");
    EXPECT_EQ(property(r, "corridor steps INTEGER"), "");
    EXPECT_TRUE(revalidated(r));
}

TEST(Corridor, APegLyingOnAShelfMovesToWhereItCanTurnBeforeTheCorridor)
{
    // It cannot stand up where it lies (its length is more than its height above the shelf).
    const Planned r = plan(source("config/generality/shelf_underside.yaml"), 0, true, 30.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << joined(r.planner->stepReports());
    EXPECT_THAT(r.planner->stepReports().front(), HasSubstr("moved to a free cell, turned there"));
    EXPECT_EQ(property(r, "inner planner steps INTEGER"), "0");
    EXPECT_TRUE(revalidated(r));
}

TEST(Corridor, APegLyingFlatInALowSlotMovesToWhereItCanTurnBeforeTheKeyConfiguration)
{
    // Not the shelf: a square peg 80 mm long lies flat on a table in a low slot (a ceiling 30 mm above the table)
    // and must be rolled by 45 degrees for a sideways hole whose section is turned so. It cannot roll where it lies
    // (its edges would dig into the table): it must first move to a free cell a few millimetres up (one of the
    // KeyMotions::turnCells nearest; measured: about the 30th) where it can, then slide out of the slot to the key
    // configuration in front of the hole.
    ompl_semantic_test::ScratchDir dir;
    dir.write("scene.yaml",
              "name: low_slot\nunits: metres\n"
              "workspace: {min: [-0.2, -0.15, 0.0], max: [0.2, 0.15, 0.2]}\n"
              "default_place: {name: P1, complexity: free}\nfree_space: {octree_depth: 7}\n"
              "bodies:\n"
              "  - name: table\n    class: Table\n    geometry: {type: box, size: [0.4, 0.3, 0.01]}\n"
              "    pose: {position: [0.0, 0.0, 0.005]}\n"
              "  - name: ceiling\n    class: Shelf\n    geometry: {type: box, size: [0.15, 0.3, 0.01]}\n"
              "    pose: {position: [-0.125, 0.0, 0.05]}\n"
              "  - name: block\n    class: HoleBlock\n    mobility: fixed\n"
              "    geometry: {type: block, size: [0.06, 0.06, 0.06], holes: [{name: h, section: {shape: rectangle, "
              "size: [0.0208, 0.0208], rotation: 0.7853981634}, at: [-0.01, 0.0], depth: 0.05}]}\n"
              "    pose: {position: [0.1, 0.0, 0.04], orientation: [0.7071067811865476, 0.0, -0.7071067811865476, 0.0]}\n"
              "  - name: peg\n    class: ShapedObject\n    mobility: movable\n"
              "    geometry: {type: box, size: [0.02, 0.02, 0.08]}\n"
              "    pose: {position: [-0.08, 0.0, 0.0205], orientation: [0.7071067811865476, 0.0, -0.7071067811865476, 0.0]}\n"
              "places:\n  - {name: P2, hole: {body: block, hole: h}}\n");
    const std::string exp = dir.write("exp.yaml", "scene: scene.yaml\n"
                                                  "actions: [{id: insert_peg, identity: insert, object: peg, reference: "
                                                  "block, constraints: [shape_aligned]}]\n");
    const Planned r = plan(exp, 0, true, 30.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << joined(r.planner->stepReports());
    EXPECT_THAT(r.planner->stepReports().front(), HasSubstr("moved to a free cell, turned there"))
        << joined(r.planner->stepReports());
    EXPECT_EQ(property(r, "inner planner steps INTEGER"), "0") << joined(r.planner->stepReports());
    EXPECT_TRUE(revalidated(r));
}
