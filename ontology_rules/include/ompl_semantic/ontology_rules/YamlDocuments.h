#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace ompl_semantic::datalog
{
    /** \brief Every document of a YAML text, like YAML::LoadAll, but never hanging: yaml-cpp 0.7's LoadAll
        never returns, allocating without bound, when a document does not consume its first token, e.g. a
        stray ',' outside [...] and {...} (jbeder/yaml-cpp#1040, fixed after 0.8; found by fuzzing,
        test/fuzz/regressions/). The documents are walked with the event parser first, and one that starts
        where the previous one started is a syntax error. Shared by the scene loader and the knowledge loader.
        \throws YAML::Exception (a ParserException with the position for that case). */
    std::vector<YAML::Node> loadYamlDocuments(const std::string &text);
}  // namespace ompl_semantic::datalog
