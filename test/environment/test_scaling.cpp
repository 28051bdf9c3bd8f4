// The environment model of a board grows linearly with its holes (issue 15, "a model that scales"): counts,
// not timings. Boards come from scripts/make_board.py, which keeps the octree's finest cell at 3.9 mm.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <unistd.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

#include "TestUtil.h"
#include "ompl_semantic/environment/CollisionWorld.h"
#include "ompl_semantic/environment/Environment.h"

using namespace ompl_semantic;

namespace
{
    /** The environment of the generated board of \a holes holes, built once per process. */
    const Environment &board(int holes)
    {
        // One scratch directory per process, removed at exit.
        static const struct Scratch
        {
            std::filesystem::path path =
                std::filesystem::path(::testing::TempDir()) / ("ompl_semantic_boards_" + std::to_string(::getpid()));
            ~Scratch()
            {
                std::error_code ignored;
                std::filesystem::remove_all(path, ignored);
            }
        } scratch;
        const std::filesystem::path &dir = scratch.path;
        const std::filesystem::path scene = dir / ("board_" + std::to_string(holes) + ".yaml");
        if (!std::filesystem::exists(scene))
        {
            const std::string cmd = "python3 '" + std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/scripts/make_board.py' " +
                                    std::to_string(holes) + " '" + dir.string() + "' > /dev/null";
            EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
        }
        return ompl_semantic_test::cachedEnvironment(scene.string());
    }

    std::size_t holePlaces(const Scene &s)
    {
        return static_cast<std::size_t>(
            std::count_if(s.places.begin(), s.places.end(), [](const Place &p) { return p.kind == Place::Kind::Hole; }));
    }
}  // namespace

TEST(BoardScaling, CountsGrowLinearlyWithTheHoles)
{
    // Four times the holes at the same finest cell: at most 4.5 times the cells, exactly four times the places
    // and borders; the topological graph is the paper's (every pair of borders of a place is an arc), so P1's
    // arcs are the one quadratic part, and they are counted, not stored, by the path search.
    const Environment &small = board(16), &large = board(64);
    const FreeSpace &a = small.freeSpace(), &b = large.freeSpace();
    ASSERT_EQ(holePlaces(small.scene()), 16u);
    ASSERT_EQ(holePlaces(large.scene()), 64u);
    EXPECT_EQ(a.borders().size(), 16u);
    EXPECT_EQ(b.borders().size(), 64u);
    EXPECT_LE(static_cast<double>(b.cells().size()) / static_cast<double>(a.cells().size()), 4.5)
        << a.cells().size() << " cells with 16 holes, " << b.cells().size() << " with 64";
    // Each hole is refined where it is: no hole place of the large board has more cells than the largest of
    // the small board's by more than the octree's offset to the holes can explain.
    std::size_t maxSmall = 0, maxLarge = 0;
    for (std::size_t i = 1; i < small.scene().places.size(); ++i)
        maxSmall = std::max(maxSmall, a.placeCells(static_cast<int>(i)).size());
    for (std::size_t i = 1; i < large.scene().places.size(); ++i)
    {
        const std::size_t n = b.placeCells(static_cast<int>(i)).size();
        EXPECT_GT(n, 0u) << large.scene().places[i].name;
        maxLarge = std::max(maxLarge, n);
    }
    EXPECT_LE(maxLarge, 2 * maxSmall);
    // Clearances: one per (movable prism, hole), and FCL measures only where the section fits: the one hole.
    const auto measured = std::count_if(large.clearances().begin(), large.clearances().end(),
                                        [](const Clearance &c) { return c.measured >= 0.0; });
    EXPECT_EQ(large.clearances().size(), 64u);
    EXPECT_EQ(measured, 1);
}

TEST(BoardScaling, BlockMeshIsWatertight)
{
    // The top face is triangulated piecewise around 64 holes; T-junction splitting (through a vertex grid)
    // must join every piece.
    const RigidBody *block = board(64).scene().body("O1");
    ASSERT_NE(block, nullptr);
    EXPECT_TRUE(block->mesh.isWatertight());
}

TEST(BoardScaling, EveryHoleIsOneOpeningAway)
{
    // From above the board, the shortest topological path to each hole crosses P1 to its opening alone.
    const Environment &e = board(64);
    const FreeSpace &fs = e.freeSpace();
    const Scene &s = e.scene();
    const Eigen::Vector3d start(0.12, 0.1, 0.21);
    ASSERT_EQ(fs.placeAt(start), 0);
    for (std::size_t i = 1; i < s.places.size(); ++i)
    {
        SCOPED_TRACE(s.places[i].name);
        const auto path = fs.topologicalPath(start, 0, s.places[i].floorCenter(), static_cast<int>(i), [](int) { return 1.0; });
        ASSERT_EQ(path.size(), 1u);
        EXPECT_EQ(fs.borders()[path[0]].placeB, static_cast<int>(i));
        EXPECT_EQ(fs.placeAt(s.places[i].floorCenter() + 1e-3 * s.places[i].openingDirection()), static_cast<int>(i));
    }
}

TEST(BoardScaling, CellStatesAgreeWithTheWholeModel)
{
    // The octree asks FCL about the triangles near each cell only; every cell's state must be the one a test
    // against each body's whole model gives (surface touched: mixed; else centre inside a solid: occupied).
    const Environment &e = board(16);
    const Scene &s = e.scene();
    const auto bodies = makeSceneBodies(s);
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
    for (const auto &cb : bodies)
    {
        objects.push_back(std::make_unique<fcl::CollisionObjectd>(cb->geometry, cb->pose.linear(), cb->pose.translation()));
        objects.back()->computeAABB();
    }
    std::size_t checked = 0;
    for (const Cell &c : e.freeSpace().cells())
    {
        const Eigen::Vector3d size = c.box.sizes(), center = c.box.center();
        fcl::CollisionObjectd box(std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z()), Eigen::Matrix3d::Identity(),
                                  center);
        box.computeAABB();
        Cell::State expected = Cell::State::Free;
        for (const auto &o : objects)
        {
            if (!box.getAABB().overlap(o->getAABB()))
                continue;
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            if (fcl::collide(o.get(), &box, request, result) > 0)
                expected = Cell::State::Mixed;
        }
        if (expected == Cell::State::Free)
            for (const auto &cb : bodies)
                if (cb->inside->contains(cb->inversePose * center))
                    expected = Cell::State::Occupied;
        ASSERT_EQ(static_cast<int>(c.state), static_cast<int>(expected))
            << "cell at " << center.transpose() << ", depth " << c.depth;
        ++checked;
    }
    EXPECT_GT(checked, 10000u);
}
