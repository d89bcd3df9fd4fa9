#include "reason/whynot.h"

#include "reason/derived.h"
#include "reason/grounding.h"
#include "reason/planner.h"
#include "reason/world.h"

#include <QCoreApplication>
#include <QHash>

#include <algorithm>
#include <deque>
#include <limits>

namespace sema::reason {

namespace {

class Tr
{
    Q_DECLARE_TR_FUNCTIONS(WhyNot)
};

// How deep and how wide the reasons for an unreachable goal go: enough to
// reach the root cause in a model like the sample, short enough to read.
constexpr int MaxDepth = 4;
constexpr std::size_t MaxWhy = 16;
constexpr int MaxBlockers = 3;
// The bindings of one Effect+ statement ranked before the blockers are chosen.
constexpr int MaxCandidates = 50;

PreconditionVerdict judge(const Validities &state, FactId f, int threshold)
{
    PreconditionVerdict v;
    v.fact = f;
    v.threshold = threshold;
    const auto it = state.find(f);
    if (it == state.end())
        return v; // Missing
    v.validity = it->second;
    v.kind = it->second >= threshold ? PreconditionVerdict::Kind::Holds
                                     : PreconditionVerdict::Kind::BelowThreshold;
    return v;
}

int failures(const GroundRule &g, const Validities &state)
{
    int n = 0;
    for (FactId p : g.pre)
        n += judge(state, p, g.threshold).kind == PreconditionVerdict::Kind::Holds ? 0 : 1;
    return n;
}

} // namespace

int BindingExplanation::failing() const
{
    int n = static_cast<int>(mismatches.size());
    for (const PreconditionVerdict &v : preconditions)
        n += v.kind == PreconditionVerdict::Kind::Holds ? 0 : 1;
    return n;
}

Validities plannerState(World &world, const Grounding &g)
{
    return Derivations(world, g).close(g.initial);
}

Validities plannerState(World &world, const QList<Id> &context)
{
    return plannerState(world, ground(world, world.context(context)));
}

RuleExplanation explainRule(World &world,
                            const Rule &rule,
                            const Validities &state,
                            const QList<std::optional<Id>> &fixed,
                            int maxBindings)
{
    RuleExplanation out;
    out.rule = rule.id;
    out.threshold = rule.effectiveThreshold();
    const qsizetype n = rule.params.size();
    if (!fixed.isEmpty() && fixed.size() != n) {
        out.error =
            Tr::tr("%1 takes %n parameter(s)", nullptr, static_cast<int>(n)).arg(rule.name) +
            Tr::tr(", %n term(s) given", nullptr, static_cast<int>(fixed.size()));
        return out;
    }
    // The terms every binding shares (constants, pinned terms); the free
    // parameters range over their types.
    QList<Id> terms(n, 0);
    std::vector<TypeMismatch> mismatches;
    std::vector<qsizetype> unpinned;
    for (qsizetype i = 0; i < n; ++i) {
        const RuleParam &p = rule.params[i];
        std::optional<Id> pin; // GCC 12 warns (wrongly) of an uninitialised pin with ?:
        if (!fixed.isEmpty())
            pin = fixed[i];
        if (p.isConstant()) {
            terms[i] = p.typeTermId;
            if (pin && *pin != p.typeTermId)
                mismatches.push_back({static_cast<int>(i), *pin, p.typeTermId, true});
        } else if (pin) {
            terms[i] = *pin;
            if (!world.isBelow(*pin, p.typeTermId))
                mismatches.push_back({static_cast<int>(i), *pin, p.typeTermId, false});
        } else {
            unpinned.push_back(i);
        }
    }
    std::vector<const std::vector<Id> *> domains;
    out.total = 1;
    for (qsizetype i : unpinned) {
        domains.push_back(&world.below(rule.params[i].typeTermId));
        // Saturates rather than overflows (a rule over Терм four times is 10^9 already).
        const auto size = static_cast<qint64>(domains.back()->size());
        constexpr qint64 most = std::numeric_limits<qint64>::max();
        out.total = size != 0 && out.total > most / size ? most : out.total * size;
    }
    out.truncated = out.total > MaxEnumerated;
    out.considered = std::min(out.total, MaxEnumerated);

    // The ordinal of a binding in the cross product (the last free parameter varies fastest).
    auto decode = [&](qint64 k) {
        QList<Id> t = terms;
        for (std::size_t j = unpinned.size(); j-- > 0;) {
            const auto size = static_cast<qint64>(domains[j]->size());
            t[unpinned[j]] = (*domains[j])[static_cast<std::size_t>(k % size)];
            k /= size;
        }
        return t;
    };
    auto encode = [&](const QList<Id> &t) {
        qint64 k = 0;
        for (std::size_t j = 0; j < unpinned.size(); ++j) {
            const std::vector<Id> &d = *domains[j];
            k = k * static_cast<qint64>(d.size()) +
                (std::lower_bound(d.begin(), d.end(), t[unpinned[j]]) - d.begin());
        }
        return k;
    };

    // Bindings that apply, found by the join the planner uses (so their count
    // is exact however large the cross product), restricted to the pins.
    std::vector<std::pair<int, qint64>> ranked; // (failures, ordinal)
    if (mismatches.empty())
        for (const GroundRule &g : applicable(world, {&rule}, state)) {
            bool pinned = true;
            for (qsizetype i = 0; i < n && pinned; ++i)
                pinned = fixed.isEmpty() || !fixed[i] || rule.params[i].isConstant() ||
                         g.binding[i] == *fixed[i];
            if (!pinned)
                continue;
            ++out.applying;
            if (const qint64 k = encode(g.binding); k >= out.considered)
                ranked.emplace_back(0, k); // beyond the enumeration: still shown
        }
    const int shared = static_cast<int>(mismatches.size());
    for (qint64 k = 0; k < out.considered; ++k) {
        const std::optional<GroundRule> g = bindRule(world, rule, decode(k));
        if (!g) {
            out.error = Tr::tr("%1 cannot be read (see sema-cli check)").arg(rule.name);
            return out;
        }
        ranked.emplace_back(shared + failures(*g, state), k);
    }
    const auto shown = static_cast<std::ptrdiff_t>(
        std::min<std::size_t>(ranked.size(), static_cast<std::size_t>(std::max(0, maxBindings))));
    std::partial_sort(ranked.begin(), ranked.begin() + shown, ranked.end());
    ranked.resize(static_cast<std::size_t>(shown));

    for (const auto &[failed, k] : ranked) {
        const std::optional<GroundRule> g = bindRule(world, rule, decode(k));
        BindingExplanation b;
        b.terms = g->binding;
        b.mismatches = mismatches;
        b.validity = 100;
        for (FactId p : g->pre) {
            b.preconditions.push_back(judge(state, p, g->threshold));
            b.validity = std::min(b.validity, b.preconditions.back().validity);
        }
        for (FactId a : g->add)
            b.effects.emplace_back(a, validityOf(state, a));
        b.applies = failed == 0;
        if (!b.applies)
            b.validity = 0;
        out.bindings.push_back(std::move(b));
    }
    return out;
}

bool GoalExplanation::reachable() const
{
    return std::none_of(goals.begin(), goals.end(), [](const GoalVerdict &g) {
        return g.kind == GoalVerdict::Kind::Unreachable;
    });
}

const FactWhy *GoalExplanation::whyOf(FactId f) const
{
    const auto it =
        std::find_if(why.begin(), why.end(), [f](const FactWhy &w) { return w.fact == f; });
    return it == why.end() ? nullptr : &*it;
}

namespace {

// Why f never reaches `need`: the bindings of the rules whose Effect+ could
// add it, judged against the best validities of the relaxed graph. The most
// promising fail the fewest preconditions, and among those the fewest static
// ones: a changing fact leads further back, a static one is the root cause.
FactWhy whyFact(World &world,
                const Grounding &g,
                const Validities &start,
                const Validities &best,
                FactId f,
                int need)
{
    FactWhy w;
    w.fact = f;
    w.need = need;
    w.validity = validityOf(start, f);
    w.best = validityOf(best, f);
    w.noAdder = true;
    const Id predicate = world.facts().predicate(f);
    const std::vector<Id> factTerms(world.facts().terms(f).begin(), world.facts().terms(f).end());
    using Rank = std::pair<int, int>;            // (failures, static failures)
    std::vector<std::pair<Rank, Blocker>> found; // in the rules' order
    for (const Rule &r : world.rules()) {
        const auto type = static_cast<RuleType>(r.typeId);
        if (type == RuleType::Event ||
            (type == RuleType::Action && r.section(Section::EffectAdd).isEmpty()))
            continue; // the planner does not choose events; a reflex adds nothing
        QHash<QString, qsizetype> param;
        for (qsizetype i = 0; i < r.params.size(); ++i)
            if (!r.params[i].isConstant())
                param.insert(r.params[i].varName, i);
        for (const Statement &st : r.section(Section::EffectAdd)) {
            if (st.predicateId != predicate ||
                st.args.size() != static_cast<qsizetype>(factTerms.size()))
                continue;
            // Unify the statement with the fact: its variables pinned to the fact's terms.
            QList<std::optional<Id>> pins(r.params.size());
            bool unifies = true;
            for (qsizetype k = 0; k < st.args.size() && unifies; ++k) {
                const Arg &a = st.args[k];
                const Id t = factTerms[static_cast<std::size_t>(k)];
                if (!a.isVar) {
                    unifies = a.termId == t;
                } else if (const auto it = param.constFind(a.varName); it == param.cend()) {
                    unifies = false; // an unreadable rule (a checker error)
                } else {
                    unifies = !pins[*it] || *pins[*it] == t;
                    pins[*it] = t;
                }
            }
            if (!unifies)
                continue;
            w.noAdder = false;
            const RuleExplanation e = explainRule(world, r, best, pins, MaxCandidates);
            if (!e.bindings.empty() && !e.bindings.front().mismatches.empty()) {
                // A term of the fact does not fit: no binding of this rule adds it
                // (every binding shares the mismatch). One blocker, the last resort.
                Blocker bl;
                bl.rule = r.id;
                bl.mismatches = e.bindings.front().mismatches;
                found.emplace_back(Rank{std::numeric_limits<int>::max(), 0}, std::move(bl));
                continue;
            }
            w.adders += e.considered;
            for (const BindingExplanation &b : e.bindings) {
                Blocker bl;
                bl.rule = r.id;
                bl.terms = b.terms;
                bl.mismatches = b.mismatches;
                bl.validity = b.validity;
                int statics = 0;
                for (const PreconditionVerdict &v : b.preconditions)
                    if (v.kind != PreconditionVerdict::Kind::Holds) {
                        bl.failing.push_back(v);
                        statics += g.isStatic(world.facts(), v.fact) ? 1 : 0;
                    }
                const bool seen = std::any_of(found.begin(), found.end(), [&](const auto &x) {
                    return x.second.rule == bl.rule && x.second.terms == bl.terms;
                });
                if (!seen)
                    found.emplace_back(Rank{b.failing(), statics}, std::move(bl));
            }
        }
    }
    std::stable_sort(found.begin(), found.end(),
                     [](const auto &a, const auto &b) { return a.first < b.first; });
    for (std::size_t i = 0; i < found.size() && i < static_cast<std::size_t>(MaxBlockers); ++i)
        w.blockers.push_back(std::move(found[i].second));
    return w;
}

} // namespace

GoalExplanation
explainGoals(World &world, const QList<Id> &context, const std::vector<FactId> &goals)
{
    return explainGoals(world, world.context(context), goals);
}

GoalExplanation
explainGoals(World &world, const Validities &context, const std::vector<FactId> &goals)
{
    GoalExplanation out;
    out.threshold = Planner::GoalThreshold;
    const Grounding g = ground(world, context);
    out.changing = g.fluentPredicates;
    const Derivations derived(world, g);
    const Validities start = derived.close(g.initial);
    for (FactId f : goals) {
        GoalVerdict v;
        v.fact = f;
        v.validity = validityOf(start, f);
        v.groundReachable = static_cast<std::size_t>(f) < g.reachable.size() && g.reachable[f];
        out.goals.push_back(v);
    }
    // The relaxed planning graph with validities: at each level every action
    // whose preconditions reach its threshold fires (Effect- ignored), its
    // Effect+ facts at the minimum of its preconditions, each fact at the
    // highest validity any way gives it; derived facts within the level.
    // g.actions holds every binding that can ever fire: the grounding makes a
    // binding once its preconditions can hold at all.
    Validities state = start;
    auto record = [&](int level) {
        for (GoalVerdict &v : out.goals)
            if (v.level < 0 && validityOf(state, v.fact) >= out.threshold) {
                v.level = level;
                v.best = validityOf(state, v.fact);
            }
    };
    record(0);
    for (int level = 1;; ++level) {
        Validities next = state;
        bool changed = false;
        for (const GroundRule &a : g.actions) {
            int v = 100;
            bool fires = true;
            for (FactId p : a.pre) {
                const int pv = validityOf(state, p);
                fires = fires && pv > 0 && pv >= a.threshold;
                v = std::min(v, pv);
            }
            if (!fires)
                continue;
            for (FactId f : a.add)
                if (int &cur = next[f]; cur < v) {
                    cur = v;
                    changed = true;
                }
        }
        if (!changed) {
            out.levelOff = level - 1;
            break;
        }
        state = derived.close(next);
        record(level);
    }
    for (GoalVerdict &v : out.goals) {
        if (v.level == 0)
            v.kind = GoalVerdict::Kind::Holds;
        else if (v.level > 0)
            v.kind = GoalVerdict::Kind::Reachable;
        else
            v.best = validityOf(state, v.fact);
    }

    // Why, breadth first: the unreachable goals, then the changing facts
    // their most promising bindings lack (a static one is the context's to give).
    std::deque<std::pair<FactId, int>> queue; // (fact, depth)
    std::unordered_map<FactId, int> need;
    for (const GoalVerdict &v : out.goals)
        if (v.kind == GoalVerdict::Kind::Unreachable && need.emplace(v.fact, out.threshold).second)
            queue.emplace_back(v.fact, 0);
    while (!queue.empty() && out.why.size() < MaxWhy) {
        const auto [f, depth] = queue.front();
        queue.pop_front();
        out.why.push_back(whyFact(world, g, start, state, f, need.at(f)));
        if (depth + 1 >= MaxDepth)
            continue;
        for (const Blocker &b : out.why.back().blockers)
            for (const PreconditionVerdict &p : b.failing)
                if (!g.isStatic(world.facts(), p.fact) && need.emplace(p.fact, p.threshold).second)
                    queue.emplace_back(p.fact, depth + 1);
    }
    return out;
}

} // namespace sema::reason
