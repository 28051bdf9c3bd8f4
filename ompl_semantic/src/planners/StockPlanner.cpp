#include "ompl_semantic/planners/StockPlanner.h"
#include "ompl_semantic/planners/StopRequest.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/ObstacleBasedValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>

#include "ompl_semantic/environment/CollisionWorld.h"
#include "ompl_semantic/planners/CountingSampler.h"
#include "ompl_semantic/planners/OmplQuirks.h"

namespace ompl_semantic
{
    namespace ob = ompl::base;

    StockPlanner::StockPlanner(const ob::SpaceInformationPtr &si, const std::string &name, ob::PlannerPtr inner,
                               std::string validStateSampler)
      : ob::Planner(si, name), inner_(std::move(inner)), validStateSampler_(std::move(validStateSampler))
    {
        specs_ = inner_->getSpecs();
        params().include(inner_->params());
    }

    void StockPlanner::setup()
    {
        ob::Planner::setup();
        prepareForOmpl152(*inner_, pdef_);
        inner_->setProblemDefinition(pdef_);
        if (!inner_->isSetup())
            inner_->setup();
    }

    void StockPlanner::clear()
    {
        ob::Planner::clear();
        inner_->clear();
        properties_.clear();
    }

    ob::PlannerStatus StockPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        if (inner_->getProblemDefinition() != pdef_)
        {
            prepareForOmpl152(*inner_, pdef_);
            inner_->setProblemDefinition(pdef_);
        }
        auto count = std::make_shared<std::uint64_t>(0);
        const ob::StateSpacePtr space = si_->getStateSpace();
        space->setStateSamplerAllocator([count](const ob::StateSpace *s) -> ob::StateSamplerPtr {
            return std::make_shared<CountingSampler>(s, s->allocDefaultStateSampler(), count);
        });
        if (validStateSampler_ == "gaussian")
            si_->setValidStateSamplerAllocator([](const ob::SpaceInformation *si) {
                return std::make_shared<ob::GaussianValidStateSampler>(si);
            });
        else if (validStateSampler_ == "obstacle_based")
            si_->setValidStateSamplerAllocator([](const ob::SpaceInformation *si) {
                return std::make_shared<ob::ObstacleBasedValidStateSampler>(si);
            });
        else if (validStateSampler_ == "bridge_test")
            si_->setValidStateSamplerAllocator([](const ob::SpaceInformation *si) {
                return std::make_shared<ob::BridgeTestValidStateSampler>(si);
            });
        auto checker = std::dynamic_pointer_cast<SceneValidityChecker>(si_->getStateValidityChecker());
        const std::size_t checks0 = checker ? checker->checks() : 0;
        ob::PlannerStatus status = ob::PlannerStatus::UNKNOWN;
        try
        {
            inner_->clear();  // drops samplers allocated before ours were installed
            inner_->setup();  // clear() resets what setup() made (BIT*'s graph: "recalculated on setup")
            const ob::PlannerTerminationCondition stop = withStopRequest(ptc, timeLimit_);
            InterruptibleChecks interruptible(si_, stop, !drawsUntilValid(*inner_));
            status = inner_->solve(stop);
        }
        catch (...)
        {
            space->clearStateSamplerAllocator();
            si_->clearValidStateSamplerAllocator();
            throw;
        }
        space->clearStateSamplerAllocator();
        si_->clearValidStateSamplerAllocator();
        std::string samples = std::to_string(*count);
        // BIT*'s informed sampler draws through allocDefaultStateSampler(), past the counting allocator; BIT*
        // checks every state it draws once, and counts those checks itself.
        const auto &progress = inner_->getPlannerProgressProperties();
        const auto drawn = progress.find("state collision checks INTEGER");
        if (drawsUntilValid(*inner_) && drawn != progress.end())
            samples = drawn->second();
        properties_["samples INTEGER"] = samples;
        properties_["collision checks INTEGER"] = std::to_string(checker ? checker->checks() - checks0 : 0);
        return status;
    }

    void StockPlanner::getPlannerData(ob::PlannerData &data) const
    {
        inner_->getPlannerData(data);
        for (const auto &kv : properties_)
            data.properties[kv.first] = kv.second;
    }
}  // namespace ompl_semantic
