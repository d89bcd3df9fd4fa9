#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

namespace sema::reason {

// A propositional STRIPS task over facts 0..facts-1: what GraphPlan searches.
struct StripsAction
{
    std::vector<int> pre, add, del; // sorted, distinct
};

struct StripsTask
{
    int facts = 0;
    std::vector<StripsAction> actions;
    std::vector<int> init, goal;
};

struct GraphPlanOptions
{
    int maxLevels = 100000; // give up (LengthExceeded) past this many steps
    // The proof that there is no plan searches at most this many states.
    std::size_t stateLimit = 2'000'000;
    const std::atomic<bool> *cancel = nullptr;
    // Called after each level is built: level, facts and actions present.
    std::function<void(int, int, int)> progress;
};

// GraphPlan (Blum & Furst 1997): a planning graph of fact and action levels
// with no-ops and mutexes, searched backwards from the goals with memoised
// no-goods, ended by level-off so that "no plan" is proved.
//
// Levels are not copied: a fact or an action is present from the level it
// first appears at, and a mutex pair records the level it stopped being one
// (mutexes only go away as levels grow), so any level can be asked about.
// Fact mutexes are a bitset per fact; after the first levels only the pairs
// whose achievers changed are looked at again.
class PlanningGraph final
{
public:
    enum class Outcome { Found, NoPlan, Cancelled, LengthExceeded };

    explicit PlanningGraph(StripsTask task);

    // Builds levels and extracts; plan() holds the steps when Found.
    Outcome solve(const GraphPlanOptions &options = {});

    const StripsTask &task() const { return m_task; }
    // Per level, the actions of a parallel plan (no-ops left out).
    const std::vector<std::vector<int>> &plan() const { return m_plan; }
    int levelsBuilt() const { return m_levels; }
    // The level from which the graph stays the same, or -1 if it has not levelled off.
    int levelOff() const { return m_levelOff; }
    static constexpr int Never = INT32_MAX;
    int factLevel(int f) const { return m_factLevel[f]; }
    int actionLevel(int a) const { return m_actionLevel[a]; }
    bool factsMutex(int level, int p, int q) const;
    bool actionsMutex(int level, int a, int b) const;

    struct Counters
    {
        std::int64_t mutexChecks = 0, searchNodes = 0, noGoods = 0;
    };
    const Counters &counters() const { return m_counters; }

private:
    using Row = std::vector<std::uint64_t>;
    std::span<const int> pre(int x) const
    {
        return x < m_actions ? std::span<const int>(m_task.actions[x].pre)
                             : std::span<const int>(&m_selfFact[x - m_actions], 1);
    }
    std::span<const int> add(int x) const
    {
        return x < m_actions ? std::span<const int>(m_task.actions[x].add)
                             : std::span<const int>(&m_selfFact[x - m_actions], 1);
    }
    std::span<const int> del(int x) const
    {
        return x < m_actions ? std::span<const int>(m_task.actions[x].del) : std::span<const int>();
    }
    // Past level-off the action mutexes no longer change: kept as bitset rows,
    // each computed when first asked for (not for graphs too large for it).
    bool stableActionsMutex(int a, int b) const;
    bool interfere(int a, int b) const;
    bool bit(int p, int q) const { return (m_mutex[p][q >> 6] >> (q & 63)) & 1; }
    void setBit(int p, int q, bool on);
    // Is the pair (p, q) mutex at level+1, given action level `level`?
    bool factsMutexAfter(int level, int p, int q);
    bool expand(); // builds the next level; false when nothing changed
    bool goalsReachable(int level) const;
    // Backward search with explanation-based learning and dependency-directed
    // backtracking (Kambhampati 2000): a failure returns the goals that
    // explain it, which become the no-good memoised (smaller than the goal
    // set, so it prunes more), and a choice that the explanation does not
    // involve is not retried. On failure, conflict holds a subset of goals.
    bool extract(int level, const std::vector<int> &goals, std::vector<int> &conflict);
    struct Choice
    {
        int action;
        int goal; // the index (in the level's goal order) it was chosen for
    };
    bool assign(int level,
                const std::vector<int> &order,
                std::size_t next,
                std::vector<int> &owner,
                std::vector<Choice> &chosen,
                std::vector<int> &conflict);
    // Whether a state holding the goals is reachable at all; nullopt past
    // `limit` states (or when cancelled).
    std::optional<bool> goalStateReachable(std::size_t limit) const;
    bool cancelled() const { return m_cancel && m_cancel->load(std::memory_order_relaxed); }

    StripsTask m_task;
    int m_actions = 0; // real actions; x >= m_actions is the no-op of fact x - m_actions
    std::vector<std::vector<int>> m_adders, m_consumers;
    std::vector<int> m_factLevel, m_actionLevel, m_missing, m_selfFact;
    std::vector<int> m_pending; // actions whose preconditions are all present
    std::vector<Row> m_mutex;   // current fact mutexes (at the newest level)
    std::unordered_map<std::uint64_t, int> m_removedAt; // pair -> first level not mutex
    std::vector<std::pair<int, int>> m_lastRemoved;     // pairs removed at the newest level
    std::vector<int> m_present;                         // facts present at the newest level
    int m_levels = 0, m_levelOff = -1;
    bool m_solvable = false;                // a goal state is known to be reachable
    mutable std::vector<Row> m_stableMutex; // per action or no-op; empty until computed
    const std::atomic<bool> *m_cancel = nullptr;

    // No-goods of one level: sets of facts that cannot all hold there. A trie
    // of sorted sets, asked whether a goal set contains any of them.
    class NoGoods
    {
    public:
        void insert(const std::vector<int> &sorted);
        const std::vector<int> *subsetOf(const std::vector<int> &sorted) const;
        std::size_t size() const { return m_sets.size(); }

    private:
        struct Node
        {
            std::vector<std::pair<int, int>> children; // (fact, node), by fact
            int set = -1;                              // index into m_sets when one ends here
        };
        int find(const Node &n, const std::vector<int> &g, std::size_t from) const;
        std::vector<Node> m_nodes{Node{}};
        std::vector<std::vector<int>> m_sets;
    };
    std::vector<NoGoods> m_noGoods; // per level
    std::vector<std::vector<int>> m_plan;
    std::vector<std::vector<int>> m_chosenAt; // per level, during extraction
    Counters m_counters;
};

} // namespace sema::reason
