#pragma once

#include <map>
#include <memory>
#include <string>

#include <ompl/base/Planner.h>

namespace ompl_semantic
{
    /** \brief A stock OMPL planner under its own name, measured like the strategies: it counts the states drawn
        (through a CountingSampler) and the collision checks of its solve() alone (not the re-check that
        ompl::tools::Benchmark makes afterwards), and for the PRM family installs the chosen valid-state sampler
        (uniform, gaussian, obstacle_based, bridge_test) for the duration of solve(). Its parameters are the
        wrapped planner's. */
    class StockPlanner : public ompl::base::Planner
    {
    public:
        StockPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name, ompl::base::PlannerPtr inner,
                     std::string validStateSampler = "");
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void setup() override;
        void clear() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;
        const ompl::base::PlannerPtr &inner() const { return inner_; }
        /** \brief A time limit of its own, checked at every evaluation of the termination condition; 0 = none.
            ompl::tools::Benchmark evaluates its condition only every 0.1 s, so a campaign sets this to the run's
            limit to keep the overshoot to one planner iteration. */
        void setTimeLimit(double seconds) { timeLimit_ = seconds; }

    private:
        ompl::base::PlannerPtr inner_;
        std::string validStateSampler_;
        double timeLimit_ = 0.0;
        std::map<std::string, std::string> properties_;
    };
}  // namespace ompl_semantic
