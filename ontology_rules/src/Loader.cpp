// Reads knowledge files (YAML) into the program held by KnowledgeBase::Impl.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "Impl.h"
#include "ompl_semantic/ontology_rules/YamlDocuments.h"

namespace fs = std::filesystem;

namespace ompl_semantic::datalog
{
    using namespace detail;

    namespace
    {
        /** Locations inside one YAML file: maps marks and offsets inside scalars to 1-based positions. */
        struct FileCtx
        {
            std::string file;
            std::string raw;
            std::vector<std::size_t> lineStarts;

            FileCtx(std::string f, std::string r) : file(std::move(f)), raw(std::move(r))
            {
                lineStarts.push_back(0);
                for (std::size_t i = 0; i < raw.size(); ++i)
                    if (raw[i] == '\n')
                        lineStarts.push_back(i + 1);
            }

            SourceLocation at(const YAML::Mark &m) const
            {
                if (m.line < 0)
                    return {file, 0, 0};
                return {file, m.line + 1, m.column + 1};
            }

            int indentOf(int line0) const
            {
                if (line0 < 0 || static_cast<std::size_t>(line0) >= lineStarts.size())
                    return 0;
                std::size_t i = lineStarts[line0];
                int n = 0;
                while (i < raw.size() && raw[i] == ' ')
                    ++i, ++n;
                return n;
            }

            /** Locator for the text of a scalar node (exact for single-line plain and quoted scalars and
                for literal blocks). */
            Locator locator(const YAML::Node &node) const
            {
                YAML::Mark m = node.Mark();
                char c = (m.pos >= 0 && static_cast<std::size_t>(m.pos) < raw.size()) ? raw[m.pos] : ' ';
                bool quoted = c == '"' || c == '\'';
                bool block = c == '|' || c == '>';
                std::string text = node.Scalar();
                int blockIndent = block ? indentOf(m.line + 1) : 0;
                std::string f = file;
                int line0 = m.line, col0 = m.column;
                return [=](std::size_t offset) {
                    int k = 0;
                    std::size_t lastNl = std::string::npos;
                    for (std::size_t i = 0; i < offset && i < text.size(); ++i)
                        if (text[i] == '\n')
                            ++k, lastNl = i;
                    int inLine = static_cast<int>(lastNl == std::string::npos ? offset : offset - lastNl - 1);
                    if (line0 < 0)
                        return SourceLocation{f, 0, 0};
                    if (block)
                        return SourceLocation{f, line0 + 2 + k, blockIndent + 1 + inLine};
                    if (k == 0)
                        return SourceLocation{f, line0 + 1, col0 + 1 + (quoted ? 1 : 0) + inLine};
                    return SourceLocation{f, line0 + 1 + k, indentOf(line0 + k) + 1 + inLine};
                };
            }
        };

        bool parseType(const std::string &s, Type &t)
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

        std::string trim(const std::string &s)
        {
            std::size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
            return a == std::string::npos ? "" : s.substr(a, b - a + 1);
        }

        bool isIdent(const std::string &s)
        {
            if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_'))
                return false;
            for (char c : s)
                if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
                    return false;
            return true;
        }
    }  // namespace

    struct Loader
    {
        KnowledgeBase::Impl &kb;
        const FileCtx &ctx;
        using Severity = Diagnostic::Severity;

        void err(const YAML::Node &n, const std::string &msg, const std::string &id = "")
        {
            kb.error(ctx.at(n.Mark()), msg, id);
        }

        bool checkKeys(const YAML::Node &map, std::initializer_list<const char *> known, const std::string &what)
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

        std::string scalar(const YAML::Node &n, const std::string &what)
        {
            if (!n.IsScalar())
            {
                err(n, what + " must be a string");
                return {};
            }
            return n.Scalar();
        }

        SourceLocation locOf(const YAML::Node &n)
        {
            return ctx.at(n.Mark());
        }

        void clausesFrom(const YAML::Node &textNode, const std::string &id, const std::string &doc, bool factsOnly)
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

        void addFileFact(const Atom &a, const std::string &id)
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

        void relations(const YAML::Node &sec)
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

        void declare(const RelDecl &d)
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

        std::vector<YAML::Node> nameList(const YAML::Node &n)
        {
            std::vector<YAML::Node> out;
            if (n.IsSequence())
                for (const auto &e : n)
                    out.push_back(e);
            else if (n.IsScalar())
                out.push_back(n);
            else
                err(n, "expected a name or a list of names");
            return out;
        }

        static Clause makeRule(const SourceLocation &loc, const std::string &headPred, std::vector<Expr> headArgs,
                               std::vector<std::pair<std::string, std::vector<Expr>>> body)
        {
            Clause c;
            c.isRule = true;
            c.loc = loc;
            c.head.pred = headPred;
            c.head.args = std::move(headArgs);
            c.head.loc = loc;
            for (auto &b : body)
            {
                Literal l;
                l.kind = Literal::Kind::Positive;
                l.atom.pred = b.first;
                l.atom.args = std::move(b.second);
                l.atom.loc = loc;
                l.loc = loc;
                c.body.push_back(std::move(l));
            }
            return c;
        }
        static Expr var(const std::string &n, const SourceLocation &loc)
        {
            Expr e;
            e.kind = Expr::Kind::Var;
            e.var = n;
            e.loc = loc;
            return e;
        }
        static Expr sym(const std::string &n, const SourceLocation &loc)
        {
            Expr e;
            e.kind = Expr::Kind::Const;
            e.value = Value::symbol(n);
            e.loc = loc;
            return e;
        }

        void classes(const YAML::Node &sec)
        {
            if (!sec.IsMap())
                return err(sec, "classes must be a map from class name to its axioms");
            for (auto it = sec.begin(); it != sec.end(); ++it)
            {
                std::string cls = it->first.as<std::string>("");
                SourceLocation cloc = locOf(it->first);
                if (!isIdent(cls))
                {
                    err(it->first, "class name '" + cls + "' is not an identifier");
                    continue;
                }
                kb.classes.emplace(cls, cloc);
                YAML::Node body = it->second;
                if (!body || body.IsNull())
                    continue;
                if (!body.IsMap())
                {
                    err(body, "class " + cls + ": expected a map with subclass_of, restrictions, doc");
                    continue;
                }
                checkKeys(body, {"subclass_of", "restrictions", "doc"}, "class " + cls);
                if (body["subclass_of"])
                    for (const auto &sup : nameList(body["subclass_of"]))
                    {
                        std::string s = sup.as<std::string>("");
                        SourceLocation l = locOf(sup);
                        if (!isIdent(s))
                        {
                            err(sup, "class " + cls + ": superclass '" + s + "' is not an identifier");
                            continue;
                        }
                        kb.rules.push_back({makeRule(l, "instance_of", {var("x", l), sym(s, l)},
                                                     {{"instance_of", {var("x", l), sym(cls, l)}}}),
                                            "class:" + cls + ".subclass_of." + s, ""});
                    }
                if (body["restrictions"])
                {
                    YAML::Node rs = body["restrictions"];
                    if (!rs.IsSequence())
                    {
                        err(rs, "class " + cls + ": restrictions must be a list");
                        continue;
                    }
                    for (const auto &r : rs)
                        restriction(cls, r);
                }
            }
        }

        void restriction(const std::string &cls, const YAML::Node &r)
        {
            Restriction res;
            res.cls = cls;
            res.loc = locOf(r);
            std::string kind;
            long n = -1;
            if (r.IsScalar())
            {
                std::istringstream in(r.Scalar());
                std::string nstr;
                in >> res.prop >> kind >> nstr >> res.qualifier;
                std::string rest;
                in >> rest;
                char *end = nullptr;
                n = std::strtol(nstr.c_str(), &end, 10);
                if (nstr.empty() || *end || !rest.empty())
                    n = -1;
            }
            else if (r.IsMap())
            {
                checkKeys(r, {"property", "exactly", "min", "max", "class", "severity"}, "a restriction of " + cls);
                res.prop = r["property"].as<std::string>("");
                for (const char *k : {"exactly", "min", "max"})
                    if (r[k])
                        kind = k, n = r[k].as<long>(-1);
                res.qualifier = r["class"].as<std::string>("");
                if (r["severity"])
                {
                    std::string s = r["severity"].as<std::string>("");
                    if (s == "warning")
                        res.severity = Severity::Warning;
                    else if (s != "error")
                        err(r["severity"], "severity must be error or warning, found '" + s + "'");
                }
            }
            if (!isIdent(res.prop) || n < 0 || (kind != "exactly" && kind != "min" && kind != "max"))
            {
                err(r, "class " + cls + ": restriction must look like \"property exactly|min|max N [Class]\"");
                return;
            }
            res.min = kind == "max" ? 0 : n;
            res.max = kind == "min" ? -1 : n;
            kb.restrictions.push_back(res);
        }

        void properties(const YAML::Node &sec)
        {
            if (!sec.IsMap())
                return err(sec, "properties must be a map from property name to its characteristics");
            for (auto it = sec.begin(); it != sec.end(); ++it)
            {
                std::string p = it->first.as<std::string>("");
                SourceLocation l = locOf(it->first);
                if (!isIdent(p))
                {
                    err(it->first, "property name '" + p + "' is not an identifier");
                    continue;
                }
                YAML::Node body = it->second;
                RelDecl d;
                d.name = p;
                d.loc = l;
                d.types = {Type::Id, Type::Id};
                d.argNames = {"subject", "object"};
                Severity sev = Severity::Error;
                std::string domain, range;
                if (body && body.IsMap())
                {
                    checkKeys(body, {"domain", "range", "inverse", "transitive", "symmetric", "doc", "severity"},
                              "property " + p);
                    domain = body["domain"].as<std::string>("");
                    range = body["range"].as<std::string>("");
                    if (body["severity"] && body["severity"].as<std::string>("") == "warning")
                        sev = Severity::Warning;
                    Type t;
                    if (!range.empty() && parseType(range, t))
                    {
                        d.types[1] = t;
                        range.clear();
                    }
                    std::string inv = body["inverse"].as<std::string>("");
                    if (!inv.empty())
                    {
                        RelDecl di = d;
                        di.name = inv;
                        std::swap(di.types[0], di.types[1]);
                        declare(di);
                        kb.rules.push_back({makeRule(l, inv, {var("y", l), var("x", l)}, {{p, {var("x", l), var("y", l)}}}),
                                            "property:" + p + ".inverse", ""});
                        kb.rules.push_back({makeRule(l, p, {var("y", l), var("x", l)}, {{inv, {var("x", l), var("y", l)}}}),
                                            "property:" + inv + ".inverse", ""});
                    }
                    auto flag = [&](const char *key) {
                        YAML::Node f = body[key];
                        if (!f)
                            return false;
                        try
                        {
                            return f.as<bool>();
                        }
                        catch (const YAML::Exception &)
                        {
                            err(f, "property " + p + ": " + key + " must be true or false, found '" + f.as<std::string>("") + "'");
                            return false;
                        }
                    };
                    if (flag("transitive"))
                        kb.rules.push_back({makeRule(l, p, {var("x", l), var("z", l)},
                                                     {{p, {var("x", l), var("y", l)}}, {p, {var("y", l), var("z", l)}}}),
                                            "property:" + p + ".transitive", ""});
                    if (flag("symmetric"))
                        kb.rules.push_back({makeRule(l, p, {var("y", l), var("x", l)}, {{p, {var("x", l), var("y", l)}}}),
                                            "property:" + p + ".symmetric", ""});
                }
                else if (body && !body.IsNull())
                {
                    err(body, "property " + p + ": expected a map with domain, range, inverse, transitive, symmetric");
                    continue;
                }
                declare(d);
                auto check = [&](const std::string &cls, int pos, const char *what) {
                    if (cls.empty())
                        return;
                    ConstraintSrc c;
                    c.severity = sev;
                    c.loc = l;
                    c.id = "property:" + p + "." + what;
                    Literal a;
                    a.kind = Literal::Kind::Positive;
                    a.atom.pred = p;
                    a.atom.args = {var("x", l), var("y", l)};
                    a.atom.loc = a.loc = l;
                    Literal n;
                    n.kind = Literal::Kind::Negative;
                    n.atom.pred = "instance_of";
                    n.atom.args = {var(pos == 0 ? "x" : "y", l), sym(cls, l)};
                    n.atom.loc = n.loc = l;
                    c.body = {a, n};
                    c.message = p + "({?x}, {?y}): " + (pos == 0 ? "{?x}" : "{?y}") + " is not an instance of " + cls +
                                " (" + what + " of " + p + ")";
                    kb.constraints.push_back(std::move(c));
                };
                check(domain, 0, "domain");
                check(range, 1, "range");
            }
        }

        void constraints(const YAML::Node &sec)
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

        void queries(const YAML::Node &sec)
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

        void document(const YAML::Node &root, const std::string &dir)
        {
            if (root.IsNull())
                return;
            if (!root.IsMap())
                return err(root, "a knowledge file must be a map with sections imports, relations, classes, properties, "
                                 "facts, rules, constraints, queries, options");
            checkKeys(root, {"doc", "imports", "relations", "classes", "properties", "facts", "rules", "constraints", "queries",
                             "options"},
                      "a knowledge file");
            if (const YAML::Node imp = root["imports"]; imp && !imp.IsNull())
            {
                if (!imp.IsSequence())
                    err(imp, "imports must be a list of paths");
                else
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
            if (const YAML::Node n = root["options"]; n && !n.IsNull())
            {
                if (!n.IsMap())
                    err(n, "options must be a map");
                else
                {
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
            }
            if (const YAML::Node n = root["relations"]; n && !n.IsNull())
                relations(n);
            if (const YAML::Node n = root["classes"]; n && !n.IsNull())
                classes(n);
            if (const YAML::Node n = root["properties"]; n && !n.IsNull())
                properties(n);
            if (const YAML::Node n = root["facts"]; n && !n.IsNull())
            {
                if (!n.IsSequence())
                    err(n, "facts must be a list");
                else
                    for (const auto &e : n)
                        clausesFrom(e, "", "", true);
            }
            if (const YAML::Node n = root["rules"]; n && !n.IsNull())
            {
                if (!n.IsSequence())
                    err(n, "rules must be a list");
                else
                    for (const auto &e : n)
                    {
                        if (e.IsMap())
                        {
                            checkKeys(e, {"id", "doc", "rule"}, "a rule");
                            std::string id = e["id"].as<std::string>("");
                            if (!e["rule"])
                            {
                                err(e, "rule entry without 'rule'", id);
                                continue;
                            }
                            clausesFrom(e["rule"], id, e["doc"].as<std::string>(""), false);
                        }
                        else
                            clausesFrom(e, "", "", false);
                    }
            }
            if (const YAML::Node n = root["constraints"]; n && !n.IsNull())
                constraints(n);
            if (const YAML::Node n = root["queries"]; n && !n.IsNull())
                queries(n);
        }
    };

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
