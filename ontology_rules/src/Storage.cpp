// Compact fact storage: flat tuples of interned 32-bit value ids, an open-addressing hash set per
// relation and lazily built hash indexes on bound argument positions.
#include <algorithm>
#include <cstdlib>
#include <new>
#ifdef __linux__
#include <sys/mman.h>
#endif

#include "Impl.h"

namespace ompl_semantic::datalog::detail
{
    static constexpr std::size_t bigThreshold = std::size_t(4) << 20;
    static constexpr std::size_t hugePage = std::size_t(2) << 20;

    void *bigAllocate(std::size_t bytes)
    {
#ifdef __linux__
        if (bytes >= bigThreshold)
        {
            std::size_t len = (bytes + hugePage - 1) / hugePage * hugePage;
            void *p = mmap(nullptr, len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
            if (p == MAP_FAILED)
                throw std::bad_alloc();
            madvise(p, len, MADV_HUGEPAGE);
            return p;
        }
#endif
        void *p = std::malloc(bytes ? bytes : 1);
        if (!p)
            throw std::bad_alloc();
        return p;
    }

    void bigDeallocate(void *p, std::size_t bytes)
    {
#ifdef __linux__
        if (bytes >= bigThreshold)
        {
            munmap(p, (bytes + hugePage - 1) / hugePage * hugePage);
            return;
        }
#endif
        std::free(p);
    }

    const char *typeName(Type t)
    {
        switch (t)
        {
            case Type::Any:
                return "any";
            case Type::Id:
                return "id";
            case Type::String:
                return "string";
            case Type::Number:
                return "number";
            case Type::Vec3:
                return "vec3";
        }
        return "?";
    }

    bool valueHasType(const Value &v, Type t)
    {
        switch (t)
        {
            case Type::Any:
                return true;
            case Type::Id:
                return v.isSymbol();
            case Type::String:
                return v.isString();
            case Type::Number:
                return v.isNumber();
            case Type::Vec3:
                return v.isVec3();
        }
        return false;
    }

    static inline bool sameTuple(const std::uint32_t *a, const std::uint32_t *b, std::uint32_t n)
    {
        for (std::uint32_t i = 0; i < n; ++i)
            if (a[i] != b[i])
                return false;
        return true;
    }

    namespace
    {
        /** The probe of the open-addressing tables of (hash32 << 32 | id + 1) entries, shared by the relations' hash
            sets and the indexes: from the home slot of \a h, linearly, the first slot that is empty or holds an
            entry of the same hash32 whose tuple id \a same accepts. */
        template <class Same>
        inline std::size_t probe(const BigVector<std::uint64_t> &table, std::uint64_t h, Same same)
        {
            const std::uint32_t h32 = static_cast<std::uint32_t>(h >> 32);
            const std::size_t mask = table.size() - 1;
            for (std::size_t pos = (h >> 32) & mask;; pos = (pos + 1) & mask)
            {
                const std::uint64_t e = table[pos];
                if (e == 0 || (static_cast<std::uint32_t>(e >> 32) == h32 && same(static_cast<std::uint32_t>(e) - 1)))
                    return pos;
            }
        }

        /** The entry of a tuple id with hash \a h. */
        inline std::uint64_t entry(std::uint64_t h, std::uint32_t id)
        {
            return (h >> 32 << 32) | (std::uint64_t(id) + 1);
        }
    }  // namespace

    std::uint32_t Relation::find(const std::uint32_t *t) const
    {
        if (table.empty())
            return NONE;
        const std::uint64_t e =
            table[probe(table, hashTuple(t, arity), [&](std::uint32_t id) { return sameTuple(tuple(id), t, arity); })];
        return e == 0 ? NONE : static_cast<std::uint32_t>(e) - 1;
    }

    namespace
    {
        /** Doubles an open-addressing table of (hash << 32 | id + 1) entries. Positions come from the stored
            hash: no tuple is read, and old slots map to nearly increasing new slots (cache friendly). */
        void growTable(BigVector<std::uint64_t> &table)
        {
            const std::size_t cap = table.empty() ? 16 : table.size() * 2;
            BigVector<std::uint64_t> nt(cap, 0);
            const std::size_t mask = cap - 1;
            for (std::uint64_t e : table)
            {
                if (e == 0)
                    continue;
                std::size_t pos = (e >> 32) & mask;
                while (nt[pos] != 0)
                    pos = (pos + 1) & mask;
                nt[pos] = e;
            }
            table.swap(nt);
        }
    }  // namespace

    void Relation::grow()
    {
        growTable(table);
    }

    void Relation::reserve(std::size_t n)
    {
        while ((std::size_t(count) + n) * 2 > table.size())
            grow();
        if (data.capacity() < (std::size_t(count) + n) * arity)
            data.reserve(std::max(data.capacity() * 2, (std::size_t(count) + n) * arity));
    }

    std::uint32_t Relation::insert(const std::uint32_t *t)
    {
        reserve(1);
        return insertHashed(t, hashTuple(t, arity));
    }

    std::uint32_t Relation::insertHashed(const std::uint32_t *t, std::uint64_t h)
    {
        const std::size_t pos = probe(table, h, [&](std::uint32_t id) { return sameTuple(tuple(id), t, arity); });
        if (table[pos] != 0)
            return NONE;
        std::uint32_t id = count++;
        data.insert(data.end(), t, t + arity);
        table[pos] = entry(h, id);
        return id;
    }

    Index *Relation::index(std::uint32_t mask)
    {
        auto &p = indexes[mask];
        if (!p)
        {
            p = std::make_unique<Index>();
            for (std::uint32_t i = 0; i < arity && i < 32; ++i)
                if (mask & (1u << i))
                    p->cols.push_back(i);
        }
        return p.get();
    }

    static inline std::uint64_t hashKeyOf(const std::uint32_t *t, const std::vector<std::uint32_t> &cols)
    {
        std::uint32_t key[32];
        for (std::size_t k = 0; k < cols.size(); ++k)
            key[k] = t[cols[k]];
        return hashTuple(key, cols.size());
    }

    void Index::grow(const Relation &)
    {
        growTable(table);
    }

    void Index::catchUp(const Relation &r)
    {
        if (upTo >= r.count)
            return;
        next.resize(r.count, NONE);
        for (std::uint32_t t = upTo; t < r.count; ++t)
        {
            if ((used + 1) * 2 > table.size())
                grow(r);
            const std::uint32_t *tp = r.tuple(t);
            const std::uint64_t h = hashKeyOf(tp, cols);
            const std::size_t pos = probe(table, h, [&](std::uint32_t head) {
                const std::uint32_t *hp = r.tuple(head);
                for (std::uint32_t c : cols)
                    if (hp[c] != tp[c])
                        return false;
                return true;
            });
            // a new key starts a chain; a known key's chain gets t as its new head
            if (table[pos] == 0)
                ++used;
            else
                next[t] = static_cast<std::uint32_t>(table[pos]) - 1;
            table[pos] = entry(h, t);
        }
        upTo = r.count;
    }

    std::uint32_t Index::find(const Relation &r, const std::uint32_t *key) const
    {
        if (table.empty())
            return NONE;
        const std::uint64_t e = table[probe(table, hashTuple(key, cols.size()), [&](std::uint32_t head) {
            const std::uint32_t *hp = r.tuple(head);
            for (std::size_t k = 0; k < cols.size(); ++k)
                if (hp[cols[k]] != key[k])
                    return false;
            return true;
        })];
        return e == 0 ? NONE : static_cast<std::uint32_t>(e) - 1;
    }
}  // namespace ompl_semantic::datalog::detail
