#include "reason/facts.h"

#include <algorithm>

namespace sema::reason {

std::uint64_t FactTable::hash(Id predicate, std::span<const Id> terms)
{
    // FNV-1a over the IDs: facts are short, a few words each.
    std::uint64_t h = 1469598103934665603ULL ^ static_cast<std::uint64_t>(predicate);
    for (Id t : terms) {
        h ^= static_cast<std::uint64_t>(t) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
        h *= 1099511628211ULL;
    }
    return h;
}

bool FactTable::equal(FactId f, Id predicate, std::span<const Id> terms) const
{
    const std::span<const Id> mine = this->terms(f);
    return m_predicate[f] == predicate &&
           std::equal(mine.begin(), mine.end(), terms.begin(), terms.end());
}

FactId FactTable::find(Id predicate, std::span<const Id> terms) const
{
    auto [from, to] = m_index.equal_range(hash(predicate, terms));
    for (auto it = from; it != to; ++it)
        if (equal(it->second, predicate, terms))
            return it->second;
    return NoFact;
}

FactId FactTable::intern(Id predicate, std::span<const Id> terms)
{
    const std::uint64_t h = hash(predicate, terms);
    auto [from, to] = m_index.equal_range(h);
    for (auto it = from; it != to; ++it)
        if (equal(it->second, predicate, terms))
            return it->second;
    const auto id = static_cast<FactId>(m_predicate.size());
    m_predicate.push_back(predicate);
    m_terms.insert(m_terms.end(), terms.begin(), terms.end());
    m_offset.push_back(m_terms.size());
    m_index.emplace(h, id);
    return id;
}

Fact FactTable::fact(FactId f) const
{
    const std::span<const Id> t = terms(f);
    return Fact{m_predicate[f], QList<Id>(t.begin(), t.end())};
}

} // namespace sema::reason
