// A body, a region or a move goal in the workspace within kWorkspaceTolerance (issue 25): a face on the boundary
// after a rotation is inside; a body really outside is told by how much, beyond which side.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/environment/Scene.h"
#include "ompl_semantic/environment/WorkspaceBounds.h"

using namespace ompl_semantic;

namespace
{
    std::string sceneWithBoxAt(const std::string &name, const std::string &pose)
    {
        const auto dir = std::filesystem::temp_directory_path() / "ompl_semantic_test_workspace";
        std::filesystem::create_directories(dir);
        const auto file = dir / (name + ".yaml");
        std::ofstream(file) << "name: w\nunits: metres\nworkspace: {min: [-0.2, -0.2, 0.0], max: [0.2, 0.2, 0.3]}\n"
                               "bodies:\n  - name: slab\n    class: Block\n    geometry: {type: box, size: [0.1, 0.1, 0.02]}\n"
                               "    pose: " << pose << "\n";
        return file.string();
    }
}  // namespace

TEST(WorkspaceBounds, InsideWithinTheToleranceAndOutsideByHowMuchOnWhichSide)
{
    const Eigen::AlignedBox3d ws(Eigen::Vector3d(-0.2, -0.2, 0.0), Eigen::Vector3d(0.2, 0.2, 0.3));
    EXPECT_FALSE(outsideWorkspace(ws, Eigen::AlignedBox3d(Eigen::Vector3d(-0.1, -0.1, -2e-12), Eigen::Vector3d(0.1, 0.1, 0.1))));
    const auto out = outsideWorkspace(ws, Eigen::AlignedBox3d(Eigen::Vector3d(-0.1, -0.1, 0.0), Eigen::Vector3d(0.1, 0.1, 0.3123)));
    ASSERT_TRUE(out);
    EXPECT_EQ(*out, "by 12.3 mm beyond z = 0.3");
    const auto below = outsideWorkspace(ws, Eigen::AlignedBox3d(Eigen::Vector3d(-0.25, -0.1, 0.0), Eigen::Vector3d(0.1, 0.1, 0.1)));
    ASSERT_TRUE(below);
    EXPECT_EQ(*below, "by 50 mm below x = -0.2");
}

TEST(WorkspaceBounds, AFaceOnTheBoundaryAfterARotationIsInside)
{
    // The slab stood on its side (turned 90 degrees about x, then 30 about z): its lowest face lands on z = 0 up
    // to the rounding of the rotation.
    const double s = std::sqrt(0.5);
    const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ())) *
                                 Eigen::Quaterniond(s, s, 0.0, 0.0);
    std::ostringstream pose;
    pose.precision(17);
    pose << "{position: [0, 0, 0.05], orientation: [" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << "]}";
    EXPECT_NO_THROW(loadScene(sceneWithBoxAt("on_boundary", pose.str())));
    try
    {
        loadScene(sceneWithBoxAt("below", "{position: [0, 0, 0.005]}"));
        FAIL() << "a slab 5 mm into the floor of the workspace must be refused";
    }
    catch (const InputError &e)
    {
        EXPECT_NE(std::string(e.what()).find("outside the workspace, by 5 mm below z = 0"), std::string::npos) << e.what();
    }
}
