#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_semantic::datalog
{
    /** \brief A position in a knowledge file (1-based line and column). A location with line 0
        names only a source (e.g. a C++ label such as "scene:pen1"). */
    struct SourceLocation
    {
        std::string file;
        int line = 0;
        int column = 0;
        /** \brief "file:line:col", "file:line" or "file" depending on what is known. */
        std::string str() const;
    };

    /** \brief One problem found while loading, checking or evaluating a knowledge base. */
    struct Diagnostic
    {
        enum class Severity
        {
            Error,
            Warning
        };
        Severity severity = Severity::Error;
        SourceLocation location;
        std::string ruleId;
        std::string message;
        /** \brief "file:line:col: error: message [rule id]" (the bracket only when ruleId is set). */
        std::string str() const;
    };

    /** \brief A ground value: a symbol (bare identifier, e.g. an individual or a class), a string
        ("..."), a number (double) or a vec3 (written [x, y, z]). Values of different kinds order
        as Symbol < String < Number < Vec3. */
    class Value
    {
    public:
        enum class Kind : unsigned char
        {
            Symbol,
            String,
            Number,
            Vec3
        };

        Value() = default;
        static Value symbol(std::string name);
        static Value string(std::string text);
        static Value number(double x);
        static Value vec3(double x, double y, double z);

        Kind kind() const { return kind_; }
        bool isSymbol() const { return kind_ == Kind::Symbol; }
        bool isString() const { return kind_ == Kind::String; }
        bool isNumber() const { return kind_ == Kind::Number; }
        bool isVec3() const { return kind_ == Kind::Vec3; }
        /** \brief The symbol name or the string contents (empty for numbers and vectors). */
        const std::string &text() const { return text_; }
        /** \brief The number (x component for a vec3). */
        double number() const { return v_[0]; }
        const std::array<double, 3> &vec() const { return v_; }

        /** \brief Datalog literal syntax: pen1, "a string", 0.5, [0, 0, 1]. */
        std::string str() const;
        std::size_t hash() const;

        bool operator==(const Value &o) const;
        bool operator!=(const Value &o) const { return !(*this == o); }
        bool operator<(const Value &o) const;

    private:
        Kind kind_ = Kind::Symbol;
        std::string text_;
        std::array<double, 3> v_{{0.0, 0.0, 0.0}};
    };

    /** \brief Formats a number the way the engine prints it (shortest round-trip form). */
    std::string formatNumber(double x);

    /** \brief The single error type of the engine: carries every diagnostic that caused it. */
    class DatalogError : public std::runtime_error
    {
    public:
        explicit DatalogError(std::vector<Diagnostic> diagnostics);
        const std::vector<Diagnostic> &diagnostics() const { return diagnostics_; }

    private:
        std::vector<Diagnostic> diagnostics_;
    };
}  // namespace ompl_semantic::datalog
