#include "ompl_semantic/ontology_rules/Value.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>

namespace ompl_semantic::datalog
{
    std::string SourceLocation::str() const
    {
        if (line <= 0)
            return file;
        std::string s = file + ":" + std::to_string(line);
        if (column > 0)
            s += ":" + std::to_string(column);
        return s;
    }

    std::string Diagnostic::str() const
    {
        std::string s;
        std::string where = location.str();
        if (!where.empty())
            s = where + ": ";
        s += severity == Severity::Error ? "error: " : "warning: ";
        s += message;
        if (!ruleId.empty())
            s += " [" + ruleId + "]";
        return s;
    }

    static double normalize(double x)
    {
        return x == 0.0 ? 0.0 : x;  // -0 == 0 must intern to the same value
    }

    Value Value::symbol(std::string name)
    {
        Value v;
        v.kind_ = Kind::Symbol;
        v.text_ = std::move(name);
        return v;
    }
    Value Value::string(std::string text)
    {
        Value v;
        v.kind_ = Kind::String;
        v.text_ = std::move(text);
        return v;
    }
    Value Value::number(double x)
    {
        Value v;
        v.kind_ = Kind::Number;
        v.v_[0] = normalize(x);
        return v;
    }
    Value Value::vec3(double x, double y, double z)
    {
        Value v;
        v.kind_ = Kind::Vec3;
        v.v_ = {normalize(x), normalize(y), normalize(z)};
        return v;
    }

    std::string formatNumber(double x)
    {
        if (std::isnan(x))
            return "nan";
        if (std::isinf(x))
            return x > 0 ? "inf" : "-inf";
        char buf[64];
        if (x == std::floor(x) && std::fabs(x) < 1e15)
        {
            std::snprintf(buf, sizeof buf, "%.0f", x);
            return buf;
        }
        for (int prec = 1; prec <= 17; ++prec)
        {
            std::snprintf(buf, sizeof buf, "%.*g", prec, x);
            if (std::strtod(buf, nullptr) == x)
                break;
        }
        return buf;
    }

    std::string Value::str() const
    {
        switch (kind_)
        {
            case Kind::Symbol:
                return text_;
            case Kind::String:
            {
                std::string s = "\"";
                for (char c : text_)
                {
                    if (c == '"' || c == '\\')
                        s += '\\';
                    if (c == '\n')
                    {
                        s += "\\n";
                        continue;
                    }
                    s += c;
                }
                return s + "\"";
            }
            case Kind::Number:
                return formatNumber(v_[0]);
            case Kind::Vec3:
                return "[" + formatNumber(v_[0]) + ", " + formatNumber(v_[1]) + ", " + formatNumber(v_[2]) + "]";
        }
        return {};
    }

    std::size_t Value::hash() const
    {
        std::size_t h = static_cast<std::size_t>(kind_) * 0x9e3779b97f4a7c15ULL;
        if (kind_ == Kind::Symbol || kind_ == Kind::String)
            return h ^ std::hash<std::string>()(text_);
        for (double d : v_)
            h = (h ^ std::hash<double>()(d)) * 0x100000001b3ULL;
        return h;
    }

    bool Value::operator==(const Value &o) const
    {
        if (kind_ != o.kind_)
            return false;
        if (kind_ == Kind::Symbol || kind_ == Kind::String)
            return text_ == o.text_;
        return v_ == o.v_;
    }

    bool Value::operator<(const Value &o) const
    {
        if (kind_ != o.kind_)
            return kind_ < o.kind_;
        if (kind_ == Kind::Symbol || kind_ == Kind::String)
            return text_ < o.text_;
        return v_ < o.v_;
    }

    static std::string joinDiagnostics(const std::vector<Diagnostic> &ds)
    {
        std::string s;
        for (const auto &d : ds)
        {
            if (!s.empty())
                s += "\n";
            s += d.str();
        }
        return s.empty() ? "datalog error" : s;
    }

    DatalogError::DatalogError(std::vector<Diagnostic> diagnostics)
      : std::runtime_error(joinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics))
    {
    }
}  // namespace ompl_semantic::datalog
