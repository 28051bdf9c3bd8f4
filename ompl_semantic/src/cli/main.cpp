// ompl-semantic: the command-line front end. Exit status: 0 success, 1 planning or internal failure,
// 2 bad input (file, line, column and the problem on stderr; a located Datalog diagnostic is bad input too).
#include <cstdlib>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "Commands.h"
#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/ontology_rules/Value.h"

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
    catch (const ompl_semantic::datalog::DatalogError &e)
    {
        // A diagnostic located in a file is bad input (a rule, a fact, the derived-fact limit); one without a
        // location comes from the program's own host predicates.
        std::cerr << e.what() << "\n";
        for (const auto &d : e.diagnostics())
            if (!d.location.file.empty())
                return 2;
        return 1;
    }
    catch (const std::exception &e)
    {
        std::cerr << "ompl-semantic: error: " << e.what() << "\n";
        return 1;
    }
}
