#include "ompl_semantic/ontology_rules/YamlDocuments.h"

#include <sstream>

#include <yaml-cpp/eventhandler.h>

namespace ompl_semantic::datalog
{
    std::vector<YAML::Node> loadYamlDocuments(const std::string &text)
    {
        struct DocumentStarts : YAML::EventHandler
        {
            std::vector<YAML::Mark> starts;
            void OnDocumentStart(const YAML::Mark &m) override { starts.push_back(m); }
            void OnDocumentEnd() override {}
            void OnNull(const YAML::Mark &, YAML::anchor_t) override {}
            void OnAlias(const YAML::Mark &, YAML::anchor_t) override {}
            void OnScalar(const YAML::Mark &, const std::string &, YAML::anchor_t, const std::string &) override {}
            void OnSequenceStart(const YAML::Mark &, const std::string &, YAML::anchor_t,
                                 YAML::EmitterStyle::value) override {}
            void OnSequenceEnd() override {}
            void OnMapStart(const YAML::Mark &, const std::string &, YAML::anchor_t,
                            YAML::EmitterStyle::value) override {}
            void OnMapEnd() override {}
        };
        std::istringstream in(text);
        YAML::Parser parser(in);
        DocumentStarts h;
        while (parser.HandleNextDocument(h))
        {
            const std::size_t n = h.starts.size();
            if (n >= 2 && h.starts[n - 1].pos == h.starts[n - 2].pos)
            {
                const YAML::Mark &m = h.starts[n - 1];
                const std::size_t pos = m.pos >= 0 ? static_cast<std::size_t>(m.pos) : text.size();
                const std::string token = pos < text.size() ? std::string(1, text[pos]) : std::string("end of file");
                throw YAML::ParserException(m, "unexpected '" + token + "' (',' separates the entries of [...] and {...})");
            }
        }
        return YAML::LoadAll(text);
    }
}  // namespace ompl_semantic::datalog
