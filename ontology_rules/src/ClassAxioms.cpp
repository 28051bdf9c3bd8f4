// Classes and properties of knowledge files (OWL 2 RL where it applies): subclass_of, inverse, transitive and
// symmetric become rules; domain and range become constraints; restrictions become cardinality checks.
#include <cstdlib>
#include <sstream>

#include "Loader.h"

namespace ompl_semantic::datalog
{
    using namespace detail;

    std::vector<YAML::Node> Loader::nameList(const YAML::Node &n)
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

    Clause Loader::makeRule(const SourceLocation &loc, const std::string &headPred, std::vector<Expr> headArgs,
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

    Expr Loader::var(const std::string &n, const SourceLocation &loc)
    {
        Expr e;
        e.kind = Expr::Kind::Var;
        e.var = n;
        e.loc = loc;
        return e;
    }

    Expr Loader::sym(const std::string &n, const SourceLocation &loc)
    {
        Expr e;
        e.kind = Expr::Kind::Const;
        e.value = Value::symbol(n);
        e.loc = loc;
        return e;
    }

    void Loader::classes(const YAML::Node &sec)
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

    void Loader::restriction(const std::string &cls, const YAML::Node &r)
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

    void Loader::properties(const YAML::Node &sec)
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
                propertyRules(p, body, d, l);
            }
            else if (body && !body.IsNull())
            {
                err(body, "property " + p + ": expected a map with domain, range, inverse, transitive, symmetric");
                continue;
            }
            declare(d);
            domainRangeConstraint(p, domain, 0, "domain", sev, l);
            domainRangeConstraint(p, range, 1, "range", sev, l);
        }
    }

    void Loader::propertyRules(const std::string &p, const YAML::Node &body, const RelDecl &d, const SourceLocation &l)
    {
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

    void Loader::domainRangeConstraint(const std::string &p, const std::string &cls, int pos, const char *what,
                                       Severity sev, const SourceLocation &l)
    {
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
        c.message = p + "({?x}, {?y}): " + (pos == 0 ? "{?x}" : "{?y}") + " is not an instance of " + cls + " (" +
                    what + " of " + p + ")";
        kb.constraints.push_back(std::move(c));
    }
}  // namespace ompl_semantic::datalog
