#include "reason/derived.h"

#include "reason/world.h"

#include <algorithm>

namespace sema::reason {

Derivations::Derivations(const World &world, const Grounding &g)
    : m_world(world)
    , m_g(g)
{
    for (const GroundRule &r : g.derivations)
        for (FactId h : r.add)
            m_byHead[h].push_back(&r);
    if (m_byHead.empty())
        return;
    for (const auto &[f, v] : g.initial)
        m_baseable.insert(f);
    for (const GroundRule &a : g.actions)
        m_baseable.insert(a.add.begin(), a.add.end());
}

std::vector<Support> combine(const std::vector<Support> &a,
                             const std::vector<Support> &b,
                             std::size_t cap,
                             bool &truncated)
{
    std::vector<Support> out;
    for (const Support &x : a)
        for (const Support &y : b) {
            if (out.size() == cap) {
                truncated = true;
                return out;
            }
            Support s = x;
            s.staticMin = std::min(x.staticMin, y.staticMin);
            for (const auto &[f, need] : y.facts) {
                auto it = std::find_if(s.facts.begin(), s.facts.end(),
                                       [f = f](const auto &e) { return e.first == f; });
                if (it == s.facts.end())
                    s.facts.emplace_back(f, need);
                else
                    it->second = std::max(it->second, need);
            }
            out.push_back(std::move(s));
        }
    return out;
}

const std::vector<Support> &Derivations::supports(FactId f)
{
    if (const auto it = m_memo.find(f); it != m_memo.end())
        return it->second;
    std::vector<Support> out;
    if (m_baseable.contains(f) || !derivable(f))
        out.push_back(Support{{{f, 0}}, 100});
    // A derivation through f itself adds no way f can hold.
    if (derivable(f) && !m_visiting.contains(f)) {
        m_visiting.insert(f);
        for (const GroundRule *r : m_byHead.at(f)) {
            std::vector<Support> ways{Support{}};
            for (FactId q : r->pre) {
                if (m_g.isStatic(m_world.facts(), q)) {
                    const auto v = m_g.initial.find(q);
                    for (Support &s : ways)
                        s.staticMin = std::min(s.staticMin, v == m_g.initial.end() ? 0 : v->second);
                    continue;
                }
                std::vector<Support> of = supports(q);
                for (Support &s : of)
                    for (auto &[fact, need] : s.facts)
                        need = std::max(need, r->threshold); // r reads q at its threshold
                ways = combine(ways, of, MaxSupports, m_truncated);
            }
            for (Support &s : ways)
                if (out.size() < MaxSupports)
                    out.push_back(std::move(s));
                else
                    m_truncated = true;
        }
        m_visiting.erase(f);
    }
    return m_memo.emplace(f, std::move(out)).first->second;
}

Validities Derivations::close(const Validities &base) const
{
    Validities state = base;
    for (bool changed = !empty(); changed;) {
        changed = false;
        for (const GroundRule &r : m_g.derivations) {
            int v = 100;
            for (FactId p : r.pre) {
                const auto it = state.find(p);
                v = it == state.end() || it->second < r.threshold ? 0 : std::min(v, it->second);
            }
            if (v == 0)
                continue;
            for (FactId h : r.add) {
                int &cur = state[h];
                if (cur < v) {
                    cur = v;
                    changed = true;
                }
            }
        }
    }
    return state;
}

} // namespace sema::reason
