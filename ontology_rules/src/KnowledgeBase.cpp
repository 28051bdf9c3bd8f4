// The public API of KnowledgeBase: loading, base facts from C++, options, diagnostics, counts. evaluate() runs the
// pipeline of Pipeline.h; queries are in Query.cpp, proofs in Proof.cpp.
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "Impl.h"

namespace ompl_semantic::datalog
{
    using namespace detail;

    KnowledgeBase::KnowledgeBase() : impl_(std::make_unique<Impl>())
    {
        RelDecl d;
        d.name = "instance_of";
        d.types = {Type::Id, Type::Id};
        d.argNames = {"individual", "class"};
        d.loc = {"<built-in>"};
        impl_->decls["instance_of"] = d;
        registerGeometry(*this);
    }
    KnowledgeBase::~KnowledgeBase() = default;
    KnowledgeBase::KnowledgeBase(KnowledgeBase &&) noexcept = default;
    KnowledgeBase &KnowledgeBase::operator=(KnowledgeBase &&) noexcept = default;

    void KnowledgeBase::loadFile(const std::string &path)
    {
        impl_->diags.resize(impl_->loadDiagCount);
        impl_->loadFile(path, nullptr);
        impl_->loadDiagCount = impl_->diags.size();
        impl_->evaluated = false;
    }

    void KnowledgeBase::loadString(const std::string &yamlText, const std::string &name)
    {
        impl_->diags.resize(impl_->loadDiagCount);
        std::string dir;
        auto slash = name.find_last_of('/');
        if (slash != std::string::npos)
            dir = name.substr(0, slash);
        impl_->importStack.push_back(name);
        impl_->loadText(yamlText, name, dir);
        impl_->importStack.pop_back();
        impl_->loadDiagCount = impl_->diags.size();
        impl_->evaluated = false;
    }

    void KnowledgeBase::addFact(const std::string &predicate, std::vector<Value> args, const std::string &source)
    {
        std::string label = source.empty() ? "C++" : source;
        auto it = impl_->labelSources.find(label);
        std::uint32_t src;
        if (it == impl_->labelSources.end())
        {
            src = static_cast<std::uint32_t>(impl_->sources.size());
            impl_->sources.push_back({label, 0, 0});
            impl_->labelSources[label] = src;
        }
        else
            src = it->second;
        impl_->facts.push_back({predicate, std::move(args), src});
        impl_->evaluated = false;
    }

    void KnowledgeBase::registerHostPredicate(const std::string &name, std::size_t arity, HostFn fn)
    {
        impl_->hosts[name] = {arity, std::move(fn)};
        impl_->evaluated = false;
    }

    void KnowledgeBase::setDerivedFactLimit(std::size_t n)
    {
        impl_->limit = n;
    }
    void KnowledgeBase::setEvaluationBudget(double seconds, std::size_t bytes)
    {
        if (!(seconds > 0.0) || bytes == 0)
            throw std::invalid_argument("setEvaluationBudget: the time and the memory must be positive");
        impl_->timeLimit = seconds;
        impl_->timeLimitSet = true;
        impl_->memoryLimit = bytes;
    }

    std::size_t KnowledgeBase::Impl::storageBytes() const
    {
        std::size_t bytes = provData.capacity() * sizeof(std::uint32_t);
        for (const auto &r : rels)
        {
            bytes += r.data.capacity() * sizeof(std::uint32_t) + r.table.capacity() * sizeof(std::uint64_t) +
                     r.prov.capacity() * sizeof(std::uint32_t);
            for (const auto &kv : r.indexes)
                bytes += kv.second->table.capacity() * sizeof(std::uint64_t) +
                         kv.second->next.capacity() * sizeof(std::uint32_t);
        }
        // An interned value: the value, its text, and a node of the hash map (value, id, next pointer, hash).
        bytes += values.values.capacity() * sizeof(Value);
        bytes += values.map.size() * (sizeof(Value) + 2 * sizeof(void *) + sizeof(std::uint32_t)) +
                 values.map.bucket_count() * sizeof(void *) + values.textBytes;
        return bytes;
    }
    void KnowledgeBase::setProvenance(bool on)
    {
        impl_->provenance = on;
    }
    const std::vector<Diagnostic> &KnowledgeBase::diagnostics() const
    {
        return impl_->diags;
    }
    bool KnowledgeBase::hasErrors() const
    {
        for (const auto &d : impl_->diags)
            if (d.severity == Diagnostic::Severity::Error)
                return true;
        return false;
    }
    void KnowledgeBase::throwIfErrors() const
    {
        std::vector<Diagnostic> errs;
        for (const auto &d : impl_->diags)
            if (d.severity == Diagnostic::Severity::Error)
                errs.push_back(d);
        if (!errs.empty())
            throw DatalogError(errs);
    }
    void KnowledgeBase::evaluate()
    {
        impl_->evaluate();
    }
    bool KnowledgeBase::evaluated() const
    {
        return impl_->evaluated;
    }
    std::size_t KnowledgeBase::derivedFactCount() const
    {
        return impl_->derived;
    }
    std::size_t KnowledgeBase::factCount(const std::string &predicate) const
    {
        auto it = impl_->relId.find(predicate);
        return it == impl_->relId.end() ? 0 : impl_->rels[it->second].count;
    }
    const std::vector<NamedQuery> &KnowledgeBase::queries() const
    {
        return impl_->queries;
    }
    std::string KnowledgeBase::Impl::tupleText(const Relation &r, std::uint32_t t) const
    {
        std::string s = r.name + "(";
        const std::uint32_t *tp = r.tuple(t);
        for (std::uint32_t k = 0; k < r.arity; ++k)
            s += (k ? ", " : "") + values.values[tp[k]].str();
        return s + ")";
    }

    std::string shippedKnowledgeDir()
    {
        if (const char *e = std::getenv("OMPL_SEMANTIC_KNOWLEDGE"))
            if (*e)
                return e;
        std::error_code ec;
        if (std::filesystem::is_directory(OMPL_SEMANTIC_KNOWLEDGE_DIR, ec))
            return OMPL_SEMANTIC_KNOWLEDGE_DIR;
        return OMPL_SEMANTIC_INSTALLED_KNOWLEDGE_DIR;
    }
}  // namespace ompl_semantic::datalog
