// Datalog text parser: clauses, bodies, expressions. Hand-written recursive descent.
#include <cctype>
#include <cstdlib>
#include <type_traits>

#include "Ast.h"

namespace ompl_semantic::datalog::detail
{
    namespace
    {
        enum class Tok
        {
            Ident,
            Var,
            Number,
            String,
            Punct,  // ( ) [ ] { } , . : :- = != < <= > >= + - * /
            End
        };

        struct Token
        {
            Tok kind = Tok::End;
            std::string text;
            double number = 0.0;
            std::size_t offset = 0;
        };

        struct Failure
        {
            std::size_t offset;
            std::string message;
        };

        class Parser
        {
        public:
            Parser(const std::string &text, const Locator &loc) : text_(text), loc_(loc)
            {
            }

            void tokenize()
            {
                std::size_t i = 0, n = text_.size();
                while (true)
                {
                    while (i < n && (std::isspace(static_cast<unsigned char>(text_[i])) || text_[i] == '%' || text_[i] == '#'))
                    {
                        if (text_[i] == '%' || text_[i] == '#')  // comment to end of line
                            while (i < n && text_[i] != '\n')
                                ++i;
                        else
                            ++i;
                    }
                    Token t;
                    t.offset = i;
                    if (i >= n)
                    {
                        toks_.push_back(t);
                        return;
                    }
                    char c = text_[i];
                    auto identChar = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; };
                    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_')
                    {
                        std::size_t j = i;
                        while (j < n && identChar(text_[j]))
                            ++j;
                        t.kind = Tok::Ident;
                        t.text = text_.substr(i, j - i);
                        if (t.text == "_")
                        {
                            t.kind = Tok::Var;
                            t.text = "_#" + std::to_string(anon_++);
                        }
                        i = j;
                    }
                    else if (c == '?')
                    {
                        std::size_t j = i + 1;
                        while (j < n && identChar(text_[j]))
                            ++j;
                        if (j == i + 1)
                            throw Failure{i, "expected a variable name after '?'"};
                        t.kind = Tok::Var;
                        t.text = text_.substr(i + 1, j - i - 1);
                        if (t.text == "_")
                            t.text = "_#" + std::to_string(anon_++);
                        i = j;
                    }
                    else if (std::isdigit(static_cast<unsigned char>(c)) ||
                             (c == '.' && i + 1 < n && std::isdigit(static_cast<unsigned char>(text_[i + 1]))))
                    {
                        const char *start = text_.c_str() + i;
                        char *end = nullptr;
                        t.number = std::strtod(start, &end);
                        std::size_t len = static_cast<std::size_t>(end - start);
                        // "1." at the end of a fact: the dot ends the clause, not the number
                        if (len > 1 && start[len - 1] == '.' &&
                            (i + len >= n || !std::isdigit(static_cast<unsigned char>(text_[i + len]))))
                            --len, t.number = std::strtod(text_.substr(i, len).c_str(), nullptr);
                        t.kind = Tok::Number;
                        t.text = text_.substr(i, len);
                        i += len;
                        if (i < n && identChar(text_[i]))
                            throw Failure{t.offset, "malformed number '" + text_.substr(t.offset, i + 1 - t.offset) + "'"};
                    }
                    else if (c == '"')
                    {
                        std::size_t j = i + 1;
                        std::string s;
                        while (j < n && text_[j] != '"')
                        {
                            if (text_[j] == '\\' && j + 1 < n)
                            {
                                ++j;
                                s += text_[j] == 'n' ? '\n' : text_[j] == 't' ? '\t' : text_[j];
                            }
                            else
                                s += text_[j];
                            ++j;
                        }
                        if (j >= n)
                            throw Failure{i, "unterminated string"};
                        t.kind = Tok::String;
                        t.text = s;
                        i = j + 1;
                    }
                    else
                    {
                        static const char *two[] = {":-", "!=", "<=", ">=", "=="};
                        t.kind = Tok::Punct;
                        for (const char *p : two)
                            if (text_.compare(i, 2, p) == 0)
                                t.text = p;
                        if (t.text.empty())
                        {
                            if (std::string("()[]{},.:=<>+-*/").find(c) == std::string::npos)
                                throw Failure{i, std::string("unexpected character '") + c + "'"};
                            t.text = std::string(1, c);
                        }
                        if (t.text == "==")
                            t.text = "=";
                        i += t.text == "=" && text_.compare(i, 2, "==") == 0 ? 2 : t.text.size();
                    }
                    toks_.push_back(t);
                }
            }

            const Token &peek(std::size_t k = 0) const
            {
                return toks_[std::min(pos_ + k, toks_.size() - 1)];
            }
            bool isPunct(const char *p, std::size_t k = 0) const
            {
                return peek(k).kind == Tok::Punct && peek(k).text == p;
            }
            bool atEnd() const
            {
                return peek().kind == Tok::End;
            }
            Token next()
            {
                Token t = peek();
                if (pos_ < toks_.size() - 1)
                    ++pos_;
                return t;
            }
            static std::string describe(const Token &t)
            {
                switch (t.kind)
                {
                    case Tok::End:
                        return "end of text";
                    case Tok::Var:
                        return "'?" + t.text + "'";
                    case Tok::String:
                        return "string \"" + t.text + "\"";
                    default:
                        return "'" + t.text + "'";
                }
            }
            [[noreturn]] void fail(const std::string &what) const
            {
                throw Failure{peek().offset, "expected " + what + ", found " + describe(peek())};
            }
            void expect(const char *p)
            {
                if (!isPunct(p))
                    fail(std::string("'") + p + "'");
                next();
            }

            SourceLocation at(std::size_t offset) const
            {
                return loc_(offset);
            }

            Expr constant(const Token &t, Value v)
            {
                Expr e;
                e.kind = Expr::Kind::Const;
                e.value = std::move(v);
                e.loc = at(t.offset);
                return e;
            }

            double signedNumber()
            {
                bool neg = false;
                if (isPunct("-"))
                    next(), neg = true;
                else if (isPunct("+"))
                    next();
                if (peek().kind != Tok::Number)
                    fail("a number");
                double x = next().number;
                return neg ? -x : x;
            }

            Expr vecLiteral()
            {
                Token open = next();  // [
                double c[3];
                for (int k = 0; k < 3; ++k)
                {
                    if (k > 0)
                        expect(",");
                    c[k] = signedNumber();
                }
                if (!isPunct("]"))
                    fail("']' closing a vec3 literal [x, y, z]");
                next();
                return constant(open, Value::vec3(c[0], c[1], c[2]));
            }

            // a term inside an atom: variable, symbol, string, number, vec3
            Expr term()
            {
                const Token &t = peek();
                if (t.kind == Tok::Var)
                {
                    Expr e;
                    e.kind = Expr::Kind::Var;
                    e.var = t.text;
                    e.loc = at(t.offset);
                    next();
                    return e;
                }
                if (t.kind == Tok::Ident)
                {
                    Token tt = next();
                    return constant(tt, Value::symbol(tt.text));
                }
                if (t.kind == Tok::String)
                {
                    Token tt = next();
                    return constant(tt, Value::string(tt.text));
                }
                if (t.kind == Tok::Number || isPunct("-") || isPunct("+"))
                {
                    Token tt = peek();
                    return constant(tt, Value::number(signedNumber()));
                }
                if (isPunct("["))
                    return vecLiteral();
                fail("a term (variable, symbol, string, number or [x, y, z])");
            }

            Atom atom()
            {
                if (peek().kind != Tok::Ident)
                    fail("a predicate name");
                Token name = next();
                Atom a;
                a.pred = name.text;
                a.loc = at(name.offset);
                if (!isPunct("("))
                    return a;  // zero-arity atom "p"
                next();
                if (isPunct(")"))
                {
                    next();
                    return a;
                }
                while (true)
                {
                    a.args.push_back(term());
                    if (isPunct(","))
                    {
                        next();
                        continue;
                    }
                    if (isPunct(")"))
                    {
                        next();
                        break;
                    }
                    fail("',' or ')' in the arguments of " + a.pred);
                }
                return a;
            }

            Expr primary()
            {
                if (isPunct("("))
                {
                    next();
                    Expr e = expr();
                    expect(")");
                    return e;
                }
                if (isPunct("-"))
                {
                    Token t = next();
                    Expr inner = primary();
                    if (inner.kind == Expr::Kind::Const && inner.value.isNumber())
                    {
                        inner.value = Value::number(-inner.value.number());
                        inner.loc = at(t.offset);
                        return inner;
                    }
                    Expr e;
                    e.kind = Expr::Kind::Negate;
                    e.loc = at(t.offset);
                    e.kids.push_back(std::move(inner));
                    return e;
                }
                if (peek().kind == Tok::Ident && isPunct("(", 1))
                    fail("an expression (function calls are not supported; use a host predicate)");
                return term();
            }
            /** A left-associative chain of \a operand separated by the operators \a a or \a b. */
            template <class Operand>
            Expr binaryChain(const char *a, const char *b, Operand operand)
            {
                Expr e = (this->*operand)();
                while (isPunct(a) || isPunct(b))
                {
                    Token op = next();
                    Expr bin;
                    bin.kind = Expr::Kind::Binary;
                    bin.op = op.text[0];
                    bin.loc = e.loc;
                    bin.kids.push_back(std::move(e));
                    bin.kids.push_back((this->*operand)());
                    e = std::move(bin);
                }
                return e;
            }
            Expr mul()
            {
                return binaryChain("*", "/", &std::remove_reference_t<decltype(*this)>::primary);
            }
            Expr expr()
            {
                return binaryChain("+", "-", &std::remove_reference_t<decltype(*this)>::mul);
            }

            static bool isAggOp(const std::string &s)
            {
                return s == "count" || s == "sum" || s == "min" || s == "max" || s == "list";
            }

            Literal literal()
            {
                Literal l;
                l.loc = at(peek().offset);
                if (peek().kind == Tok::Ident && peek().text == "not" && peek(1).kind == Tok::Ident)
                {
                    next();
                    l.kind = Literal::Kind::Negative;
                    l.atom = atom();
                    return l;
                }
                // aggregate: ?r = OP [?t] : body
                if (peek().kind == Tok::Var && isPunct("=", 1) && peek(2).kind == Tok::Ident && isAggOp(peek(2).text) &&
                    !isPunct("(", 3))
                {
                    l.kind = Literal::Kind::Aggregate;
                    l.resultVar = next().text;
                    next();
                    l.aggOp = next().text;
                    if (peek().kind == Tok::Var)
                        l.aggTarget = next().text;
                    else if (l.aggOp != "count")
                        fail("the aggregated variable after '" + l.aggOp + "' (e.g. " + l.aggOp + " ?x : p(?x))");
                    if (isPunct(":"))
                        next();
                    if (isPunct("{"))
                    {
                        next();
                        while (true)
                        {
                            Literal inner = literal();
                            if (inner.kind == Literal::Kind::Aggregate)
                                throw Failure{peek().offset, "nested aggregates are not supported"};
                            l.aggBody.push_back(std::move(inner));
                            if (isPunct(","))
                            {
                                next();
                                continue;
                            }
                            expect("}");
                            break;
                        }
                    }
                    else
                    {
                        Literal inner;
                        inner.loc = at(peek().offset);
                        inner.atom = atom();
                        l.aggBody.push_back(std::move(inner));
                    }
                    return l;
                }
                if (peek().kind == Tok::Ident && !isPunct("=", 1) && !isPunct("!=", 1) && !isPunct("<", 1) &&
                    !isPunct("<=", 1) && !isPunct(">", 1) && !isPunct(">=", 1) && !isPunct("+", 1) &&
                    !isPunct("-", 1) && !isPunct("*", 1) && !isPunct("/", 1))
                {
                    l.kind = Literal::Kind::Positive;
                    l.atom = atom();
                    return l;
                }
                l.kind = Literal::Kind::Compare;
                l.lhs = expr();
                static const char *ops[] = {"=", "!=", "<", "<=", ">", ">="};
                for (const char *op : ops)
                    if (isPunct(op))
                    {
                        l.cmpOp = op;
                        l.loc = at(peek().offset);
                        next();
                        l.rhs = expr();
                        return l;
                    }
                fail("a comparison operator (=, !=, <, <=, >, >=)");
            }

            std::vector<Literal> body(bool stopAtDot)
            {
                std::vector<Literal> out;
                while (true)
                {
                    out.push_back(literal());
                    if (isPunct(","))
                    {
                        next();
                        continue;
                    }
                    if (stopAtDot && isPunct("."))
                        break;
                    if (atEnd())
                        break;
                    fail("',' or '.' after a body literal");
                }
                return out;
            }

            void clauses(std::vector<Clause> &out)
            {
                while (!atEnd())
                {
                    Clause c;
                    c.loc = at(peek().offset);
                    c.head = atom();
                    if (isPunct(":-"))
                    {
                        next();
                        c.isRule = true;
                        c.body = body(true);
                    }
                    if (isPunct("."))
                        next();
                    else if (!atEnd())
                        fail(c.isRule ? "'.' at the end of the rule" : "':-' or '.' after the atom");
                    out.push_back(std::move(c));
                }
            }

            std::vector<Literal> wholeBody()
            {
                if (atEnd())
                    fail("a literal");
                auto b = body(true);
                if (isPunct("."))
                    next();
                if (!atEnd())
                    fail("end of text");
                return b;
            }

            const std::string &text_;
            const Locator &loc_;
            std::vector<Token> toks_;
            std::size_t pos_ = 0;
            int anon_ = 0;
        };
    }  // namespace

    bool parseClauses(const std::string &text, const Locator &loc, std::vector<Clause> &out, ParseError &err)
    {
        Parser p(text, loc);
        try
        {
            p.tokenize();
            p.clauses(out);
            return true;
        }
        catch (const Failure &f)
        {
            err.loc = loc(f.offset);
            err.message = f.message;
            return false;
        }
    }

    bool parseBody(const std::string &text, const Locator &loc, std::vector<Literal> &out, ParseError &err)
    {
        Parser p(text, loc);
        try
        {
            p.tokenize();
            out = p.wholeBody();
            return true;
        }
        catch (const Failure &f)
        {
            err.loc = loc(f.offset);
            err.message = f.message;
            return false;
        }
    }

    void exprVars(const Expr &e, std::vector<std::string> &out)
    {
        if (e.kind == Expr::Kind::Var)
            out.push_back(e.var);
        for (const auto &k : e.kids)
            exprVars(k, out);
    }

    void literalVars(const Literal &l, std::vector<std::string> &out)
    {
        switch (l.kind)
        {
            case Literal::Kind::Positive:
            case Literal::Kind::Negative:
                for (const auto &a : l.atom.args)
                    exprVars(a, out);
                break;
            case Literal::Kind::Compare:
                exprVars(l.lhs, out);
                exprVars(l.rhs, out);
                break;
            case Literal::Kind::Aggregate:
                out.push_back(l.resultVar);
                for (const auto &b : l.aggBody)
                    literalVars(b, out);
                break;
        }
    }

    std::string exprStr(const Expr &e)
    {
        switch (e.kind)
        {
            case Expr::Kind::Var:
                return e.var.rfind("_#", 0) == 0 ? "_" : "?" + e.var;
            case Expr::Kind::Const:
                return e.value.str();
            case Expr::Kind::Negate:
                return "-(" + exprStr(e.kids[0]) + ")";
            case Expr::Kind::Binary:
                return "(" + exprStr(e.kids[0]) + " " + e.op + " " + exprStr(e.kids[1]) + ")";
        }
        return {};
    }

    std::string atomStr(const Atom &a)
    {
        std::string s = a.pred + "(";
        for (std::size_t i = 0; i < a.args.size(); ++i)
            s += (i ? ", " : "") + exprStr(a.args[i]);
        return s + ")";
    }

    std::string literalStr(const Literal &l)
    {
        switch (l.kind)
        {
            case Literal::Kind::Positive:
                return atomStr(l.atom);
            case Literal::Kind::Negative:
                return "not " + atomStr(l.atom);
            case Literal::Kind::Compare:
                return exprStr(l.lhs) + " " + l.cmpOp + " " + exprStr(l.rhs);
            case Literal::Kind::Aggregate:
            {
                std::string s = "?" + l.resultVar + " = " + l.aggOp + (l.aggTarget.empty() ? "" : " ?" + l.aggTarget) + " { ";
                for (std::size_t i = 0; i < l.aggBody.size(); ++i)
                    s += (i ? ", " : "") + literalStr(l.aggBody[i]);
                return s + " }";
            }
        }
        return {};
    }
}  // namespace ompl_semantic::datalog::detail
