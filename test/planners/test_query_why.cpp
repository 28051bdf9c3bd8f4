// query --ask and --why when the rules report errors (issue 25): a denied action's facts can still be asked and
// explained, so that the user sees what led to the denial; the exit status stays 2 and the denial is on stderr.
// And `query` gives put, move and mount actions the facts `plan` gives them.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "CliTestUtil.h"

using ompl_semantic_test::runCli;

TEST(QueryWhy, ADeniedActionsFactsAreStillExplainedAndTheStatusIsTwo)
{
    const auto dir = std::filesystem::temp_directory_path() / "ompl_semantic_test_query_why";
    std::filesystem::create_directories(dir);
    const std::string file = (dir / "extract_free_peg.yaml").string();
    std::ofstream(file) << "scene: " << OMPL_SEMANTIC_SOURCE_DIR << "/scenes/shape_sorter/scene.yaml\n"
                        << "actions:\n  - {id: ex, identity: extract, object: O2, reference: O1}\n";
    int status = -1;
    const std::string both = runCli("query " + file + " --why 'manipulated_object(ex, O2)' --ask 'hole_of(?h, O1)'",
                                    status, "&1");
    EXPECT_EQ(status, 2) << both;
    EXPECT_NE(both.find("O2 is in no hole of O1"), std::string::npos) << "the denial is still reported: " << both;
    EXPECT_NE(both.find("manipulated_object(ex, O2)"), std::string::npos) << "the proof is printed: " << both;
    EXPECT_NE(both.find("?h = P2"), std::string::npos) << "the query is answered: " << both;
    // Without --ask or --why there is nothing to answer: the errors alone, as before.
    const std::string plain = runCli("query " + file, status);
    EXPECT_EQ(status, 2);
    EXPECT_EQ(plain, "");
}

TEST(QueryWhy, PutAndMoveActionsGetTheFactsPlanGivesThem)
{
    // A put into a box place and a move to a pose need facts of the place and of the action (region_size,
    // put_extent, the move's reference place): without them `query` denied the shipped tasks that `task` plans.
    for (const std::string task : {"pen_maintenance", "wall_slot_move", "shape_sorter_disassembly"})
    {
        int status = -1;
        const std::string out = runCli("query " + std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/config/tasks/" + task +
                                           ".yaml --ask 'goal_place(?a, ?p)'",
                                       status, "&1");
        EXPECT_EQ(status, 0) << task << ": " << out;
        EXPECT_EQ(out.find("error"), std::string::npos) << task << ": " << out;
    }
}
