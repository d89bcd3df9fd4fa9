// GraphPlan's backward search: the plan extraction of PlanningGraph.
#include "reason/graphplan.h"

#include <algorithm>

namespace sema::reason {

void PlanningGraph::NoGoods::insert(const std::vector<int> &sorted)
{
    int node = 0;
    for (int f : sorted) {
        auto &children = m_nodes[static_cast<std::size_t>(node)].children;
        auto it = std::lower_bound(children.begin(), children.end(), std::pair{f, -1});
        if (it != children.end() && it->first == f) {
            node = it->second;
            continue;
        }
        const int child = static_cast<int>(m_nodes.size());
        children.insert(it, {f, child});
        m_nodes.push_back(Node{}); // invalidates `children`: not used after this
        node = child;
    }
    if (m_nodes[static_cast<std::size_t>(node)].set < 0) {
        m_nodes[static_cast<std::size_t>(node)].set = static_cast<int>(m_sets.size());
        m_sets.push_back(sorted);
    }
}

int PlanningGraph::NoGoods::find(const Node &n, const std::vector<int> &g, std::size_t from) const
{
    if (n.set >= 0)
        return n.set;
    // The children whose fact is in g at or after `from`: a merge of two sorted lists.
    auto c = n.children.begin();
    for (std::size_t i = from; i < g.size() && c != n.children.end();) {
        if (c->first < g[i]) {
            ++c;
        } else if (g[i] < c->first) {
            ++i;
        } else {
            if (const int s = find(m_nodes[static_cast<std::size_t>(c->second)], g, i + 1); s >= 0)
                return s;
            ++c;
            ++i;
        }
    }
    return -1;
}

const std::vector<int> *PlanningGraph::NoGoods::subsetOf(const std::vector<int> &sorted) const
{
    const int s = find(m_nodes.front(), sorted, 0);
    return s < 0 ? nullptr : &m_sets[static_cast<std::size_t>(s)];
}

namespace {

void addOnce(std::vector<int> &set, int x)
{
    if (std::find(set.begin(), set.end(), x) == set.end())
        set.push_back(x);
}

} // namespace

bool PlanningGraph::assign(int level,
                           const std::vector<int> &order,
                           std::size_t next,
                           std::vector<int> &owner,
                           std::vector<Choice> &chosen,
                           std::vector<int> &conflict)
{
    while (next < order.size() && owner[next] >= 0)
        ++next;
    if (next == order.size()) {
        std::vector<int> sub;
        for (const Choice &c : chosen)
            sub.insert(sub.end(), pre(c.action).begin(), pre(c.action).end());
        std::sort(sub.begin(), sub.end());
        sub.erase(std::unique(sub.begin(), sub.end()), sub.end());
        std::vector<int> &step = m_chosenAt[static_cast<std::size_t>(level - 1)];
        step.clear();
        for (const Choice &c : chosen)
            step.push_back(c.action);
        std::vector<int> below;
        if (extract(level - 1, sub, below))
            return true;
        // The goals here whose achievers need what failed below.
        for (const Choice &c : chosen)
            for (int f : below)
                if (std::binary_search(pre(c.action).begin(), pre(c.action).end(), f)) {
                    addOnce(conflict, c.goal);
                    break;
                }
        return false;
    }
    const int i = static_cast<int>(next);
    const int g = order[next];
    std::vector<int> why{i};
    enum class Tried { Found, Failed, Backjump };
    auto tryAchiever = [&](int a) {
        for (const Choice &c : chosen)
            if (actionsMutex(level - 1, a, c.action)) {
                addOnce(why, c.goal);
                return Tried::Failed;
            }
        ++m_counters.searchNodes;
        std::vector<std::size_t> covered;
        for (std::size_t j = next; j < order.size(); ++j)
            if (owner[j] < 0 && std::binary_search(add(a).begin(), add(a).end(), order[j])) {
                owner[j] = i;
                covered.push_back(j);
            }
        chosen.push_back({a, i});
        std::vector<int> deeper;
        const bool ok = assign(level, order, next, owner, chosen, deeper);
        chosen.pop_back();
        for (std::size_t j : covered)
            owner[j] = -1;
        if (ok)
            return Tried::Found;
        // Goals the choice of a covered count as this goal's choice.
        bool involved = false;
        for (int j : deeper) {
            if (j == i ||
                std::find(covered.begin(), covered.end(), std::size_t(j)) != covered.end())
                involved = true;
            else
                addOnce(why, j);
        }
        if (involved)
            return Tried::Failed;
        // Whatever achieves g, that failure stays: backjump past g.
        why = std::move(deeper);
        return Tried::Backjump;
    };
    Tried t = m_factLevel[g] <= level - 1 ? tryAchiever(m_actions + g) : Tried::Failed;
    for (std::size_t k = 0; t == Tried::Failed && k < m_adders[g].size() && !cancelled(); ++k)
        if (const int a = m_adders[g][k]; m_actionLevel[a] <= level - 1)
            t = tryAchiever(a);
    if (t == Tried::Found)
        return true;
    conflict = std::move(why);
    return false;
}

bool PlanningGraph::extract(int level, const std::vector<int> &goals, std::vector<int> &conflict)
{
    if (level == 0)
        return true; // goals present at level 0 are initial facts
    NoGoods &noGoods = m_noGoods[static_cast<std::size_t>(level)];
    if (const std::vector<int> *known = noGoods.subsetOf(goals)) {
        conflict = *known;
        return false;
    }
    // The hardest goals (latest to appear) first: they fail soonest.
    std::vector<int> order = goals;
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return m_factLevel[a] > m_factLevel[b]; });
    std::vector<int> owner(order.size(), -1);
    std::vector<Choice> chosen;
    std::vector<int> why;
    if (assign(level, order, 0, owner, chosen, why))
        return true;
    conflict.clear();
    for (int j : why)
        conflict.push_back(order[static_cast<std::size_t>(j)]);
    std::sort(conflict.begin(), conflict.end());
    if (!cancelled()) {
        noGoods.insert(conflict);
        ++m_counters.noGoods;
    }
    return false;
}

} // namespace sema::reason
