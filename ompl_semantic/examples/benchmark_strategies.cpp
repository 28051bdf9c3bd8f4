// The strategies next to a stock OMPL planner in a user's own ompl::tools::Benchmark, with OMPL's default
// Request (solutions are simplified). Writes LOG_FILE for ompl_benchmark_statistics.
//   benchmark_strategies EXPERIMENT.yaml ACTION_INDEX SECONDS RUNS LOG_FILE
#include <cstdlib>
#include <iostream>

#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <ompl_semantic/setup/QuerySetup.h>

int main(int argc, char **argv)
{
    if (argc != 6)
    {
        std::cerr << "usage: benchmark_strategies EXPERIMENT.yaml ACTION_INDEX SECONDS RUNS LOG_FILE\n";
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    try
    {
        ompl_semantic::QuerySetupPtr setup = ompl_semantic::makeQuerySetup(argv[1], std::strtoul(argv[2], nullptr, 10));
        ompl::tools::Benchmark bench(*setup, setup->getQuery()->action.id);
        bench.addPlanner(setup->allocateStrategy("GTO"));
        bench.addPlanner(setup->allocateStrategy("GO"));
        bench.addPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup->getSpaceInformation()));

        ompl::tools::Benchmark::Request request;  // OMPL's defaults, simplification included
        request.maxTime = std::atof(argv[3]);
        request.runCount = std::strtoul(argv[4], nullptr, 10);
        request.displayProgress = false;
        bench.benchmark(request);
        if (!bench.saveResultsToFile(argv[5]))
            return 1;
        for (const auto &planner : bench.getRecordedExperimentData().planners)
        {
            std::size_t solved = 0;
            for (const auto &run : planner.runs)
                solved += run.at("solved BOOLEAN") == "1";
            std::cout << planner.name << ": solved " << solved << " of " << planner.runs.size() << "\n";
        }
        return 0;
    }
    catch (const ompl_semantic::InputError &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
}
