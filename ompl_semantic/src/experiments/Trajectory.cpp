#include "Trajectory.h"

#include <sstream>
#include <vector>

#include <unistd.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_semantic/experiments/AtomicFile.h"
#include "ompl_semantic/environment/CollisionWorld.h"
#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/environment/Mesh.h"
#include "ompl_semantic/query/QueryConstructor.h"

namespace ompl_semantic::campaign
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    namespace fs = std::filesystem;

    namespace
    {
        /** The path of a record ("path": one state a line, x y z and a quaternion); null if it is not one. */
        std::shared_ptr<og::PathGeometric> parsePath(const ob::SpaceInformationPtr &si, const std::string &text)
        {
            auto path = std::make_shared<og::PathGeometric>(si);
            std::istringstream in(text);
            std::string line;
            const unsigned dim = si->getStateSpace()->getDimension() + 1; // SE(3): x y z and a quaternion
            while (std::getline(in, line))
            {
                std::istringstream l(line);
                std::vector<double> v;
                double x;
                while (l >> x)
                    v.push_back(x);
                if (v.empty())
                    continue;
                if (v.size() != dim)
                    return nullptr;
                ob::ScopedState<> s(si);
                si->getStateSpace()->copyFromReals(s.get(), v);
                si->getStateSpace()->enforceBounds(s.get()); // normalises the quaternion the text rounded
                path->append(s.get());
            }
            return path->getStateCount() ? path : nullptr;
        }

        /** The object drawn at every k-th state of the path, merged with the scene's other bodies. */
        void writeTrajectory(const Environment &env, const std::string &object, const og::PathGeometric &path,
                             const std::string &file)
        {
            TriangleMesh all;
            for (const auto &b : env.scene().bodies)
                if (b.name != object)
                    all.append(b.mesh.transformed(b.pose));
            og::PathGeometric dense(path);
            dense.interpolate(60);
            const RigidBody *body = env.scene().body(object);
            for (std::size_t k = 0; k < dense.getStateCount(); k += 3)
                all.append(body->mesh.transformed(stateToPose(dense.getState(k))));
            saveMeshFile(all, file, "obj");
        }
    } // namespace

    TrajectoryWriter::TrajectoryWriter(fs::path dir, std::string scene) : dir_(std::move(dir)), scene_(std::move(scene))
    {
    }

    std::optional<std::string> TrajectoryWriter::write(const std::string &base, const std::string &object,
                                                       const std::string &path)
    {
        writeAtomically(dir_ / (base + ".path"), path);
        try
        {
            if (!env_)
                env_ = Environment::load(scene_);
            auto si = makeSpaceInformation(*env_, object);
            if (auto p = parsePath(si, path))
            {
                // assimp writes X.obj and X.mtl side by side; both go through a private directory.
                const fs::path tmp = dir_ / (".tmp" + std::to_string(::getpid()));
                fs::create_directories(tmp);
                writeTrajectory(*env_, object, *p, (tmp / (base + "_trajectory.obj")).string());
                if (fs::exists(tmp / (base + "_trajectory.mtl")))
                    fs::rename(tmp / (base + "_trajectory.mtl"), dir_ / (base + "_trajectory.mtl"));
                fs::rename(tmp / (base + "_trajectory.obj"), dir_ / (base + "_trajectory.obj"));
                fs::remove_all(tmp);
            }
        }
        catch (const std::exception &ex)
        {
            return std::string(ex.what());
        }
        return std::nullopt;
    }
} // namespace ompl_semantic::campaign
