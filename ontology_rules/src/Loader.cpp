// Reads knowledge files (YAML) into the program held by KnowledgeBase::Impl: the file (imports, one document) and
// its sections; classes and properties are in ClassAxioms.cpp.
#include "Loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ompl_semantic/ontology_rules/YamlDocuments.h"

namespace fs = std::filesystem;

namespace ompl_semantic::datalog
{
    using namespace detail;

    bool detail::parseType(const std::string &s, Type &t)
    {
        if (s == "id" || s == "symbol")
            t = Type::Id;
        else if (s == "string")
            t = Type::String;
        else if (s == "number")
            t = Type::Number;
        else if (s == "vec3")
            t = Type::Vec3;
        else if (s == "any")
            t = Type::Any;
        else
            return false;
        return true;
    }

    std::string detail::trim(const std::string &s)
    {
        std::size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
        return a == std::string::npos ? "" : s.substr(a, b - a + 1);
    }

    bool detail::isIdent(const std::string &s)
    {
        if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_'))
            return false;
        for (char c : s)
            if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
                return false;
        return true;
    }

    void Loader::err(const YAML::Node &n, const std::string &msg, const std::string &id)
    {
        kb.error(ctx.at(n.Mark()), msg, id);
    }

    bool Loader::checkKeys(const YAML::Node &map, std::initializer_list<const char *> known, const std::string &what)
    {
        bool ok = true;
        for (auto it = map.begin(); it != map.end(); ++it)
        {
            std::string k = it->first.as<std::string>("");
            bool found = false;
            for (const char *kk : known)
                found = found || k == kk;
            if (!found)
            {
                std::string list;
                for (const char *kk : known)
                    list += (list.empty() ? "" : ", ") + std::string(kk);
                err(it->first, "unknown key '" + k + "' in " + what + " (known: " + list + ")");
                ok = false;
            }
        }
        return ok;
    }

    std::string Loader::scalar(const YAML::Node &n, const std::string &what)
    {
        if (!n.IsScalar())
        {
            err(n, what + " must be a string");
            return {};
        }
        return n.Scalar();
    }

    SourceLocation Loader::locOf(const YAML::Node &n)
    {
        return ctx.at(n.Mark());
    }

    void Loader::clausesFrom(const YAML::Node &textNode, const std::string &id, const std::string &doc, bool factsOnly)
    {
        std::string text = scalar(textNode, factsOnly ? "a fact" : "a rule");
        if (text.empty() && !textNode.IsScalar())
            return;
        std::vector<Clause> cs;
        ParseError pe;
        if (!parseClauses(text, ctx.locator(textNode), cs, pe))
        {
            kb.error(pe.loc, "syntax error: " + pe.message, id);
            return;
        }
        for (auto &c : cs)
        {
            if (c.isRule)
            {
                if (factsOnly)
                {
                    kb.error(c.loc, "a rule in the facts section (move it to rules)", id);
                    continue;
                }
                kb.rules.push_back({std::move(c), id, doc});
                continue;
            }
            addFileFact(c.head, id);
        }
    }

    void Loader::addFileFact(const Atom &a, const std::string &id)
    {
        BaseFact f;
        f.pred = a.pred;
        for (const auto &arg : a.args)
        {
            if (arg.kind != Expr::Kind::Const)
            {
                kb.error(arg.loc, "fact " + atomStr(a) + " has a variable; facts must be ground", id);
                return;
            }
            f.args.push_back(arg.value);
        }
        f.source = static_cast<std::uint32_t>(kb.sources.size());
        kb.sources.push_back(a.loc);
        kb.facts.push_back(std::move(f));
    }

    void Loader::relations(const YAML::Node &sec)
    {
        if (!sec.IsSequence())
            return err(sec, "relations must be a list of declarations such as \"has_origin(body: id, point: vec3)\"");
        for (const auto &entry : sec)
        {
            YAML::Node textNode = entry;
            if (entry.IsMap())
            {
                checkKeys(entry, {"decl", "doc"}, "a relation declaration");
                if (!entry["decl"])
                {
                    err(entry, "relation declaration without 'decl'");
                    continue;
                }
                textNode.reset(entry["decl"]);
            }
            if (!textNode.IsScalar())
            {
                err(textNode, "a relation declaration must be a string such as \"edge(from: id, to: id)\"");
                continue;
            }
            std::string text = textNode.Scalar();
            Locator loc = ctx.locator(textNode);
            std::size_t open = text.find('('), close = text.rfind(')');
            std::string name = trim(text.substr(0, open));
            if (open == std::string::npos || close == std::string::npos || close < open || !isIdent(name) ||
                !trim(text.substr(close + 1)).empty())
            {
                kb.error(loc(0), "syntax error: relation declaration must look like name(arg: type, ...), found '" + text + "'");
                continue;
            }
            RelDecl d;
            d.name = name;
            d.loc = loc(text.find_first_not_of(' '));
            std::string inner = text.substr(open + 1, close - open - 1);
            std::size_t start = 0;
            bool ok = true;
            while (!trim(inner).empty() && start <= inner.size())
            {
                std::size_t comma = inner.find(',', start);
                std::string part = inner.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
                std::string argName, typeName = trim(part);
                std::size_t colon = part.find(':');
                if (colon != std::string::npos)
                    argName = trim(part.substr(0, colon)), typeName = trim(part.substr(colon + 1));
                Type t;
                if (!parseType(typeName, t))
                {
                    std::size_t off = open + 1 + start + part.find_first_not_of(' ');
                    if (colon != std::string::npos)
                        off = open + 1 + start + colon + 1 + part.substr(colon + 1).find_first_not_of(' ');
                    kb.error(loc(off), "unknown type '" + typeName + "' in the declaration of " + name +
                                           " (known: id, string, number, vec3, any)");
                    ok = false;
                }
                d.types.push_back(t);
                d.argNames.push_back(argName);
                if (comma == std::string::npos)
                    break;
                start = comma + 1;
            }
            if (!ok)
                continue;
            declare(d);
        }
    }

    void Loader::declare(const RelDecl &d)
    {
        auto it = kb.decls.find(d.name);
        if (it != kb.decls.end())
        {
            if (it->second.types.size() != d.types.size())
                kb.error(d.loc, "relation " + d.name + " declared with " + std::to_string(d.types.size()) +
                                    " arguments, but with " + std::to_string(it->second.types.size()) + " at " +
                                    it->second.loc.str());
            else
                for (std::size_t i = 0; i < d.types.size(); ++i)
                    if (it->second.types[i] == Type::Any)
                        it->second.types[i] = d.types[i];
                    else if (d.types[i] != Type::Any && d.types[i] != it->second.types[i])
                        kb.error(d.loc, "relation " + d.name + " argument " + std::to_string(i + 1) + " declared " +
                                            typeName(d.types[i]) + ", but " + typeName(it->second.types[i]) + " at " +
                                            it->second.loc.str());
            return;
        }
        kb.decls[d.name] = d;
    }

    void Loader::constraints(const YAML::Node &sec)
    {
        if (!sec.IsSequence())
            return err(sec, "constraints must be a list");
        for (const auto &e : sec)
        {
            ConstraintSrc c;
            YAML::Node textNode = e;
            c.loc = locOf(e);
            c.message = "constraint violated";
            if (e.IsMap())
            {
                checkKeys(e, {"id", "doc", "severity", "message", "deny"}, "a constraint");
                c.id = e["id"].as<std::string>("");
                if (e["message"])
                    c.message = e["message"].as<std::string>("");
                if (e["severity"])
                {
                    std::string s = e["severity"].as<std::string>("");
                    if (s == "warning")
                        c.severity = Severity::Warning;
                    else if (s != "error")
                        err(e["severity"], "severity must be error or warning, found '" + s + "'", c.id);
                }
                if (!e["deny"])
                {
                    err(e, "constraint without 'deny' (the body that must have no solution)", c.id);
                    continue;
                }
                textNode.reset(e["deny"]);
            }
            if (!textNode.IsScalar())
            {
                err(textNode, "a constraint body must be a string", c.id);
                continue;
            }
            std::string text = textNode.Scalar();
            std::size_t skip = 0;
            std::size_t first = text.find_first_not_of(" \t\n");
            if (first != std::string::npos && text.compare(first, 2, ":-") == 0)
                skip = first + 2;
            Locator base = ctx.locator(textNode);
            Locator loc = [base, skip](std::size_t off) { return base(off + skip); };
            ParseError pe;
            if (!parseBody(text.substr(skip), loc, c.body, pe))
            {
                kb.error(pe.loc, "syntax error: " + pe.message, c.id);
                continue;
            }
            kb.constraints.push_back(std::move(c));
        }
    }

    void Loader::queries(const YAML::Node &sec)
    {
        if (!sec.IsSequence())
            return err(sec, "queries must be a list");
        for (const auto &e : sec)
        {
            NamedQuery q;
            YAML::Node textNode = e;
            if (e.IsMap())
            {
                checkKeys(e, {"id", "doc", "query"}, "a query");
                q.id = e["id"].as<std::string>("");
                if (!e["query"])
                {
                    err(e, "query without 'query'", q.id);
                    continue;
                }
                textNode.reset(e["query"]);
            }
            if (!textNode.IsScalar())
            {
                err(textNode, "a query must be a string", q.id);
                continue;
            }
            q.text = textNode.Scalar();
            q.location = locOf(textNode);
            std::vector<Literal> body;
            ParseError pe;
            if (!parseBody(q.text, ctx.locator(textNode), body, pe))
            {
                kb.error(pe.loc, "syntax error: " + pe.message, q.id);
                continue;
            }
            kb.queries.push_back(q);
        }
    }

    void Loader::document(const YAML::Node &root, const std::string &dir)
    {
        if (root.IsNull())
            return;
        if (!root.IsMap())
            return err(root, "a knowledge file must be a map with sections imports, relations, classes, properties, "
                             "facts, rules, constraints, queries, options");
        checkKeys(root, {"doc", "imports", "relations", "classes", "properties", "facts", "rules", "constraints", "queries",
                         "options"},
                  "a knowledge file");
        using Section = void (Loader::*)(const YAML::Node &);
        // read in this order after the imports (rules and facts keep their order of loading)
        static const std::pair<const char *, Section> sections[] = {
            {"options", &Loader::options},     {"relations", &Loader::relations}, {"classes", &Loader::classes},
            {"properties", &Loader::properties}, {"facts", &Loader::facts},       {"rules", &Loader::rules},
            {"constraints", &Loader::constraints}, {"queries", &Loader::queries}};
        if (const YAML::Node n = root["imports"]; n && !n.IsNull())
            imports(n, dir);
        for (const auto &[key, read] : sections)
            if (const YAML::Node n = root[key]; n && !n.IsNull())
                (this->*read)(n);
    }

    void Loader::imports(const YAML::Node &imp, const std::string &dir)
    {
        if (!imp.IsSequence())
            return err(imp, "imports must be a list of paths");
        for (const auto &e : imp)
        {
            std::string p = scalar(e, "an import path");
            if (p.empty())
                continue;
            fs::path full = fs::path(p).is_absolute() ? fs::path(p) : fs::path(dir) / p;
            SourceLocation from = locOf(e);
            kb.loadFile(full.lexically_normal().string(), &from);
        }
    }

    void Loader::options(const YAML::Node &n)
    {
        if (!n.IsMap())
            return err(n, "options must be a map");
        checkKeys(n, {"derived_fact_limit", "provenance", "time_limit", "memory_limit"}, "options");
        try
        {
            if (n["derived_fact_limit"])
                kb.limit = n["derived_fact_limit"].as<std::size_t>();
            if (n["provenance"])
                kb.provenance = n["provenance"].as<bool>();
        }
        catch (const YAML::Exception &)
        {
            err(n, "options: derived_fact_limit must be a count and provenance a boolean");
        }
        // The evaluation budget: seconds of wall-clock time and MiB of fact storage, both positive.
        auto positive = [&](const char *key, double &out) {
            const YAML::Node v = n[key];
            if (!v)
                return false;
            double x = 0.0;
            bool ok = v.IsScalar();
            try
            {
                x = ok ? v.as<double>() : 0.0;
            }
            catch (const YAML::Exception &)
            {
                ok = false;
            }
            if (!ok || !std::isfinite(x) || x <= 0.0)
            {
                err(v, std::string("options: ") + key + " must be a positive number (" +
                           (std::string(key) == "time_limit" ? "seconds" : "MiB") + "), not '" +
                           (v.IsScalar() ? v.Scalar() : std::string("a collection")) + "'");
                return false;
            }
            out = x;
            return true;
        };
        double x = 0.0;
        if (positive("time_limit", x))
        {
            kb.timeLimit = x;
            kb.timeLimitSet = true;
        }
        if (positive("memory_limit", x))
            kb.memoryLimit = static_cast<std::size_t>(std::min(x, 1e12) * 1024.0 * 1024.0);
    }

    void Loader::facts(const YAML::Node &n)
    {
        if (!n.IsSequence())
            return err(n, "facts must be a list");
        for (const auto &e : n)
            clausesFrom(e, "", "", true);
    }

    void Loader::rules(const YAML::Node &n)
    {
        if (!n.IsSequence())
            return err(n, "rules must be a list");
        for (const auto &e : n)
        {
            if (!e.IsMap())
            {
                clausesFrom(e, "", "", false);
                continue;
            }
            checkKeys(e, {"id", "doc", "rule"}, "a rule");
            std::string id = e["id"].as<std::string>("");
            if (!e["rule"])
            {
                err(e, "rule entry without 'rule'", id);
                continue;
            }
            if (!id.empty())
                noteRuleId(e["id"], id);
            clausesFrom(e["rule"], id, e["doc"].as<std::string>(""), false);
        }
    }

    void Loader::noteRuleId(const YAML::Node &idNode, const std::string &id)
    {
        const SourceLocation where = locOf(idNode);
        const auto [first, fresh] = kb.ruleIds.emplace(id, where);
        if (!fresh)
            kb.error(where, "duplicate rule id '" + id + "': already the id of the rule at " + first->second.str() +
                                " (both rules would apply; give this one another id)",
                     id);
    }

    void KnowledgeBase::Impl::loadFile(const std::string &path, const SourceLocation *from)
    {
        std::error_code ec;
        fs::path canon = fs::weakly_canonical(fs::path(path), ec);
        std::string key = ec ? path : canon.string();
        for (std::size_t i = 0; i < importStack.size(); ++i)
            if (importStack[i] == key)
            {
                std::string cycle;
                for (std::size_t j = i; j < importStack.size(); ++j)
                    cycle += fs::path(importStack[j]).filename().string() + " -> ";
                cycle += fs::path(key).filename().string();
                error(from ? *from : SourceLocation{path}, "import cycle: " + cycle);
                return;
            }
        if (loaded.count(key))
            return;
        std::ifstream in(path, std::ios::binary);
        if (!in || fs::is_directory(path, ec))
        {
            if (from)
                error(*from, "missing import: cannot open '" + path + "'");
            else
                error(SourceLocation{path}, "cannot open knowledge file '" + path + "'");
            return;
        }
        std::stringstream ss;
        ss << in.rdbuf();
        loaded.insert(key);
        importStack.push_back(key);
        loadText(ss.str(), path, fs::path(path).parent_path().string());
        importStack.pop_back();
    }

    void KnowledgeBase::Impl::loadText(const std::string &text, const std::string &name, const std::string &dir)
    {
        YAML::Node root;
        try
        {
            // LoadAll: Load would silently drop every document after the first.
            const std::vector<YAML::Node> docs = loadYamlDocuments(text);
            if (docs.size() > 1)
            {
                const YAML::Mark m = docs[1].Mark();
                SourceLocation where{name};
                if (!m.is_null() && m.line >= 0)
                    where = {name, m.line + 1, m.column + 1};
                error(where, "a second YAML document (after '---'): a knowledge file must hold exactly one document");
                return;
            }
            if (!docs.empty())
                root = docs.front();
        }
        catch (const YAML::ParserException &e)
        {
            error({name, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
            return;
        }
        loadDocument(root, text, name, dir.empty() ? "." : dir);
    }

    void KnowledgeBase::Impl::loadDocument(const YAML::Node &root, const std::string &raw, const std::string &file,
                                           const std::string &dir)
    {
        FileCtx ctx(file, raw);
        Loader l{*this, ctx};
        try
        {
            l.document(root, dir);
        }
        catch (const YAML::Exception &e)
        {
            error({file, e.mark.line + 1, e.mark.column + 1}, "malformed knowledge file: " + e.msg);
        }
    }
}  // namespace ompl_semantic::datalog
