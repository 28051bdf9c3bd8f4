#pragma once
// Internal: reads one knowledge file (a YAML map of sections) into the program held by KnowledgeBase::Impl.
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "FileContext.h"
#include "Impl.h"

namespace ompl_semantic::datalog::detail
{
    /** Parses a relation type name (id = symbol, string, number, vec3, any). */
    bool parseType(const std::string &s, Type &t);
    std::string trim(const std::string &s);
    bool isIdent(const std::string &s);

    /** \brief The reader of one knowledge file's sections; problems become located diagnostics of \a kb. */
    struct Loader
    {
        KnowledgeBase::Impl &kb;
        const FileCtx &ctx;
        using Severity = Diagnostic::Severity;

        /** Reads every section of a file's root map (imports first, relative to \a dir). */
        void document(const YAML::Node &root, const std::string &dir);

        // Loader.cpp: the file and its sections
        void err(const YAML::Node &n, const std::string &msg, const std::string &id = "");
        bool checkKeys(const YAML::Node &map, std::initializer_list<const char *> known, const std::string &what);
        std::string scalar(const YAML::Node &n, const std::string &what);
        SourceLocation locOf(const YAML::Node &n);
        void imports(const YAML::Node &sec, const std::string &dir);
        void options(const YAML::Node &sec);
        void relations(const YAML::Node &sec);
        /** A relation's declaration; a second one must agree with the first (it may give types left open). */
        void declare(const RelDecl &d);
        void facts(const YAML::Node &sec);
        void rules(const YAML::Node &sec);
        /** A rule id given in a file must be new: both rules would apply under one name. */
        void noteRuleId(const YAML::Node &idNode, const std::string &id);
        void clausesFrom(const YAML::Node &textNode, const std::string &id, const std::string &doc, bool factsOnly);
        void addFileFact(const Atom &a, const std::string &id);
        void constraints(const YAML::Node &sec);
        void queries(const YAML::Node &sec);

        // ClassAxioms.cpp: classes and properties become rules, constraints and restrictions
        void classes(const YAML::Node &sec);
        void restriction(const std::string &cls, const YAML::Node &r);
        void properties(const YAML::Node &sec);
        /** The rules of a property's characteristics (inverse, transitive, symmetric). */
        void propertyRules(const std::string &p, const YAML::Node &body, const RelDecl &d, const SourceLocation &l);
        /** The check of a property's domain (pos 0) or range (pos 1) class, after evaluation. */
        void domainRangeConstraint(const std::string &p, const std::string &cls, int pos, const char *what,
                                   Severity sev, const SourceLocation &l);
        std::vector<YAML::Node> nameList(const YAML::Node &n);
        static Clause makeRule(const SourceLocation &loc, const std::string &headPred, std::vector<Expr> headArgs,
                               std::vector<std::pair<std::string, std::vector<Expr>>> body);
        static Expr var(const std::string &n, const SourceLocation &loc);
        static Expr sym(const std::string &n, const SourceLocation &loc);
    };
}  // namespace ompl_semantic::datalog::detail
