// How main() reports what ends a command: the message on stderr, and with --json also one JSON error object on
// stdout, so that a script reading a command's JSON gets an answer for bad input too.
#include "Commands.h"

#include <iostream>

#include <nlohmann/json.hpp>

namespace ompl_semantic::cli
{
    namespace
    {
        /** True if the subcommand that ran was given --json. */
        bool jsonRequested(const CLI::App &app)
        {
            for (const CLI::App *sub : app.get_subcommands())
                if (const CLI::Option *json = sub->get_option_no_throw("--json"); json && json->count() > 0)
                    return true;
            return false;
        }
    }  // namespace

    int reportError(const CLI::App &app, const ErrorReport &error)
    {
        std::cerr << error.text << "\n";
        if (jsonRequested(app))
        {
            nlohmann::json e = {{"message", error.message}, {"code", error.code}};
            if (!error.file.empty())
                e["file"] = error.file;
            if (error.line > 0)
                e["line"] = error.line;
            if (error.column > 0)
                e["column"] = error.column;
            std::cout << nlohmann::json{{"error", e}}.dump(2) << std::endl;
        }
        return error.code;
    }
}  // namespace ompl_semantic::cli
