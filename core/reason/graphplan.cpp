#include "reason/graphplan.h"

#include <queue>

#include <algorithm>
#include <bit>
#include <iterator>
#include <optional>
#include <tuple>
#include <unordered_set>

namespace sema::reason {

namespace {

std::uint64_t pairKey(int p, int q)
{
    if (p > q)
        std::swap(p, q);
    return (static_cast<std::uint64_t>(p) << 32) | static_cast<std::uint32_t>(q);
}

bool intersects(std::span<const int> a, std::span<const int> b)
{
    auto i = a.begin(), j = b.begin();
    while (i != a.end() && j != b.end()) {
        if (*i < *j)
            ++i;
        else if (*j < *i)
            ++j;
        else
            return true;
    }
    return false;
}

} // namespace

PlanningGraph::PlanningGraph(StripsTask task)
    : m_task(std::move(task))
{
    const int n = m_task.facts;
    m_actions = static_cast<int>(m_task.actions.size());
    // Facts no action adds or deletes never change: true ones leave the
    // preconditions, and an action needing a false one can never apply.
    std::vector<char> changes(n, 0), initially(n, 0);
    for (const StripsAction &a : m_task.actions) {
        for (int f : a.add)
            changes[f] = 1;
        for (int f : a.del)
            changes[f] = 1;
    }
    for (int f : m_task.init)
        initially[f] = 1;
    std::vector<char> impossible(m_actions, 0);
    for (int i = 0; i < m_actions; ++i) {
        std::vector<int> &pre = m_task.actions[i].pre;
        for (int f : pre)
            if (!changes[f] && !initially[f])
                impossible[i] = 1;
        std::erase_if(pre, [&](int f) { return !changes[f]; });
    }

    m_selfFact.resize(n);
    for (int f = 0; f < n; ++f)
        m_selfFact[f] = f;
    m_adders.resize(n);
    m_consumers.resize(n);
    for (int i = 0; i < m_actions; ++i) {
        if (impossible[i])
            continue;
        for (int f : m_task.actions[i].add)
            m_adders[f].push_back(i);
        for (int f : m_task.actions[i].pre)
            m_consumers[f].push_back(i);
    }
    m_factLevel.assign(n, Never);
    m_actionLevel.assign(m_actions, Never);
    m_missing.resize(m_actions);
    for (int f : m_task.init)
        if (m_factLevel[f] == Never) {
            m_factLevel[f] = 0;
            m_present.push_back(f);
        }
    for (int i = 0; i < m_actions; ++i) {
        int missing = impossible[i] ? Never : 0;
        if (!impossible[i])
            for (int f : m_task.actions[i].pre)
                missing += m_factLevel[f] == Never;
        m_missing[i] = missing;
        if (missing == 0)
            m_pending.push_back(i);
    }
    m_mutex.assign(n, Row((n + 63) / 64, 0));
    m_noGoods.resize(1);
}

void PlanningGraph::setBit(int p, int q, bool on)
{
    const std::uint64_t mq = std::uint64_t(1) << (q & 63), mp = std::uint64_t(1) << (p & 63);
    if (on) {
        m_mutex[p][q >> 6] |= mq;
        m_mutex[q][p >> 6] |= mp;
    } else {
        m_mutex[p][q >> 6] &= ~mq;
        m_mutex[q][p >> 6] &= ~mp;
    }
}

bool PlanningGraph::factsMutex(int level, int p, int q) const
{
    if (p == q || m_factLevel[p] > level || m_factLevel[q] > level)
        return false;
    if (bit(p, q))
        return true;
    if (level >= m_levels)
        return false; // every pair removed so far was removed at or below m_levels
    const auto it = m_removedAt.find(pairKey(p, q));
    return it != m_removedAt.end() && level < it->second;
}

bool PlanningGraph::interfere(int a, int b) const
{
    return intersects(del(a), pre(b)) || intersects(del(a), add(b)) || intersects(del(b), pre(a)) ||
           intersects(del(b), add(a));
}

bool PlanningGraph::stableActionsMutex(int a, int b) const
{
    const int all = m_actions + m_task.facts;
    if (m_stableMutex.empty())
        m_stableMutex.resize(static_cast<std::size_t>(all));
    Row &row = m_stableMutex[static_cast<std::size_t>(a)];
    if (row.empty()) {
        // Two bits per entry: known, and mutex.
        row.assign(static_cast<std::size_t>((2 * all + 63) / 64), 0);
    }
    const std::size_t known = static_cast<std::size_t>(2 * b), mutex = known + 1;
    if (!((row[known >> 6] >> (known & 63)) & 1)) {
        bool m = interfere(a, b);
        for (std::size_t i = 0; !m && i < pre(a).size(); ++i)
            for (int q : pre(b))
                if (factsMutex(m_levels, pre(a)[i], q)) {
                    m = true;
                    break;
                }
        row[known >> 6] |= std::uint64_t(1) << (known & 63);
        if (m)
            row[mutex >> 6] |= std::uint64_t(1) << (mutex & 63);
    }
    return (row[mutex >> 6] >> (mutex & 63)) & 1;
}

bool PlanningGraph::actionsMutex(int level, int a, int b) const
{
    if (a == b)
        return false;
    // 4096 actions and no-ops: 4 MB of rows at most.
    if (m_levelOff >= 0 && level >= m_levelOff && m_actions + m_task.facts <= 4096)
        return stableActionsMutex(a, b);
    if (interfere(a, b))
        return true;
    for (int p : pre(a))
        for (int q : pre(b))
            if (factsMutex(level, p, q))
                return true;
    return false;
}

// Not mutex at level+1 iff some pair of their achievers at action level
// `level` is not mutex (one action adding both counts as such a pair).
bool PlanningGraph::factsMutexAfter(int level, int p, int q)
{
    auto achievers = [&](int f, std::vector<int> &out) {
        out.clear();
        if (m_factLevel[f] <= level)
            out.push_back(m_actions + f); // the no-op first: it is the usual witness
        for (int a : m_adders[f])
            if (m_actionLevel[a] <= level)
                out.push_back(a);
    };
    static thread_local std::vector<int> ap, aq;
    achievers(p, ap);
    achievers(q, aq);
    for (int a : ap)
        for (int b : aq) {
            ++m_counters.mutexChecks;
            if (a == b || !actionsMutex(level, a, b))
                return false;
        }
    return true;
}

bool PlanningGraph::expand()
{
    const int k = m_levels;
    std::vector<int> newActions;
    std::erase_if(m_pending, [&](int a) {
        const std::span<const int> p = pre(a);
        for (std::size_t i = 0; i < p.size(); ++i)
            for (std::size_t j = i + 1; j < p.size(); ++j)
                if (factsMutex(k, p[i], p[j]))
                    return false;
        m_actionLevel[a] = k;
        newActions.push_back(a);
        return true;
    });
    std::vector<int> newFacts;
    for (int a : newActions)
        for (int f : add(a))
            if (m_factLevel[f] == Never) {
                m_factLevel[f] = k + 1;
                newFacts.push_back(f);
                for (int c : m_consumers[f])
                    if (--m_missing[c] == 0)
                        m_pending.push_back(c);
            }

    // Pairs mutex at k that stop being mutex at k+1: only a pair of achievers
    // that is new at action level k can witness it, either because an
    // achiever is new, or because a pair of their preconditions stopped
    // being mutex at k.
    std::vector<std::pair<int, int>> removed;
    auto release = [&](int p, int q) {
        if (p == q || !bit(p, q))
            return;
        setBit(p, q, false);
        m_removedAt[pairKey(p, q)] = k + 1;
        removed.emplace_back(p, q);
    };
    std::vector<int> fresh = newActions; // and the no-ops of the facts new at k
    for (int f : m_present)
        if (m_factLevel[f] == k && k > 0)
            fresh.push_back(m_actions + f);
    std::vector<int> partners;
    for (int a : fresh)
        for (int p : add(a)) {
            if (m_factLevel[p] > k)
                continue; // new at k+1: computed below
            partners.clear();
            const Row &row = m_mutex[p];
            for (std::size_t w = 0; w < row.size(); ++w)
                for (std::uint64_t bits = row[w]; bits; bits &= bits - 1)
                    partners.push_back(static_cast<int>(w * 64 + std::countr_zero(bits)));
            for (int q : partners) {
                bool witness = std::binary_search(add(a).begin(), add(a).end(), q);
                for (std::size_t i = 0; !witness && i < m_adders[q].size(); ++i) {
                    const int b = m_adders[q][i];
                    witness = m_actionLevel[b] <= k && !actionsMutex(k, a, b);
                }
                if (!witness && m_factLevel[q] <= k)
                    witness = !actionsMutex(k, a, m_actions + q);
                ++m_counters.mutexChecks;
                if (witness)
                    release(p, q);
            }
        }
    for (const auto &[x, y] : m_lastRemoved) {
        auto users = [&](int f, std::vector<int> &out) {
            out.assign(1, m_actions + f);
            for (int c : m_consumers[f])
                if (m_actionLevel[c] < k)
                    out.push_back(c);
        };
        static thread_local std::vector<int> ux, uy;
        users(x, ux);
        users(y, uy);
        for (int a : ux)
            for (int b : uy) {
                if (a == b || actionsMutex(k, a, b))
                    continue;
                for (int p : add(a))
                    for (int q : add(b))
                        if (m_factLevel[p] <= k && m_factLevel[q] <= k)
                            release(p, q);
            }
    }
    // Facts new at k+1 against every fact present there.
    const std::size_t old = m_present.size();
    m_present.insert(m_present.end(), newFacts.begin(), newFacts.end());
    for (std::size_t i = old; i < m_present.size(); ++i) {
        const int p = m_present[i];
        for (std::size_t j = 0; j < i; ++j) {
            const int q = m_present[j];
            if (factsMutexAfter(k, p, q))
                setBit(p, q, true);
        }
    }
    m_lastRemoved = std::move(removed);
    m_levels = k + 1;
    m_noGoods.resize(m_levels + 1);
    const bool changed = !newActions.empty() || !newFacts.empty() || !m_lastRemoved.empty();
    if (!changed)
        m_levelOff = k;
    return changed;
}

bool PlanningGraph::goalsReachable(int level) const
{
    const std::vector<int> &g = m_task.goal;
    for (std::size_t i = 0; i < g.size(); ++i) {
        if (m_factLevel[g[i]] > level)
            return false;
        for (std::size_t j = i + 1; j < g.size(); ++j)
            if (factsMutex(level, g[i], g[j]))
                return false;
    }
    return true;
}

PlanningGraph::Outcome PlanningGraph::solve(const GraphPlanOptions &options)
{
    m_cancel = options.cancel;
    m_plan.clear();
    int level = 0;
    std::optional<std::size_t> noGoodsAtLevelOff;
    for (;;) {
        if (cancelled())
            return Outcome::Cancelled;
        if (goalsReachable(level)) {
            if (m_noGoods.size() < static_cast<std::size_t>(level) + 1)
                m_noGoods.resize(static_cast<std::size_t>(level) + 1);
            m_chosenAt.assign(static_cast<std::size_t>(level), {});
            std::vector<int> conflict;
            if (extract(level, m_task.goal, conflict)) {
                for (auto &step : m_chosenAt) {
                    std::erase_if(step, [&](int a) { return a >= m_actions; });
                    std::sort(step.begin(), step.end());
                }
                m_plan = m_chosenAt;
                return Outcome::Found;
            }
            if (cancelled())
                return Outcome::Cancelled;
            // Blum & Furst's termination: past level-off, a stage that adds
            // no no-good at the level-off level. Their proof needs the memos
            // to be the failed goal sets themselves; ours are the smaller
            // conflict sets, so the stall only calls for the proof: a
            // search of every reachable state.
            if (m_levelOff >= 0 && level > m_levelOff && !m_solvable) {
                const std::size_t now = m_noGoods[static_cast<std::size_t>(m_levelOff)].size();
                if (noGoodsAtLevelOff == now) {
                    const std::optional<bool> reachable = goalStateReachable(options.stateLimit);
                    if (reachable == false)
                        return Outcome::NoPlan;
                    m_solvable = true; // or too many states to tell: search on
                }
                noGoodsAtLevelOff = now;
            }
        } else if (m_levelOff >= 0 && level >= m_levelOff) {
            return Outcome::NoPlan; // the goals never appear together
        }
        if (level >= options.maxLevels)
            return Outcome::LengthExceeded;
        ++level;
        if (m_levelOff < 0 && m_levels < level) {
            expand();
            if (options.progress)
                options.progress(
                    m_levels, static_cast<int>(m_present.size()),
                    static_cast<int>(std::count_if(m_actionLevel.begin(), m_actionLevel.end(),
                                                   [](int l) { return l != Never; })));
        }
        if (m_noGoods.size() < static_cast<std::size_t>(level) + 1)
            m_noGoods.resize(static_cast<std::size_t>(level) + 1);
    }
}

std::optional<bool> PlanningGraph::goalStateReachable(std::size_t limit) const
{
    // Greedy best-first over the states (sorted fact lists), fewest unmet
    // goals first: it finds a goal state soon when there is one, and visits
    // every reachable state when there is none.
    struct Hash
    {
        std::size_t operator()(const std::vector<int> &v) const
        {
            std::size_t h = v.size();
            for (int x : v)
                h ^= static_cast<std::size_t>(x) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
            return h;
        }
    };
    const std::vector<int> &goal = m_task.goal;
    auto unmet = [&](const std::vector<int> &s) {
        int n = 0;
        for (int g : goal)
            n += !std::binary_search(s.begin(), s.end(), g);
        return n;
    };
    std::vector<int> start = m_task.init;
    std::sort(start.begin(), start.end());
    start.erase(std::unique(start.begin(), start.end()), start.end());
    std::unordered_set<std::vector<int>, Hash> seen{start};
    using Entry = std::tuple<int, std::size_t, std::vector<int>>; // unmet, order, state
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    std::size_t order = 0;
    open.emplace(unmet(start), order++, start);
    while (!open.empty()) {
        const auto [h, o, s] = open.top();
        open.pop();
        if (h == 0)
            return true;
        if (cancelled())
            return std::nullopt;
        for (int a = 0; a < m_actions; ++a) {
            const StripsAction &act = m_task.actions[a];
            if (m_missing[a] == Never ||
                !std::includes(s.begin(), s.end(), act.pre.begin(), act.pre.end()))
                continue;
            std::vector<int> t, u;
            std::set_difference(s.begin(), s.end(), act.del.begin(), act.del.end(),
                                std::back_inserter(t));
            std::set_union(t.begin(), t.end(), act.add.begin(), act.add.end(),
                           std::back_inserter(u));
            if (!seen.insert(u).second)
                continue;
            if (seen.size() > limit)
                return std::nullopt;
            const int hu = unmet(u);
            open.emplace(hu, order++, std::move(u));
        }
    }
    return false;
}

} // namespace sema::reason
