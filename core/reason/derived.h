#pragma once

#include "reason/facts.h"
#include "reason/grounding.h"

#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace sema::reason {

class World;

// One way a fact can hold in a state: every one of `facts` holds with at
// least its required validity; `staticMin` is the lowest validity of the
// static facts the derivations read (a cap on what the fact can get).
struct Support
{
    std::vector<std::pair<FactId, int>> facts; // fluent fact, least validity it needs
    int staticMin = 100;
};

// Every support of a joined with every one of b (each fact at the higher of
// its needs), at most cap of them; truncated is set when some were dropped.
std::vector<Support> combine(const std::vector<Support> &a,
                             const std::vector<Support> &b,
                             std::size_t cap,
                             bool &truncated);

// Logic rules over facts that actions change: their heads are derived facts,
// true in a state exactly when some derivation holds there (positive rules:
// the state is always closed under them, and a derived fact does not outlive
// what it was derived from). The planner compiles a derived precondition
// into its supports — the sets of non-derived facts it follows from —
// and the simulation closes every state under the derivations.
class Derivations final
{
public:
    Derivations(const World &world, const Grounding &g);

    bool empty() const { return m_byHead.empty(); }
    bool derivable(FactId f) const { return m_byHead.contains(f); }
    // The ways f can hold: itself, when the context or an action can make it
    // true, and each derivation, expanded down to such facts. At most
    // MaxSupports of them; truncated() tells when some were dropped.
    const std::vector<Support> &supports(FactId f);
    static constexpr std::size_t MaxSupports = 64;
    bool truncated() const { return m_truncated; }

    // base closed under the derivations: each derived fact at the highest
    // validity a derivation gives it (the minimum of what it reads, when that
    // reaches the rule's threshold); base facts keep theirs unless lower.
    Validities close(const Validities &base) const;

private:
    const World &m_world;
    const Grounding &m_g;
    std::unordered_map<FactId, std::vector<const GroundRule *>> m_byHead;
    std::unordered_set<FactId> m_baseable;
    std::unordered_map<FactId, std::vector<Support>> m_memo;
    std::unordered_set<FactId> m_visiting;
    bool m_truncated = false;
};

} // namespace sema::reason
