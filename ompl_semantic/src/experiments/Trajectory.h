#pragma once
// Internal to the campaign rooms (src/experiments): a planner's first solved path, DIR/ACTION_PLANNER.path, and
// the scene with the object drawn along it, DIR/ACTION_PLANNER_trajectory.obj.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace ompl_semantic
{
    class Environment;
}

namespace ompl_semantic::campaign
{
    /** \brief Writes the paths of a campaign directory and their trajectories; loads the scene (once) only when
        a trajectory is drawn. */
    class TrajectoryWriter
    {
    public:
        /** \brief \a dir is the campaign directory, \a scene the scene file its runs were planned in. */
        TrajectoryWriter(std::filesystem::path dir, std::string scene);

        /** \brief Writes BASE.path (the matrix \a path of the object \a object) and BASE_trajectory.obj (and its
            .mtl). Returns why the trajectory could not be drawn, if it could not. */
        std::optional<std::string> write(const std::string &base, const std::string &object, const std::string &path);

    private:
        std::filesystem::path dir_;
        std::string scene_;
        std::shared_ptr<const Environment> env_;
    };
} // namespace ompl_semantic::campaign
