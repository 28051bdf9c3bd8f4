// libFuzzer target: Datalog text (ontology_rules/src/Parser.cpp) parsed as clauses and as a body, then,
// when it parses, loaded as the `rules:` of a knowledge file so that the checks (unknown predicates,
// arity, types, safety, stratification) and the evaluator run on it, with a small derived-fact limit,
// and asked as a query. Expected: a ParseError, diagnostics, or DatalogError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "../../ontology_rules/src/Ast.h"
#include "ompl_semantic/ontology_rules/KnowledgeBase.h"

namespace dl = ompl_semantic::datalog;

namespace
{
    /** The text as a YAML literal block: every line indented under `rules: - |`. */
    std::string asKnowledgeFile(const std::string &text)
    {
        std::string out = "rules:\n  - |\n";
        std::istringstream in(text);
        std::string line;
        while (std::getline(in, line))
            out += "    " + line + "\n";
        return out;
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    const dl::detail::Locator locator = [](std::size_t offset) {
        return dl::SourceLocation{"fuzz.dl", 1, static_cast<int>(offset) + 1};
    };
    std::vector<dl::detail::Clause> clauses;
    dl::detail::ParseError error;
    const bool clausesOk = dl::detail::parseClauses(text, locator, clauses, error);
    for (const auto &c : clauses)
    {
        (void)dl::detail::atomStr(c.head);
        for (const auto &l : c.body)
            (void)dl::detail::literalStr(l);
    }
    std::vector<dl::detail::Literal> body;
    const bool bodyOk = dl::detail::parseBody(text, locator, body, error);
    for (const auto &l : body)
    {
        std::vector<std::string> vars;
        dl::detail::literalVars(l, vars);
        (void)dl::detail::literalStr(l);
    }

    if (clausesOk && !clauses.empty())
    {
        dl::KnowledgeBase kb;
        kb.setDerivedFactLimit(2000);
        kb.loadString(asKnowledgeFile(text), "fuzz.yaml");
        if (!kb.hasErrors())
        {
            try
            {
                kb.evaluate();
            }
            catch (const dl::DatalogError &)
            {
            }
        }
    }
    if (bodyOk && !body.empty())
    {
        dl::KnowledgeBase kb;
        kb.evaluate();
        try
        {
            (void)kb.query(text);
        }
        catch (const dl::DatalogError &)
        {
        }
    }
    return 0;
}
