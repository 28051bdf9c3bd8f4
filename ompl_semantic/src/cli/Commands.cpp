#include "Commands.h"

namespace ompl_semantic::cli
{
    void registerCommands(CLI::App &app)
    {
        addCheckCommand(app);
    }

    int runSelected(CLI::App &app)
    {
        if (app.got_subcommand("check"))
            return runCheck();
        return 2;
    }
}  // namespace ompl_semantic::cli
