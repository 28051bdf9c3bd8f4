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
        const auto &at = e.where();
        return ompl_semantic::cli::reportError(app, {2, e.what(), e.problem(), at.file, at.line, at.column});
    }
    catch (const ompl_semantic::datalog::DatalogError &e)
    {
        // A diagnostic located in a file is bad input (a rule, a fact, the derived-fact limit); one without a
        // location comes from the program's own host predicates.
        ompl_semantic::cli::ErrorReport r{1, e.what(), e.what(), "", 0, 0};
        for (const auto &d : e.diagnostics())
            if (!d.location.file.empty() && r.code == 1)
                r = {2, e.what(), d.message, d.location.file, d.location.line, d.location.column};
        return ompl_semantic::cli::reportError(app, r);
    }
    catch (const std::exception &e)
    {
        return ompl_semantic::cli::reportError(app, {1, std::string("ompl-semantic: error: ") + e.what(), e.what(), "", 0, 0});
    }
}
