// A stock OMPL program (SimpleSetup, RRTConnect) whose state space draws from the orientation funnel of a
// semantic query: the query supplies the start, the goal region and, in one call, the sampler.
//   drop_in_funnel EXPERIMENT.yaml [ACTION_INDEX] [SECONDS]
#include <cstdlib>
#include <iostream>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <ompl_semantic/query/QueryFunnel.h>
#include <ompl_semantic/setup/QuerySetup.h>

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        std::cerr << "usage: drop_in_funnel EXPERIMENT.yaml [ACTION_INDEX] [SECONDS]\n";
        return 2;
    }
    const std::size_t action = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 0;
    const double seconds = argc > 3 ? std::atof(argv[3]) : 30.0;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    try
    {
        const ompl_semantic::QuerySetupPtr semantic = ompl_semantic::makeQuerySetup(argv[1], action);
        const ompl_semantic::PathPlanningQuery &query = *semantic->getQuery();

        ompl::geometric::SimpleSetup setup(semantic->getSpaceInformation());
        setup.setStartState(ompl::base::ScopedState<>(setup.getStateSpace(), query.getStartState(0)));
        setup.setGoal(query.getGoal());
        setup.getStateSpace()->setStateSamplerAllocator(
            ompl_semantic::funnelSamplerAllocator(query, *semantic->getEnvironment(), 42));
        setup.setPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup.getSpaceInformation()));

        if (!setup.solve(seconds) || !setup.haveExactSolutionPath())
        {
            std::cerr << "RRTConnect with the funnel: not solved in " << seconds << " s\n";
            return 1;
        }
        std::cout << "RRTConnect with the funnel solved in " << setup.getLastPlanComputationTime() << " s, "
                  << setup.getSolutionPath().getStateCount() << " states\n";
        return 0;
    }
    catch (const ompl_semantic::InputError &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
}
