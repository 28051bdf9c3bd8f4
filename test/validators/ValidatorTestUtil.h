#pragma once
// Scenes built in code for the validator tests: a block with one prismatic hole and a matching peg.
#include <memory>
#include <string>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_semantic/environment/CollisionWorld.h"
#include "ompl_semantic/environment/Scene.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

namespace ompl_semantic_test
{
    inline ompl_semantic::RigidBody body(const std::string &name, const ompl_semantic::TriangleMesh &mesh,
                                         const Eigen::Isometry3d &pose, bool movable)
    {
        ompl_semantic::RigidBody b;
        b.name = name;
        b.className = "Thing";
        b.mesh = mesh;
        b.pose = pose;
        b.movable = movable;
        b.geometryType = "mesh";
        return b;
    }

    inline Eigen::Isometry3d at(const Eigen::Vector3d &p)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = p;
        return pose;
    }

    /** A scene of fixed obstacles plus one movable body named "peg". */
    inline ompl_semantic::Scene scene(std::vector<ompl_semantic::RigidBody> obstacles, ompl_semantic::RigidBody peg,
                                      const Eigen::AlignedBox3d &workspace)
    {
        ompl_semantic::Scene s;
        s.file = "test scene";
        s.name = "test";
        s.workspace = workspace;
        s.bodies = std::move(obstacles);
        peg.name = "peg";
        peg.movable = true;
        s.bodies.push_back(std::move(peg));
        return s;
    }

    /** The SE(3) space of the scene's workspace with the plain checker, and the two validators over one world. */
    struct Validators
    {
        std::shared_ptr<const ompl_semantic::CollisionWorld> world;
        ompl::base::SpaceInformationPtr si;
        std::shared_ptr<ompl_semantic::SweptMotionValidator> swept;
        std::shared_ptr<ompl_semantic::ClearanceMotionValidator> discrete;
    };

    inline Validators validators(const ompl_semantic::Scene &scene, const std::string &moving, double resolution,
                                 double discreteResolution)
    {
        Validators v;
        v.world = std::make_shared<ompl_semantic::CollisionWorld>(scene, moving);
        auto space = std::make_shared<ompl::base::SE3StateSpace>();
        ompl::base::RealVectorBounds bounds(3);
        for (int a = 0; a < 3; ++a)
        {
            bounds.setLow(a, scene.workspace.min()[a]);
            bounds.setHigh(a, scene.workspace.max()[a]);
        }
        space->setBounds(bounds);
        v.si = std::make_shared<ompl::base::SpaceInformation>(space);
        v.si->setStateValidityChecker(std::make_shared<ompl_semantic::SceneValidityChecker>(v.si, v.world));
        v.swept = std::make_shared<ompl_semantic::SweptMotionValidator>(v.si, v.world, resolution);
        v.discrete = std::make_shared<ompl_semantic::ClearanceMotionValidator>(v.si, v.world, discreteResolution);
        v.si->setMotionValidator(v.swept);
        v.si->setup();
        return v;
    }
}  // namespace ompl_semantic_test
