// Plans one action of an experiment file with the experiment's strategy and prints the path.
//   plan_action EXPERIMENT.yaml [ACTION_INDEX] [SECONDS]
#include <cstdlib>
#include <iostream>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <ompl_semantic/setup/QuerySetup.h>

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        std::cerr << "usage: plan_action EXPERIMENT.yaml [ACTION_INDEX] [SECONDS]\n";
        return 2;
    }
    const std::size_t action = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 0;
    const double seconds = argc > 3 ? std::atof(argv[3]) : 30.0;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);  // first, before any OMPL object exists: the same seed gives the same path
    try
    {
        ompl_semantic::QuerySetupPtr setup = ompl_semantic::makeQuerySetup(argv[1], action, 1);
        if (!setup->solve(seconds) || !setup->haveExactSolutionPath())
        {
            std::cerr << "not solved in " << seconds << " s\n";
            return 1;
        }
        setup->simplifySolution();
        std::cout << "solved by " << setup->getPlanner()->getName() << " in " << setup->getLastPlanComputationTime()
                  << " s; goal place " << setup->getQuery()->goalPlace << "\n";
        setup->getSolutionPath().printAsMatrix(std::cout);  // x y z qx qy qz qw per state
        return 0;
    }
    catch (const ompl_semantic::InputError &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
}
