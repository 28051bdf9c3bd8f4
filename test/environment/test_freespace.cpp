// The free-space model: octree cells, places, borders and the topological graph (FreeSpace.h).
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "TestUtil.h"
#include "ompl_semantic/environment/CollisionWorld.h"
#include "ompl_semantic/environment/Environment.h"

using namespace ompl_semantic;
using ompl_semantic_test::ScratchDir;

namespace
{
    const Environment &env(const std::string &path)
    {
        return ompl_semantic_test::cachedEnvironment(path);
    }

    int placeIndex(const Scene &s, const std::string &name)
    {
        for (std::size_t i = 0; i < s.places.size(); ++i)
            if (s.places[i].name == name)
                return static_cast<int>(i);
        return -1;
    }

    double unitCost(int)
    {
        return 1.0;
    }

    // Written next to nothing: the scene has no mesh files, so its folder does not matter.
    const char *kRegionScene = R"(name: pen_with_region
units: metres
workspace: {min: [-0.15, -0.15, 0.0], max: [0.15, 0.15, 0.3]}
default_place: {name: P1, complexity: free}
free_space: {octree_depth: 5}
bodies:
  - name: penbox1
    class: Penbox
    mobility: fixed
    geometry:
      type: block
      size: [0.04, 0.04, 0.11]
      holes:
        - {name: slot, section: {shape: circle, radius: 0.00515, segments: 32}, at: [0, 0], depth: 0.1}
    pose: {position: [0.0, 0.0, 0.055]}
  - name: pen1
    class: Pen
    mobility: movable
    geometry: {type: tipped_cylinder, radius: 0.005, length: 0.14, tip_length: 0.015, segments: 32}
    pose:
      position: [0.09, -0.07, 0.2]
      orientation: [0.8660254037844387, 0.35355339059327373, 0.35355339059327373, 0.0]
places:
  - {name: P2, hole: {body: penbox1, hole: slot}, complexity: narrow}
  - name: P9
    region: {type: box, size: [0.05, 0.04, 0.06], pose: {position: [-0.08, 0.08, 0.2]}}
    complexity: free
)";
}  // namespace

class ShippedFreeSpace : public ::testing::TestWithParam<std::string>
{
protected:
    const Environment &environment() const
    {
        return env(ompl_semantic_test::sourceDir() + "/scenes/" + GetParam() + "/scene.yaml");
    }
};

TEST_P(ShippedFreeSpace, CellLabelsFollowThePlaces)
{
    const Environment &e = environment();
    const Scene &s = e.scene();
    const FreeSpace &fs = e.freeSpace();
    std::vector<PointInMesh> solids;
    for (const auto &b : s.bodies)
        solids.emplace_back(b.mesh);
    std::vector<std::size_t> perPlace(s.places.size(), 0);
    std::size_t freeCells = 0;
    for (const Cell &c : fs.cells())
    {
        EXPECT_TRUE(s.workspace.contains(c.box));
        EXPECT_LE(c.depth, fs.maxDepth());
        if (c.state != Cell::State::Free)
        {
            EXPECT_EQ(c.place, -1);
            continue;
        }
        ++freeCells;
        ASSERT_GE(c.place, 0);
        ASSERT_LT(c.place, static_cast<int>(s.places.size()));
        ++perPlace[c.place];
        const Eigen::Vector3d centre = c.box.center();
        const Place &p = s.places[c.place];
        if (p.kind == Place::Kind::Hole)
            EXPECT_TRUE(p.contains(centre)) << p.name << " cell centre " << centre.transpose();
        else
            for (const auto &q : s.places)
                EXPECT_FALSE(q.contains(centre)) << "P1 cell centre " << centre.transpose() << " is in " << q.name;
        for (std::size_t b = 0; b < s.bodies.size(); ++b)
            ASSERT_FALSE(solids[b].contains(s.bodies[b].pose.inverse() * centre))
                << "free cell centre " << centre.transpose() << " inside " << s.bodies[b].name;
    }
    EXPECT_GT(freeCells, 100u);
    EXPECT_GT(fs.count(Cell::State::Mixed), 0u);
    EXPECT_EQ(fs.count(Cell::State::Free) + fs.count(Cell::State::Mixed) + fs.count(Cell::State::Occupied),
              fs.cells().size());
    for (std::size_t i = 0; i < s.places.size(); ++i)
    {
        SCOPED_TRACE(s.places[i].name);
        EXPECT_GT(perPlace[i], 0u);
        EXPECT_EQ(fs.placeCells(static_cast<int>(i)).size(), perPlace[i]);
        if (s.places[i].kind == Place::Kind::Hole)
        {
            // The free cells fill part of the hole and never more than the hole.
            EXPECT_LE(fs.placeVolume(static_cast<int>(i)), s.places[i].regionVolume() * (1 + 1e-9));
            EXPECT_GT(fs.placeVolume(static_cast<int>(i)), 0.1 * s.places[i].regionVolume());
        }
    }
    // Cell volumes add up to the workspace.
    double volume = 0;
    for (const Cell &c : fs.cells())
        volume += c.box.volume();
    EXPECT_NEAR(volume, s.workspace.volume(), 1e-9 * s.workspace.volume());
}

TEST_P(ShippedFreeSpace, OpeningBorders)
{
    const Environment &e = environment();
    const Scene &s = e.scene();
    const FreeSpace &fs = e.freeSpace();
    const std::size_t holes = s.places.size() - 1;
    EXPECT_EQ(fs.borders().size(), holes);
    std::set<int> seen;
    for (const Border &b : fs.borders())
    {
        SCOPED_TRACE(b.name);
        EXPECT_TRUE(b.opening);
        EXPECT_EQ(b.placeA, 0);
        ASSERT_GT(b.placeB, 0);
        const Place &p = s.places[b.placeB];
        EXPECT_EQ(p.kind, Place::Kind::Hole);
        EXPECT_TRUE(seen.insert(b.placeB).second);
        EXPECT_TRUE(b.center.isApprox(p.openingCenter(), 1e-12)) << b.center.transpose();
        EXPECT_TRUE(b.normal.isApprox(-p.openingDirection(), 1e-12)) << b.normal.transpose();
        EXPECT_NEAR(b.normal.norm(), 1.0, 1e-12);
        EXPECT_EQ(b.body, p.body);
        EXPECT_NEAR(b.extent, p.section->circumradius(), 1e-12);
        EXPECT_EQ(b.name, "B_" + s.places[0].name + "_" + p.name);
        // Just inside the opening is the hole place; just outside is P1.
        EXPECT_EQ(fs.placeAt(b.center + 1e-4 * b.normal), b.placeB);
        EXPECT_EQ(fs.placeAt(b.center - 1e-4 * b.normal), 0);
        EXPECT_THAT(fs.bordersOf(b.placeB), ::testing::ElementsAre(&b - fs.borders().data()));
    }
    EXPECT_EQ(fs.bordersOf(0).size(), holes);
    // P1 arcs join every pair of openings.
    EXPECT_EQ(fs.edges().size(), holes * (holes - 1) / 2);
}

TEST_P(ShippedFreeSpace, TopologicalPathToEachHole)
{
    const Environment &e = environment();
    const Scene &s = e.scene();
    const FreeSpace &fs = e.freeSpace();
    const Eigen::Vector3d start(0.1, 0.1, 0.25);
    ASSERT_EQ(fs.placeAt(start), 0);
    for (std::size_t i = 1; i < s.places.size(); ++i)
    {
        SCOPED_TRACE(s.places[i].name);
        const Place &p = s.places[i];
        const Eigen::Vector3d goal = p.floorCenter() + 0.001 * p.openingDirection();
        ASSERT_EQ(fs.placeAt(goal), static_cast<int>(i));
        const auto path = fs.topologicalPath(start, 0, goal, static_cast<int>(i), unitCost);
        ASSERT_EQ(path.size(), 1u);
        EXPECT_EQ(fs.borders()[path[0]].placeB, static_cast<int>(i));
        EXPECT_TRUE(fs.borders()[path[0]].opening);
        // The other way round.
        const auto back = fs.topologicalPath(goal, static_cast<int>(i), start, 0, unitCost);
        EXPECT_EQ(back, path);
    }
    EXPECT_THAT(fs.topologicalPath(start, 0, start, 0, unitCost), ::testing::ElementsAre(-1));
    if (s.places.size() > 2)
    {
        // Hole to hole: out through one opening, in through the other.
        const auto path = fs.topologicalPath(s.places[1].floorCenter(), 1, s.places[2].floorCenter(), 2, unitCost);
        ASSERT_EQ(path.size(), 2u);
        EXPECT_EQ(fs.borders()[path[0]].placeB, 1);
        EXPECT_EQ(fs.borders()[path[1]].placeB, 2);
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedFreeSpace, ::testing::Values("pen_penbox", "shape_sorter"));

TEST(FreeSpaceCounts, PlacesAndBorders)
{
    const Environment &p = env(ompl_semantic_test::penScene());
    EXPECT_EQ(p.scene().places.size(), 2u);
    EXPECT_EQ(p.freeSpace().borders().size(), 1u);
    EXPECT_EQ(p.freeSpace().maxDepth(), 8);
    const Environment &s = env(ompl_semantic_test::sorterScene());
    EXPECT_EQ(s.scene().places.size(), 5u);
    EXPECT_EQ(s.freeSpace().borders().size(), 4u);
    EXPECT_EQ(s.freeSpace().maxDepth(), 7);
    std::vector<std::string> names;
    for (const auto &pl : s.scene().places)
        names.push_back(pl.name);
    EXPECT_THAT(names, ::testing::ElementsAre("P1", "P2", "P3", "P4", "P5"));
    EXPECT_EQ(s.scene().place("P3")->hole, "hole_box");
    EXPECT_EQ(s.scene().place("P5")->shape, "triangular_prism");
}

TEST(FreeSpaceRegion, BoxRegionGetsABorderWithTheDefaultPlace)
{
    ScratchDir dir;
    const auto e = Environment::load(dir.write("scene.yaml", kRegionScene));
    const Scene &s = e->scene();
    const FreeSpace &fs = e->freeSpace();
    ASSERT_EQ(s.places.size(), 3u);
    const int p9 = placeIndex(s, "P9");
    const int p2 = placeIndex(s, "P2");
    ASSERT_EQ(p9, 2);
    const Place &region = s.places[p9];
    EXPECT_EQ(region.kind, Place::Kind::Box);
    EXPECT_NEAR(region.regionVolume(), 0.05 * 0.04 * 0.06, 1e-12);
    EXPECT_TRUE(region.contains(Eigen::Vector3d(-0.08, 0.08, 0.2)));
    EXPECT_FALSE(region.contains(Eigen::Vector3d(-0.08, 0.08, 0.24)));

    // Every free cell of P9 is inside the region; the region is covered by its cells exactly (it is free space).
    for (int i : fs.placeCells(p9))
        EXPECT_TRUE(region.contains(fs.cells()[i].box.center()));
    // Labelled by cell centre at 9.4 mm resolution: within half a finest cell of each face.
    EXPECT_GT(fs.placeVolume(p9), 0.5 * region.regionVolume());
    EXPECT_LT(fs.placeVolume(p9), 1.6 * region.regionVolume());
    for (const Cell &c : fs.cells())
        if (c.state == Cell::State::Free && c.place == 0)
            EXPECT_FALSE(region.contains(c.box.center()));

    ASSERT_EQ(fs.borders().size(), 2u);
    const Border *opening = nullptr, *derived = nullptr;
    for (const auto &b : fs.borders())
        (b.opening ? opening : derived) = &b;
    ASSERT_NE(opening, nullptr);
    ASSERT_NE(derived, nullptr);
    EXPECT_EQ(opening->placeB, p2);
    EXPECT_EQ(derived->placeA, 0);
    EXPECT_EQ(derived->placeB, p9);
    EXPECT_EQ(derived->name, "B_P1_P9");
    EXPECT_FALSE(derived->opening);
    // The border surrounds the region: its centre is the region's, its extent reaches the region's faces.
    EXPECT_LT((derived->center - region.pose.translation()).norm(), 0.01) << derived->center.transpose();
    EXPECT_GT(derived->extent, 0.02);
    EXPECT_LT(derived->extent, 0.06);
    EXPECT_NEAR(derived->normal.norm(), 1.0, 1e-12);
    EXPECT_EQ(fs.bordersOf(p9).size(), 1u);
    EXPECT_EQ(fs.bordersOf(0).size(), 2u);
    EXPECT_EQ(fs.edges().size(), 1u);  // the two borders of P1

    // P9 -> P2: out of the region into P1, into the hole.
    const auto path = fs.topologicalPath(region.pose.translation(), p9, s.places[p2].floorCenter(), p2, unitCost);
    ASSERT_EQ(path.size(), 2u);
    EXPECT_EQ(&fs.borders()[path[0]], derived);
    EXPECT_EQ(&fs.borders()[path[1]], opening);
    // P1 -> P2: the one opening border.
    const auto direct =
        fs.topologicalPath(Eigen::Vector3d(0.1, 0.1, 0.1), 0, s.places[p2].floorCenter(), p2, unitCost);
    ASSERT_EQ(direct.size(), 1u);
    EXPECT_EQ(&fs.borders()[direct[0]], opening);
}

TEST(FreeSpaceRegion, DisconnectedPlacesHaveNoPath)
{
    // A region surrounded by another region: the inner one touches only the outer one; the default place
    // touches only the outer one too. A hole inside nothing else: fine. Here check that a place with no
    // borders at all (a region buried inside the block) yields an empty path.
    ScratchDir dir;
    std::string text = kRegionScene;
    text += "  - name: P8\n    region: {type: box, size: [0.004, 0.004, 0.004], pose: {position: [0.0, -0.015, 0.03]}}\n";
    const auto e = Environment::load(dir.write("scene.yaml", text));
    const FreeSpace &fs = e->freeSpace();
    const int p8 = placeIndex(e->scene(), "P8");
    ASSERT_GT(p8, 0);
    EXPECT_TRUE(fs.placeCells(p8).empty());
    EXPECT_TRUE(fs.bordersOf(p8).empty());
    EXPECT_TRUE(fs.topologicalPath(Eigen::Vector3d(0.1, 0.1, 0.1), 0, Eigen::Vector3d(0.0, -0.015, 0.03), p8, unitCost)
                    .empty());
}
