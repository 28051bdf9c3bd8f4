// The generality suite of issue 12 (scenes/generality, config/generality): every scene loads, its
// environment model has the structure the scene was designed with (hole axes, the clearances the scene's
// comment states, the places the topological path crosses and which of them are narrow), and every action
// of its experiment file becomes a query. No planning here: the campaigns measure that.
//
// The expectations below are the design of each scene, written down a second time and independently of the
// code under test (the numbers come from the scene's comment, not from running the loader). A scene added to
// scenes/generality without an entry here fails SuiteHasAnExpectationForEveryScene.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "ompl_semantic/query/QueryConstructor.h"

using namespace ompl_semantic;
namespace ob = ompl::base;

namespace
{
    const double kPi = 3.14159265358979323846;

    /** A fit the scene was designed with: \a body centred and aligned in hole place \a place has radial
        clearance relative * width, width being the body's smallest cross-section width. */
    struct Fit
    {
        std::string body, place;
        double relative;
        double width;
    };

    struct ActionExpectation
    {
        std::string id;
        std::string goalPlace;
        /** Places from the start to the goal, in the order the topological path crosses them. */
        std::vector<std::string> places;
        /** How many of them the rules call narrow. */
        int narrow;
        /** A defect of the current code that refuses this action although issue 12 says it must work: a regex
            of the message. The test then asserts that the refusal still happens, and fails once it does not,
            so the entry is removed when the fix lands (and the full checks run). Empty: must construct. */
        std::string knownDefect;
    };

    struct SceneExpectation
    {
        std::string name;
        /** Designed world opening direction of every hole place. */
        std::map<std::string, Eigen::Vector3d> openings;
        std::vector<Fit> fits;
        std::vector<ActionExpectation> actions;
        /** Fits whose FCL-measured gap at the inserted pose the current code gets wrong (issue 12: the
            inserted pose ignores the section's rotation): asserted to be wrong until the fix. */
        std::set<std::string> knownMeasuredDefects;
        /** What makes the scene what it is beyond holes, clearances and paths (the rod's aspect ratio, the hole's
            depth, ...), checked on the same environment; may be empty. */
        std::function<void()> property;
    };

    void longThinRodIsAtLeastFifteenTimesItsWidth();
    void deepHoleIsTenTimesAsDeepAsWide();
    void cornerHoleIsNearTheWorkspaceBoundary();
    void otherMovableBodiesAreObstacles();
    void enclosureStartIsInsideTheRoomAndTheWindowIsItsOnlyWayOut();

    Eigen::Vector3d v(double x, double y, double z)
    {
        return Eigen::Vector3d(x, y, z).normalized();
    }
    const Eigen::Vector3d kUp(0, 0, 1);

    /** Width of an n-gon of circumradius r (n even: twice the apothem; a 32-gon cylinder's width). */
    double evenWidth(double r, int n)
    {
        return 2.0 * r * std::cos(kPi / n);
    }

    const std::vector<SceneExpectation> &expectations()
    {
        static const std::vector<SceneExpectation> all = {
            {"plate_chamber",
             {{"H_PLATE", kUp}, {"H_GOAL", kUp}},
             {{"peg", "H_PLATE", 0.10, 0.02}, {"peg", "H_GOAL", 0.02, 0.02}},
             {{"insert_peg", "H_GOAL", {"P1", "H_PLATE", "CHAMBER", "H_GOAL"}, 2, ""}},
             {}},
            {"three_plates",
             {{"H_TOP", kUp}, {"H_MID", kUp}, {"H_GOAL", kUp}},
             {{"peg", "H_TOP", 0.08, evenWidth(0.008, 32)},
              {"peg", "H_MID", 0.05, evenWidth(0.008, 32)},
              {"peg", "H_GOAL", 0.03, evenWidth(0.008, 32)}},
             {{"insert_peg", "H_GOAL", {"P1", "H_TOP", "C1", "H_MID", "C2", "H_GOAL"}, 3, ""}},
             {}},
            {"rotated_12gon",
             {{"P2", kUp}},
             {{"p12", "P2", 0.012, evenWidth(0.012, 12)}},
             {{"insert_p12", "P2", {"P1", "P2"}, 1, ""}},
             {}},
            {"rotated_sections",
             {{"P_TRI", kUp}, {"P_RECT", kUp}, {"P_HEX", kUp}, {"P_POLY", kUp}},
             {{"tri", "P_TRI", 0.06, 0.024},
              {"rect", "P_RECT", 0.015, 0.016},
              {"hex", "P_HEX", 0.04, evenWidth(0.012, 6)},
              // 3 % as offset, 2.948 % once each polygon is centred on its own area centroid (the loader's
              // convention; the two centroids are 16.4 um apart), computed outside the library.
              {"poly", "P_POLY", 0.029478, 0.0240333}},
             {{"insert_tri", "P_TRI", {"P1", "P_TRI"}, 1, ""},
              {"insert_rect", "P_RECT", {"P1", "P_RECT"}, 1, ""},
              {"insert_hex", "P_HEX", {"P1", "P_HEX"}, 1, ""},
              {"insert_poly", "P_POLY", {"P1", "P_POLY"}, 1, ""}},
             {}},
            {"cluttered_sorter",
             {{"P2", kUp}, {"P3", kUp}, {"P4", kUp}, {"P5", kUp}},
             {{"O2", "P2", 0.03, evenWidth(0.015, 32)},
              {"O3", "P5", 0.06, 0.027},
              {"O4", "P3", 0.015, 0.02},
              {"O5", "P4", 0.08, 0.017 * (1.0 + std::cos(kPi / 5))}},
             {{"insert_o2", "P2", {"P1", "P2"}, 1, ""},
              {"insert_o3", "P5", {"P1", "P5"}, 1, ""},
              {"insert_o4", "P3", {"P1", "P3"}, 1, ""},
              {"insert_o5", "P4", {"P1", "P4"}, 1, ""}},
             {}},
            {"tilted_holes",
             {{"H_A", v(std::sin(35 * kPi / 180), 0, std::cos(35 * kPi / 180))},
              {"H_B", v(-std::sin(55 * kPi / 180) / std::sqrt(2.0), -std::sin(55 * kPi / 180) / std::sqrt(2.0),
                        std::cos(55 * kPi / 180))}},
             {{"box_peg", "H_A", 0.055, 0.02}, {"cyl_peg", "H_B", 0.07, evenWidth(0.01, 32)}},
             {{"insert_box_peg", "H_A", {"P1", "H_A"}, 1, ""}, {"insert_cyl_peg", "H_B", {"P1", "H_B"}, 1, ""}},
             {}},
            {"sideways_hole",
             {{"SLOT", v(-1, 0, 0)}},
             {{"peg", "SLOT", 0.01, 0.016}},
             {{"insert_peg", "SLOT", {"P1", "SLOT"}, 1, ""}},
             {}},
            {"shelf_underside",
             {{"H_UP", v(0, 0, -1)}},
             {{"tri", "H_UP", 0.04, 0.021}},
             {{"insert_tri", "H_UP", {"P1", "H_UP"}, 1, ""}},
             {}},
            {"enclosure_window",
             {{"WINDOW", v(1, 0, 0)}, {"H_GOAL", kUp}},
             {{"hex", "H_GOAL", 0.09, evenWidth(0.012, 6)}},
             {{"insert_hex", "H_GOAL", {"ROOM", "WINDOW", "P1", "H_GOAL"}, 1, ""}},
             {},
             enclosureStartIsInsideTheRoomAndTheWindowIsItsOnlyWayOut},
            {"several_movables",
             {{"H_CYL", kUp}, {"H_SQ", kUp}, {"H_HEX", kUp}},
             {{"cyl", "H_CYL", 0.015, evenWidth(0.01, 32)},
              {"sq", "H_SQ", 0.04, 0.02},
              {"hex", "H_HEX", 0.06, evenWidth(0.012, 6)}},
             {{"insert_cyl", "H_CYL", {"P1", "H_CYL"}, 1, ""},
              {"insert_sq", "H_SQ", {"P1", "H_SQ"}, 1, ""},
              {"insert_hex", "H_HEX", {"P1", "H_HEX"}, 1, ""}},
             {},
             otherMovableBodiesAreObstacles},
            {"long_thin",
             {{"BORE", kUp}},
             {{"rod", "BORE", 0.05, evenWidth(0.003, 16)}},
             {{"insert_rod", "BORE", {"P1", "BORE"}, 1, ""}},
             {},
             longThinRodIsAtLeastFifteenTimesItsWidth},
            {"workspace_boundary",
             {{"H_CORNER", kUp}},
             {{"pent", "H_CORNER", 0.02, 0.01 * (1.0 + std::cos(kPi / 5))}},
             {{"insert_pent", "H_CORNER", {"P1", "H_CORNER"}, 1, ""}},
             {},
             cornerHoleIsNearTheWorkspaceBoundary},
            {"deep_hole",
             {{"SHAFT", kUp}},
             {{"bar", "SHAFT", 0.03, 0.01}},
             {{"insert_bar", "SHAFT", {"P1", "SHAFT"}, 1, ""}},
             {},
             deepHoleIsTenTimesAsDeepAsWide},
            {"nonconvex_sections",
             {{"P_CROSS", kUp}, {"P_KEY", kUp}, {"P_U", v(1, 0, 0)}},
             // Every peg 0.2 mm smaller than its hole on each side; widths are the thinnest parts (the cross's
             // arms, the key's tab, the U's arms). The key's circles are 31-sided and the U's centroids 74.6 um
             // apart: centred, their gaps are 0.11679 and 0.12545 mm; the fit moves the peg off the centroids'
             // axis (issue 23), to 0.19345 mm (87.1 um along the key's tab) and 0.20000 mm (74.6 um), as a
             // search over roll and translation outside the library finds from the outlines of
             // scripts/make_nonconvex_parts.py.
             {{"cross_peg", "P_CROSS", 0.0002 / 0.006, 0.006},
              {"key_peg", "P_KEY", 0.00019345 / 0.0036, 0.0036},
              {"u_peg", "P_U", 0.0002 / 0.0046, 0.0046}},
             {{"insert_cross", "P_CROSS", {"P1", "P_CROSS"}, 1, ""},
              {"insert_key", "P_KEY", {"P1", "P_KEY"}, 1, ""},
              {"insert_u", "P_U", {"P1", "P_U"}, 1, ""}},
             {}},
        };
        return all;
    }

    std::string source(const std::string &rel)
    {
        return std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/" + rel;
    }

    /** Each scene's environment, built once per process: the octree is most of a test's time, and several
        tests read the same scene. */
    std::shared_ptr<const Environment> environment(const std::string &path)
    {
        static std::map<std::string, std::shared_ptr<const Environment>> cache;
        auto &env = cache[std::filesystem::weakly_canonical(path).string()];
        if (!env)
            env = Environment::load(path);
        return env;
    }

    int placeIndex(const Scene &scene, const std::string &name)
    {
        for (std::size_t i = 0; i < scene.places.size(); ++i)
            if (scene.places[i].name == name)
                return static_cast<int>(i);
        return -1;
    }

    /** The places a topological path crosses, from the start place, following each border to its other side. */
    std::vector<std::string> crossedPlaces(const Environment &env, const PathPlanningQuery &q)
    {
        const auto &scene = env.scene();
        std::vector<std::string> out = {scene.places[q.startPlaceIndex].name};
        int at = q.startPlaceIndex;
        for (int b : q.topologicalPath)
        {
            if (b < 0)
                continue;
            const Border &border = env.freeSpace().borders()[b];
            if (border.placeA == at)
                at = border.placeB;
            else if (border.placeB == at)
                at = border.placeA;
            else
                return out; // not a chain: the comparison with the design fails
            out.push_back(scene.places[at].name);
        }
        return out;
    }

    class GeneralityScene : public ::testing::TestWithParam<std::size_t>
    {
    protected:
        static void SetUpTestSuite() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
        const SceneExpectation &expect() const { return expectations()[GetParam()]; }
        std::string scenePath() const { return source("scenes/generality/" + expect().name + "/scene.yaml"); }
        std::string experimentPath() const { return source("config/generality/" + expect().name + ".yaml"); }
    };
} // namespace

TEST(GeneralitySuite, SuiteHasAnExpectationForEveryScene)
{
    std::set<std::string> onDisk, expected;
    for (const auto &e : std::filesystem::directory_iterator(source("scenes/generality")))
        if (e.is_directory())
            onDisk.insert(e.path().filename().string());
    for (const auto &s : expectations())
    {
        expected.insert(s.name);
        EXPECT_TRUE(std::filesystem::exists(source("config/generality/" + s.name + ".yaml"))) << s.name;
    }
    EXPECT_EQ(onDisk, expected);
    EXPECT_GE(expected.size(), 12u);
}

namespace
{
    void checkHoleAxesAndClearances(const SceneExpectation &expect, const std::string &scenePath)
    {
        const auto env = environment(scenePath);
        const Scene &scene = env->scene();
        for (const auto &[place, opening] : expect.openings)
        {
            const Place *p = scene.place(place);
            ASSERT_NE(p, nullptr) << place;
            ASSERT_EQ(p->kind, Place::Kind::Hole) << place;
            EXPECT_LT((p->openingDirection() - opening).norm(), 1e-6)
                << place << ": opening " << p->openingDirection().transpose() << ", designed " << opening.transpose();
        }
        for (const auto &f : expect.fits)
        {
            SCOPED_TRACE(f.body + " in " + f.place);
            const Clearance *c = env->clearance(f.body, f.place);
            ASSERT_NE(c, nullptr);
            EXPECT_TRUE(c->sameShape);
            EXPECT_NEAR(c->width, f.width, 1e-6);
            // The designed gap to within 1 % of itself (the scene's numbers are rounded to micrometres).
            EXPECT_NEAR(c->section, f.relative * f.width, 0.01 * f.relative * f.width);
            EXPECT_NEAR(c->relative(), f.relative, 0.01 * f.relative);
            // FCL at the inserted pose must see the same gap: the inserted pose is the one planning aims at.
            const bool knownWrong = expect.knownMeasuredDefects.count(f.body + "/" + f.place) > 0;
            const bool agrees = c->measured > 0.0 && std::abs(c->measured - c->section) <= 0.05 * c->section + 1e-6;
            if (knownWrong)
                EXPECT_FALSE(agrees) << "the measured clearance now agrees (" << c->measured
                                     << " m): the known defect is fixed, remove it from knownMeasuredDefects";
            else
                EXPECT_TRUE(agrees) << "FCL distance at the inserted pose " << c->measured << " m, section clearance "
                                    << c->section << " m";
        }
        EXPECT_TRUE(env->minClearance().has_value());
    }

    /** Every action becomes a query whose goal, constraints and topological path are the designed ones. */
    void checkQueries(const SceneExpectation &expect, const std::string &experimentPath, const std::string &scenePath)
    {
        const Experiment exp = loadExperiment(experimentPath);
        ASSERT_EQ(std::filesystem::weakly_canonical(exp.scenePath), std::filesystem::weakly_canonical(scenePath));
        const auto env = environment(exp.scenePath);
        const auto kb = buildKnowledge(*env, exp.actions);
        ASSERT_EQ(exp.actions.size(), expect.actions.size());
        for (std::size_t a = 0; a < exp.actions.size(); ++a)
        {
            const ActionExpectation &ae = expect.actions[a];
            SCOPED_TRACE(ae.id);
            ASSERT_EQ(exp.actions[a].id, ae.id);
            auto si = makeSpaceInformation(*env, exp.actions[a].object);
            QueryConstructor ppqc(*env, kb);
            PathPlanningQueryPtr q;
            std::string refusal;
            try
            {
                q = ppqc.construct(exp.actions[a], si, 1);
            }
            catch (const InputError &e)
            {
                refusal = e.what();
            }
            if (!ae.knownDefect.empty())
            {
                EXPECT_THAT(refusal, ::testing::ContainsRegex(ae.knownDefect))
                    << "the action is no longer refused as recorded: if it now constructs, the known defect is fixed; "
                       "remove knownDefect so that the full checks run";
                continue;
            }
            ASSERT_TRUE(q) << "refused: " << refusal;
            EXPECT_EQ(q->goalPlace, ae.goalPlace);
            const Place *goal = env->scene().place(ae.goalPlace);
            ASSERT_NE(goal, nullptr);

            // The goal region: entering along the designed axis, against the opening.
            const Eigen::Vector3d opening = expect.openings.at(ae.goalPlace);
            EXPECT_LT((q->region.into + opening).norm(), 1e-6);
            bool against = false;
            for (const auto &c : q->constraints)
                if (c.relation == "against" && c.element == "pointing_direction")
                {
                    against = true;
                    EXPECT_LT((c.worldVector + opening).norm(), 1e-6) << "Against must point the object into the hole";
                }
            EXPECT_TRUE(against);

            // The coarse plan crosses the designed places, and the rules call the designed number of them narrow.
            const auto crossed = crossedPlaces(*env, *q);
            EXPECT_EQ(crossed, ae.places);
            EXPECT_EQ(q->startPlaceIndex, placeIndex(env->scene(), ae.places.front()));
            int narrow = 0;
            for (const auto &p : crossed)
                narrow += q->placeComplexity.count(p) && q->placeComplexity.at(p) == "narrow" ? 1 : 0;
            EXPECT_EQ(narrow, ae.narrow);

            // Every border on the path that opens a hole faces along that hole's axis.
            for (int b : q->topologicalPath)
            {
                if (b < 0)
                    continue;
                const Border &border = env->freeSpace().borders()[b];
                if (!border.opening)
                    continue;
                const Place &hole = env->scene().places[border.placeB];
                EXPECT_NEAR(std::abs(border.normal.dot(hole.openingDirection())), 1.0, 1e-9) << border.name;
            }

            // The query has a collision-free start and a goal that yields valid goal states.
            ASSERT_EQ(q->getStartStateCount(), 1u);
            EXPECT_TRUE(si->isValid(q->getStartState(0)));
            ob::ScopedState<> g(si);
            EXPECT_TRUE(q->getGoal()->as<InsertionGoal>()->sampleValid(g.get(), 200));
            EXPECT_TRUE(q->getGoal()->isSatisfied(g.get()));
        }
    }
} // namespace

TEST_P(GeneralityScene, MatchesItsDesign)
{
    {
        SCOPED_TRACE("hole axes and clearances");
        checkHoleAxesAndClearances(expect(), scenePath());
    }
    {
        SCOPED_TRACE("the queries of " + experimentPath());
        checkQueries(expect(), experimentPath(), scenePath());
    }
    if (expect().property)
    {
        SCOPED_TRACE("the scene's own property");
        expect().property();
    }
}

INSTANTIATE_TEST_SUITE_P(Suite, GeneralityScene, ::testing::Range<std::size_t>(0, expectations().size()),
                         [](const ::testing::TestParamInfo<std::size_t> &info)
                         { return expectations()[info.param].name; });

// What makes some scenes what they are, beyond holes and clearances (SceneExpectation::property).
namespace
{
    void longThinRodIsAtLeastFifteenTimesItsWidth()
    {
        const auto env = environment(source("scenes/generality/long_thin/scene.yaml"));
        const RigidBody *rod = env->scene().body("rod");
        ASSERT_NE(rod, nullptr);
        ASSERT_TRUE(rod->section);
        EXPECT_GE(rod->length / rod->section->minWidth(), 15.0);
    }

    void deepHoleIsTenTimesAsDeepAsWide()
    {
        const auto env = environment(source("scenes/generality/deep_hole/scene.yaml"));
        const Place *shaft = env->scene().place("SHAFT");
        ASSERT_NE(shaft, nullptr);
        EXPECT_GE((shaft->zMax - shaft->zMin) / shaft->section->minWidth(), 10.0);
        // The goal region reaches deep into it: the object is long enough.
        const RigidBody *bar = env->scene().body("bar");
        EXPECT_GE(bar->length, shaft->zMax - shaft->zMin);
    }

    void cornerHoleIsNearTheWorkspaceBoundary()
    {
        const auto env = environment(source("scenes/generality/workspace_boundary/scene.yaml"));
        const Place *hole = env->scene().place("H_CORNER");
        ASSERT_NE(hole, nullptr);
        const Eigen::AlignedBox3d &ws = env->scene().workspace;
        const Eigen::Vector3d c = hole->openingCenter();
        // Distance from the opening's centre to the nearest side wall and to the ceiling.
        const double side =
            std::min({ws.max().x() - c.x(), c.x() - ws.min().x(), ws.max().y() - c.y(), c.y() - ws.min().y()});
        EXPECT_LE(side, 0.02);
        EXPECT_LE(ws.max().z() - c.z(), 0.08);
    }

    void otherMovableBodiesAreObstacles()
    {
        // While one movable body is planned, the others stay at their scene poses and block it.
        const auto env = environment(source("scenes/generality/several_movables/scene.yaml"));
        const auto movable = env->scene().movableBodies();
        ASSERT_GE(movable.size(), 4u);
        for (const auto &moving : movable)
        {
            const auto world = env->collisionWorld(moving);
            EXPECT_TRUE(world->isValid(env->scene().body(moving)->pose)) << moving;
            for (const auto &other : movable)
            {
                if (other == moving)
                    continue;
                EXPECT_FALSE(world->isValid(env->scene().body(other)->pose)) << moving << " at the pose of " << other;
            }
        }
    }

    void enclosureStartIsInsideTheRoomAndTheWindowIsItsOnlyWayOut()
    {
        const auto env = environment(source("scenes/generality/enclosure_window/scene.yaml"));
        const Scene &scene = env->scene();
        const int room = placeIndex(scene, "ROOM");
        ASSERT_GE(room, 0);
        EXPECT_EQ(env->freeSpace().placeAt(scene.body("hex")->pose.translation()), room);
        // The room touches only the window: no octree border joins it to the outside.
        for (int b : env->freeSpace().bordersOf(room))
        {
            const Border &border = env->freeSpace().borders()[b];
            const int other = border.placeA == room ? border.placeB : border.placeA;
            EXPECT_EQ(scene.places[other].name, "WINDOW") << border.name;
        }
    }
} // namespace
