#pragma once
// Internal: the syntax tree of knowledge files and the Datalog text parser.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ompl_semantic/ontology_rules/Value.h"

namespace ompl_semantic::datalog::detail
{
    struct Expr
    {
        enum class Kind
        {
            Var,
            Const,
            Binary,  // op in + - * /
            Negate
        } kind = Kind::Const;
        std::string var;  // Var: name without '?'
        Value value;      // Const
        char op = 0;
        std::vector<Expr> kids;
        SourceLocation loc;
    };

    struct Atom
    {
        std::string pred;
        std::vector<Expr> args;  // Var or Const only
        SourceLocation loc;
    };

    struct Literal
    {
        enum class Kind
        {
            Positive,
            Negative,
            Compare,
            Aggregate
        } kind = Kind::Positive;
        Atom atom;           // Positive / Negative
        std::string cmpOp;   // Compare: = != < <= > >=
        Expr lhs, rhs;       // Compare
        std::string resultVar;  // Aggregate
        std::string aggOp;      // count sum min max list
        std::string aggTarget;  // variable aggregated (empty for count)
        std::vector<Literal> aggBody;
        SourceLocation loc;
    };

    struct Clause
    {
        bool isRule = false;
        Atom head;
        std::vector<Literal> body;
        SourceLocation loc;
    };

    /** Maps a byte offset in the parsed text to a location in its file. */
    using Locator = std::function<SourceLocation(std::size_t offset)>;

    struct ParseError
    {
        SourceLocation loc;
        std::string message;
    };

    /** Parses "h :- b1, b2." clauses (several per text allowed; the final '.' is optional). */
    bool parseClauses(const std::string &text, const Locator &loc, std::vector<Clause> &out, ParseError &err);
    /** Parses a conjunction of literals (a query or a constraint body). */
    bool parseBody(const std::string &text, const Locator &loc, std::vector<Literal> &out, ParseError &err);
    /** Collects variable names of an expression / literal (in order, with duplicates). */
    void exprVars(const Expr &e, std::vector<std::string> &out);
    void literalVars(const Literal &l, std::vector<std::string> &out);
    std::string exprStr(const Expr &e);
    std::string atomStr(const Atom &a);
    std::string literalStr(const Literal &l);
}  // namespace ompl_semantic::datalog::detail
