// Mesh holes in scenes: a block's mesh written to a file and loaded as a `mesh` with `holes: detect` or a
// declared hole gives the same places, borders, facts and clearances as the parametric block.
#include <filesystem>
#include <fstream>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "FeatureTestUtil.h"
#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/query/QueryConstructor.h"

using namespace ompl_semantic;
using ::testing::HasSubstr;

namespace
{
    class Dir
    {
    public:
        Dir()
        {
            const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
            path_ = std::filesystem::path(::testing::TempDir()) /
                    (std::string("ompl_semantic_features_") + info->name() + "_" + std::to_string(std::random_device{}()));
            std::filesystem::create_directories(path_);
        }
        ~Dir()
        {
            std::error_code ec;
            std::filesystem::remove_all(path_, ec);
        }
        std::string write(const std::string &name, const std::string &text) const
        {
            std::ofstream((path_ / name).string()) << text;
            return (path_ / name).string();
        }
        std::string file(const std::string &name) const { return (path_ / name).string(); }

    private:
        std::filesystem::path path_;
    };

    const char *kHead = "name: t\nunits: metres\nworkspace: {min: [-0.15, -0.15, -0.01], max: [0.15, 0.15, 0.25]}\n"
                        "free_space: {octree_depth: 6}\nbodies:\n";
    const char *kPeg = "  - name: peg\n    class: Peg\n    mobility: movable\n"
                       "    geometry: {type: prism, sides: 6, circumradius: 0.0095, length: 0.06, rotation: 0.3}\n"
                       "    pose: {position: [0.08, 0.08, 0.15]}\n";
    const char *kPlaces = "places:\n  - {name: P2, hole: {body: box, hole: %s}, complexity: narrow}\n";

    std::string places(const std::string &hole)
    {
        char buf[256];
        std::snprintf(buf, sizeof buf, kPlaces, hole.c_str());
        return buf;
    }
}  // namespace

TEST(SceneMeshHoles, DetectedAndDeclaredHolesAreTheBlocksHoles)
{
    Dir dir;
    // A block with a hexagonal blind hole rotated by 0.1 rad, 40 mm deep, at (5, -3) mm.
    const std::string block = "  - name: box\n    class: Container\n    geometry:\n      type: block\n      size: [0.06, 0.06, 0.05]\n"
                              "      holes: [{name: h, section: {shape: regular, sides: 6, circumradius: 0.01, rotation: 0.1}, "
                              "at: [0.005, -0.003], depth: 0.04}]\n    pose: {position: [0, 0, 0.025]}\n";
    HoleCut cut;
    cut.name = "h";
    cut.section = Section2D::regular(6, 0.01, 0.1);
    cut.center = {0.005, -0.003};
    cut.depth = 0.04;
    saveMeshFile(makeBlockWithHoles({0.06, 0.06, 0.05}, {cut}), dir.file("box.obj"), "obj");
    const std::string detect = "  - name: box\n    class: Container\n    geometry: {type: mesh, file: box.obj, holes: detect}\n"
                               "    pose: {position: [0, 0, 0.025]}\n";
    const std::string declared =
        "  - name: box\n    class: Container\n    geometry:\n      type: mesh\n      file: box.obj\n"
        "      holes: [{name: bore, at: [0.005, -0.003, 0.025], direction: [0, 0, -1], "
        "section: {shape: regular, sides: 6, circumradius: 0.01, rotation: 0.1}, depth: 0.04}]\n"
        "    pose: {position: [0, 0, 0.025]}\n";
    const auto a = Environment::load(dir.write("block.yaml", kHead + block + kPeg + places("h")));
    const auto b = Environment::load(dir.write("detect.yaml", kHead + detect + kPeg + places("hole1")));
    const auto c = Environment::load(dir.write("declared.yaml", kHead + declared + kPeg + places("bore")));
    const Place &pa = *a->scene().place("P2");
    for (const auto *env : {b.get(), c.get()})
    {
        const Place &p = *env->scene().place("P2");
        EXPECT_EQ(p.kind, Place::Kind::Hole);
        EXPECT_EQ(p.shape, pa.shape);
        EXPECT_FALSE(p.throughHole);
        EXPECT_NEAR((p.openingCenter() - pa.openingCenter()).norm(), 0.0, 1e-6);
        EXPECT_NEAR((p.floorCenter() - pa.floorCenter()).norm(), 0.0, 1e-6);
        EXPECT_NEAR((p.openingDirection() - pa.openingDirection()).norm(), 0.0, 1e-9);
        EXPECT_NEAR(p.section->area(), pa.section->area(), 1e-9);
        EXPECT_NEAR(feature_test::periodicDiff(std::atan2(p.symmetricVector().y(), p.symmetricVector().x()),
                                               std::atan2(pa.symmetricVector().y(), pa.symmetricVector().x()), M_PI / 3),
                    0.0, 1e-6);
        // the same borders and the same fit
        ASSERT_EQ(env->freeSpace().borders().size(), a->freeSpace().borders().size());
        const Clearance *ca = a->clearance("peg", "P2"), *cb = env->clearance("peg", "P2");
        ASSERT_TRUE(ca && cb);
        EXPECT_NEAR(cb->section, ca->section, 1e-6);
        EXPECT_NEAR(cb->measured, ca->measured, 1e-5);
        EXPECT_NEAR(env->motionResolution(), a->motionResolution(), 1e-5);
        // the rules see a hole of the box, with the same shape
        const auto kb = buildKnowledge(*env, {});
        EXPECT_FALSE(kb.query("has_space_in_container(box, P2)").empty());
        EXPECT_FALSE(kb.query("hole_of(P2, box)").empty());
    }
}

TEST(SceneMeshHoles, DeclaredHoleThatContradictsTheMeshIsALocatedError)
{
    Dir dir;
    HoleCut cut;
    cut.name = "h";
    cut.section = Section2D::circle(0.008, 32);
    cut.depth = 0.03;
    saveMeshFile(makeBlockWithHoles({0.06, 0.06, 0.05}, {cut}), dir.file("box.obj"), "obj");
    const std::string bad = "  - name: box\n    class: Container\n    geometry:\n      type: mesh\n      file: box.obj\n"
                            "      holes:\n        - {name: bore, at: [0, 0, 0.025], direction: [0, 0, -1], "
                            "section: {shape: circle, radius: 0.007}, depth: 0.035}\n"
                            "    pose: {position: [0, 0, 0.025]}\n";
    try
    {
        Environment::load(dir.write("bad.yaml", kHead + bad));
        ADD_FAILURE() << "a hole deeper than the mesh's was accepted";
    }
    catch (const InputError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("bad.yaml:12:11: body 'box': hole 'bore': material at depth 30.0"));
    }
}
