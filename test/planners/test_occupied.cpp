// A hole that already holds a body is not a free goal: the rules reject it with a reason the user sees.
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../environment/TestUtil.h"
#include "ompl_semantic/query/QueryConstructor.h"
#include "ompl_semantic/setup/QuerySetup.h"

using namespace ompl_semantic;
using ::testing::HasSubstr;

namespace
{
    /** The paper's sorter with a second cylinder O6 standing in the cylindrical hole P2. */
    std::string sorterWithOccupiedCylinderHole()
    {
        std::ifstream in(ompl_semantic_test::sorterScene());
        std::stringstream text;
        text << in.rdbuf();
        std::string s = text.str();
        const std::string o6 = "  - name: O6\n    class: ShapedObject\n    mobility: movable\n"
                               "    geometry: {type: cylinder, radius: 0.015, length: 0.04, segments: 32}\n"
                               "    pose: {position: [-0.05, -0.05, 0.05]}\n";
        const auto at = s.find("\nplaces:");
        s.insert(at + 1, o6);
        return s;
    }
}  // namespace

TEST(OccupiedHoles, AreRejectedWithTheirReasonAndOtherHolesStayFree)
{
    ompl_semantic_test::ScratchDir dir;
    dir.write("scene.yaml", sorterWithOccupiedCylinderHole());
    // The cylinder O2 has one hole of its shape, and O6 stands in it.
    const std::string blocked = dir.write(
        "o2.yaml", "scene: scene.yaml\nactions: [{id: insert_o2, identity: insert, object: O2, reference: O1, "
                   "constraints: [shape_aligned]}]\n");
    try
    {
        makeQuerySetup(blocked);
        FAIL() << "an occupied hole was taken as the goal";
    }
    catch (const InputError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("o2.yaml:2:"));
        EXPECT_THAT(e.what(), HasSubstr("no hole of O1 fits O2"));
        EXPECT_THAT(e.what(), HasSubstr("hole P2 of O1 rejected (occupied)"));
    }
    // The other holes are free: the triangular prism still goes into P5.
    const std::string free = dir.write(
        "o3.yaml", "scene: scene.yaml\nactions: [{id: insert_o3, identity: insert, object: O3, reference: O1, "
                   "constraints: [shape_aligned]}]\n");
    QuerySetupPtr setup = makeQuerySetup(free);
    EXPECT_EQ(setup->getQuery()->goalPlace, "P5");
    // The fact and its proof, for `query --why`.
    const Experiment exp = loadExperiment(free);
    const datalog::KnowledgeBase kb = buildKnowledge(*setup->getEnvironment(), exp.actions);
    EXPECT_EQ(kb.query("occupies(?b, ?p)").size(), 1u);
    EXPECT_FALSE(kb.query("occupies(O6, P2)").empty());
    EXPECT_FALSE(kb.query("hole_taken(insert_o3, P2)").empty());
    EXPECT_THAT(kb.why("hole_taken(insert_o3, P2)"), HasSubstr("occupies(O6, P2)"));
}
