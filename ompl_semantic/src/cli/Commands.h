#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace ompl_semantic::cli
{
    /** \brief Adds every subcommand to \a app; each one registers its own options. */
    void registerCommands(CLI::App &app);
    /** \brief Runs the parsed subcommand and returns the exit status. \throws InputError on bad input. */
    int runSelected(CLI::App &app);

    /** \brief What ended a command: its exit status \a code (1 or 2), the full message for stderr, and its parts. */
    struct ErrorReport
    {
        int code = 1;
        std::string text;     ///< as printed on stderr ("file:line:col: problem")
        std::string message;  ///< the problem alone
        std::string file;
        int line = 0, column = 0;
    };
    /** \brief Prints \a error on stderr, and, when the subcommand was given --json, as
        {"error": {"file", "line", "column", "message", "code"}} on stdout; returns its code. */
    int reportError(const CLI::App &app, const ErrorReport &error);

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
