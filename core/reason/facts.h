#pragma once

#include "model/types.h"

#include <QList>

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace sema::reason {

using FactId = std::int32_t;
constexpr FactId NoFact = -1;

// A ground atom: a predicate applied to terms (a prop, or a fact no prop
// stores, such as an effect or a derived fact).
struct Fact
{
    Id predicate = 0;
    QList<Id> terms;
    friend bool operator==(const Fact &, const Fact &) = default;
};

// Every ground fact the reasoner has met, interned to a dense index so that
// states, plans and graphs are arrays and bitsets of ints. Terms are stored
// flat, one slice per fact.
class FactTable final
{
public:
    FactId find(Id predicate, std::span<const Id> terms) const;
    FactId intern(Id predicate, std::span<const Id> terms);
    FactId intern(const Fact &f) { return intern(f.predicate, {f.terms.cbegin(), f.terms.cend()}); }

    qsizetype size() const { return static_cast<qsizetype>(m_predicate.size()); }
    Id predicate(FactId f) const { return m_predicate[f]; }
    std::span<const Id> terms(FactId f) const
    {
        return {m_terms.data() + m_offset[f], m_terms.data() + m_offset[f + 1]};
    }
    Fact fact(FactId f) const;

private:
    static std::uint64_t hash(Id predicate, std::span<const Id> terms);
    bool equal(FactId f, Id predicate, std::span<const Id> terms) const;

    std::vector<Id> m_predicate;
    std::vector<Id> m_terms;
    std::vector<std::size_t> m_offset{0};
    std::unordered_multimap<std::uint64_t, FactId> m_index;
};

// Facts with their validity (1..100): a state of the world as the planner
// sees it. A fact not in it is false (closed world).
using Validities = std::unordered_map<FactId, int>;

inline int validityOf(const Validities &state, FactId f)
{
    const auto it = state.find(f);
    return it == state.end() ? 0 : it->second;
}

} // namespace sema::reason
