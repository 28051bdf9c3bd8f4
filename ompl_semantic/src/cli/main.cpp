// ompl-semantic: the command-line front end. Exit status: 0 success, 1 planning or internal failure,
// 2 bad input (file, line, column and the problem on stderr).
#include <cstdlib>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "Commands.h"
#include "ompl_semantic/environment/InputError.h"

int main(int argc, char **argv)
{
    CLI::App app{"ompl-semantic: semantic motion planning for manipulation tasks on OMPL"};
    app.require_subcommand(1);
    ompl_semantic::cli::registerCommands(app);
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::CallForHelp &e)
    {
        return app.exit(e);
    }
    catch (const CLI::CallForAllHelp &e)
    {
        return app.exit(e);
    }
    catch (const CLI::ParseError &e)
    {
        app.exit(e);
        return 2;
    }
    try
    {
        return ompl_semantic::cli::runSelected(app);
    }
    catch (const ompl_semantic::InputError &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
    catch (const std::exception &e)
    {
        std::cerr << "ompl-semantic: error: " << e.what() << "\n";
        return 1;
    }
}
