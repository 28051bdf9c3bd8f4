#include "Commands.h"

namespace ompl_semantic::cli
{
    void registerCommands(CLI::App &app)
    {
        addCheckCommand(app);
        addPlanCommand(app);
        addQueryCommand(app);
        addBenchCommand(app);
        addTaskCommand(app);
    }

    int runSelected(CLI::App &app)
    {
        if (app.got_subcommand("check"))
            return runCheck();
        if (app.got_subcommand("plan"))
            return runPlan();
        if (app.got_subcommand("query"))
            return runQuery();
        if (app.got_subcommand("bench"))
            return runBench();
        if (app.got_subcommand("merge"))
            return runMerge();
        if (app.got_subcommand("task"))
            return runTask();
        return 2;
    }
}  // namespace ompl_semantic::cli
