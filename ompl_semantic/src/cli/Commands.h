#pragma once

#include <CLI/CLI.hpp>

namespace ompl_semantic::cli
{
    /** \brief Adds every subcommand to \a app; each one registers its own options. */
    void registerCommands(CLI::App &app);
    /** \brief Runs the parsed subcommand and returns the exit status. \throws InputError on bad input. */
    int runSelected(CLI::App &app);

    void addCheckCommand(CLI::App &app);
    int runCheck();
    void addPlanCommand(CLI::App &app);
    int runPlan();
    void addQueryCommand(CLI::App &app);
    int runQuery();
    void addBenchCommand(CLI::App &app);
    int runBench();
    int runMerge();
    void addTaskCommand(CLI::App &app);
    int runTask();
}  // namespace ompl_semantic::cli
