// Why a goal hole has no collision-free configuration (issue 22, bad input): a bore on the same axis above the goal
// hole that is narrower than the object is named, with the object's clearance in it, and `plan` exits 2.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "CliTestUtil.h"

using ompl_semantic_test::runCli;

TEST(GoalDenials, ANarrowerCoaxialBoreAboveTheGoalHoleIsNamed)
{
    const std::string source = OMPL_SEMANTIC_SOURCE_DIR;
    std::ifstream in(source + "/scenes/bore_chains/coaxial_bores/scene.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // The plate's through bore (the second hole of the file) narrowed below the peg's radius of 5 mm.
    const std::string wide = "radius: 0.0052, segments: 32}, at: [0.0, 0.0], through: true";
    const auto at = text.find(wide);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, wide.size(), "radius: 0.0048, segments: 32}, at: [0.0, 0.0], through: true");
    const auto dir = std::filesystem::temp_directory_path() / "ompl_semantic_test_goal_denials";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "scene.yaml") << text;
    std::ofstream(dir / "exp.yaml") << "scene: scene.yaml\nactions:\n"
                                       "  - {id: insert_peg, identity: insert, object: peg, reference: base}\n";
    int status = -1;
    const std::string out = runCli("plan " + (dir / "exp.yaml").string() + " --time 5", status, "&1");
    EXPECT_EQ(status, 2) << out;
    EXPECT_NE(out.find("exp.yaml:3:5: action 'insert_peg': no collision-free goal configuration of peg in H_LOW"),
              std::string::npos) << out;
    EXPECT_NE(out.find("it meets plate, whose hole H_UP on the same axis is too narrow for peg (section clearance -0.200 mm)"),
              std::string::npos) << out;
}
