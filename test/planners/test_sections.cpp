// Every section kind, rotated in its hole and on the peg: the clearance the environment measures with FCL at
// the inserted pose is the sections' clearance, and GTO inserts the peg.
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "../environment/TestUtil.h"
#include "ompl_semantic/setup/QuerySetup.h"

using namespace ompl_semantic;

namespace
{
    struct SectionCase
    {
        const char *name;
        std::string hole;  ///< the hole's section, without its rotation
        std::string peg;   ///< the peg's geometry
    };

    void PrintTo(const SectionCase &c, std::ostream *os)
    {
        *os << c.name;
    }

    std::string sceneText(const SectionCase &c, double holeRotation, double pegRotation)
    {
        std::ostringstream s;
        s << "name: rotated_" << c.name << "\n"
          << "workspace: {min: [-0.12, -0.12, 0.0], max: [0.12, 0.12, 0.25]}\n"
          << "free_space: {octree_depth: 6}\n"
          << "bodies:\n"
          << "  - name: board\n    class: ShapeSorter\n    mobility: fixed\n"
          << "    geometry: {type: block, size: [0.1, 0.1, 0.05], holes: [{name: h, at: [0.01, -0.005], depth: 0.04, "
          << "section: {" << c.hole << ", rotation: " << holeRotation << "}}]}\n"
          << "    pose: {position: [0, 0, 0.025]}\n"
          << "  - name: peg\n    class: ShapedObject\n    mobility: movable\n"
          << "    geometry: {" << c.peg << (c.peg.find("prism") != std::string::npos && c.peg.find("polygon") == std::string::npos
                                               ? ", rotation: " + std::to_string(pegRotation) : std::string())
          << "}\n"
          << "    pose: {position: [0.06, 0.06, 0.17], orientation: [0.9238795325112867, 0.3826834323650898, 0.0, 0.0]}\n"
          << "places:\n  - {name: P2, hole: {body: board, hole: h}}\n";
        return s.str();
    }

    const char *kExperiment =
        "scene: scene.yaml\n"
        "actions: [{id: insert_peg, identity: insert, object: peg, reference: board, constraints: [shape_aligned]}]\n"
        "planning: {strategy: GTO, time: 20, seed: 3}\n";
}  // namespace

class RotatedSections : public ::testing::TestWithParam<SectionCase>
{
};

TEST_P(RotatedSections, MeasuredClearanceMatchesAndGtoInserts)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const SectionCase &c = GetParam();
    // A rotation that is no multiple of any symmetry period in the list, and one beyond half a period.
    for (const auto &[holeRotation, pegRotation] : {std::pair{0.1745, 0.0}, std::pair{-0.61, 0.3}})
    {
        SCOPED_TRACE(std::string(c.name) + " hole rotation " + std::to_string(holeRotation));
        ompl_semantic_test::ScratchDir dir;
        dir.write("scene.yaml", sceneText(c, holeRotation, pegRotation));
        QuerySetupPtr setup = makeQuerySetup(dir.write("plan.yaml", kExperiment));
        const Clearance *clear = setup->getEnvironment()->clearance("peg", "P2");
        ASSERT_NE(clear, nullptr);
        ASSERT_GT(clear->section, 0.0);
        // FCL at the pose planning uses sees the gap the sections have (a twice-counted rotation gave ~0). The
        // tolerance of the other clearance tests: measured on every case here, the two agree within 1e-17 m.
        EXPECT_NEAR(clear->measured, clear->section, 0.05 * clear->section + 2e-6);
        ASSERT_TRUE(setup->solve(20.0));
        EXPECT_TRUE(setup->haveExactSolutionPath());
    }
}

INSTANTIATE_TEST_SUITE_P(
    EveryKind, RotatedSections,
    ::testing::Values(
        SectionCase{"circle", "shape: circle, radius: 0.0103, segments: 24", "type: cylinder, radius: 0.01, length: 0.04, segments: 24"},
        SectionCase{"triangle", "shape: regular, sides: 3, circumradius: 0.0162", "type: prism, sides: 3, circumradius: 0.0155, length: 0.04"},
        SectionCase{"square", "shape: regular, sides: 4, circumradius: 0.0146", "type: prism, sides: 4, circumradius: 0.014, length: 0.04"},
        SectionCase{"hexagon", "shape: regular, sides: 6, circumradius: 0.0125", "type: prism, sides: 6, circumradius: 0.012, length: 0.04"},
        SectionCase{"dodecagon", "shape: regular, sides: 12, circumradius: 0.0155", "type: prism, sides: 12, circumradius: 0.015, length: 0.04"},
        SectionCase{"rectangle", "shape: rectangle, size: [0.0308, 0.0208]", "type: box, size: [0.03, 0.02, 0.04]"},
        SectionCase{"polygon", "shape: polygon, vertices: [[0.0, -0.0105], [0.021, -0.0105], [0.0105, 0.0155], [-0.0105, 0.0105]]",
                    "type: polygon_prism, shape: polygon, vertices: [[0.0, -0.01], [0.02, -0.01], [0.01, 0.015], [-0.01, 0.01]], length: 0.04"},
        // The same hole given by its vertices turned 0.5 rad and starting from another vertex: the goal roll comes
        // from the outlines, not from the first vertex nor the rotation key alone.
        SectionCase{"polygon_reordered", "shape: polygon, vertices: [[0.0234632, 0.0008533], [0.0017835, 0.0186365], [-0.0142486, 0.0041806], [0.0050340, -0.0092146]]",
                    "type: polygon_prism, shape: polygon, vertices: [[0.0, -0.01], [0.02, -0.01], [0.01, 0.015], [-0.01, 0.01]], length: 0.04"}),
    [](const auto &info) { return std::string(info.param.name); });
