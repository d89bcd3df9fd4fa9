// The planner against an independent brute-force solver (issue 5, item 9).
//
// The solver below reads the model only through the Model API (no World, no
// grounding, no GraphPlan): it grounds every rule by the cross product of its
// parameters' types, then searches breadth-first over whole states (fact ->
// validity), one parallel step at a time, for the fewest steps and, among
// plans of that length, the highest validity. Random tiny models and the
// issue's handcrafted cases are planned by both and compared; the planner's
// own plan is also replayed step by step in the solver's semantics.
#include "model/model.h"
#include "notation/loader.h"
#include "notation/parser.h"
#include "reason/planner.h"
#include "reason/world.h"
#include "testutil.h"

#include <QFile>
#include <QRandomGenerator>
#include <QTest>

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

using namespace sema;

namespace {

// What one parallel step means. All three share: every action of the step
// applies in the state before it (each precondition present with validity >=
// the rule's threshold); no action deletes a precondition or an Effect+ of
// another (a fact an action both deletes and adds is no delete: all Effect-
// are applied, then all Effect+); a fact two actions of the step add gets the
// lower of their validities; the plan's validity is the minimum over every
// step's preconditions and the goals at the end.
enum class Semantics {
    // Nothing more: each action's validity is that of its preconditions in
    // the state before the step. This is the semantics of the issue as
    // written; a step can then depend on the order its actions are done in
    // (an action that adds a fact at a lower validity than it had can make
    // another action of the step fall below its threshold).
    Brief,
    // And every order of the step must be valid (GraphPlan's independence,
    // extended to validities): an action's validity is lowered to that of
    // any action of the step that adds one of its preconditions
    // (transitively), and must still reach its threshold.
    Independent,
    // And actions of a step that add the same fact share the lowest of their
    // validities for all their effects. This is what an encoding of "fact
    // holds with validity >= level" as STRIPS facts can express: two actions
    // adding the same fact at different levels delete each other's adds.
    Leveled,
};

const char *semanticsName(Semantics s)
{
    switch (s) {
    case Semantics::Brief:
        return "brief";
    case Semantics::Independent:
        return "independent";
    case Semantics::Leveled:
        return "leveled";
    }
    return "?";
}

constexpr int GoalThreshold = 50; // DESIGN §3: goals must hold with validity >= 50

using Key = std::vector<Id>; // a ground fact: the predicate, then its terms

struct Action
{
    Id rule = 0;
    QList<Id> binding;
    std::vector<int> pre, add, del; // fact indices, distinct
    int threshold = DefaultThreshold;
};

// A planning problem: a model's rules, bound, and a context's facts and goals.
struct Problem
{
    std::map<Key, int> index;
    std::vector<Key> keys;
    std::vector<int> initial; // per fact, 0 = false
    std::vector<Action> actions;
    std::map<std::pair<Id, Key>, int> actionOf; // (rule, binding) -> action
    std::vector<int> goals;
    QString error; // what the solver cannot read (then the case is not compared)

    int fact(const Key &k)
    {
        const auto [it, added] = index.emplace(k, static_cast<int>(keys.size()));
        if (added)
            keys.push_back(k);
        return it->second;
    }
    std::string initialState() const
    {
        std::string s(keys.size(), '\0');
        for (std::size_t f = 0; f < initial.size(); ++f)
            s[f] = static_cast<char>(initial[f]);
        return s;
    }
};

int validityIn(const std::string &s, int f)
{
    return static_cast<unsigned char>(s[static_cast<std::size_t>(f)]);
}

std::vector<int> distinct(std::vector<int> v)
{
    std::vector<int> out;
    for (int x : v)
        if (std::find(out.begin(), out.end(), x) == out.end())
            out.push_back(x);
    return out;
}

// Reads the model's typing, rules and the context's facts; the goals are
// given (a task's, or facts chosen by the random test).
Problem readProblem(const Model &m, const QList<Id> &context, const std::vector<Key> &goals)
{
    Problem p;
    // Typing: the classification DAG from the live props of Classification
    // predicates, whatever groups hold them (DESIGN §3).
    QSet<Id> classification;
    for (const Predicate &pr : m.predicates())
        if (pr.typeId == static_cast<int>(PredicateType::Classification))
            classification.insert(pr.id);
    QHash<Id, QList<Id>> children;
    for (const Prop &pr : m.props())
        if (classification.contains(pr.predicateId) && pr.terms.size() == 2)
            children[pr.terms[1]] << pr.terms[0];
    auto below = [&](Id type) {
        std::set<Id> out;
        QList<Id> stack{type};
        while (!stack.isEmpty())
            for (Id c : children.value(stack.takeLast()))
                if (out.insert(c).second)
                    stack << c;
        return std::vector<Id>(out.begin(), out.end());
    };

    // The context: a later group overrides an earlier one.
    std::map<int, int> validity;
    for (Id g : context)
        for (const Membership &mem : m.memberships(g))
            if (const std::optional<Prop> pr = m.prop(mem.propId)) {
                Key k{pr->predicateId};
                k.insert(k.end(), pr->terms.cbegin(), pr->terms.cend());
                validity[p.fact(k)] = mem.validity;
            }

    const QList<Rule> rules = m.rules();
    QSet<Id> changed; // predicates some Action rule changes
    for (const Rule &r : rules)
        if (r.typeId == static_cast<int>(RuleType::Action))
            for (Section s : {Section::EffectAdd, Section::EffectDel})
                for (const Statement &st : r.section(s))
                    changed.insert(st.predicateId);

    std::map<Id, std::set<Id>> belowSets; // type -> the terms a parameter of it binds to
    auto fits = [&](Id term, Id type) {
        auto it = belowSets.find(type);
        if (it == belowSets.end()) {
            const std::vector<Id> b = below(type);
            it = belowSets.emplace(type, std::set<Id>(b.begin(), b.end())).first;
        }
        return it->second.contains(term);
    };
    auto paramOf = [](const Rule &r, const Arg &a) {
        qsizetype i = 0;
        while (i < r.params.size() && r.params[i].varName != a.varName)
            ++i;
        return i;
    };
    auto atoms = [&](const Rule &r, Section s, const QList<Id> &binding) {
        std::vector<int> out;
        for (const Statement &st : r.section(s)) {
            Key k{st.predicateId};
            for (const Arg &a : st.args) {
                if (!a.isVar) {
                    k.push_back(a.termId);
                    continue;
                }
                const qsizetype i = paramOf(r, a);
                if (i == r.params.size()) {
                    p.error = QStringLiteral("%1: %2 is no parameter").arg(r.name, a.varName);
                    return out;
                }
                k.push_back(binding[i]);
            }
            out.push_back(p.fact(k));
        }
        return distinct(out);
    };
    auto validityOf = [&](int f) {
        const auto it = validity.find(f);
        return it == validity.end() ? 0 : it->second;
    };
    // The fact a statement names once every variable in it is bound, or -1.
    auto boundFact = [&](const Rule &r, const Statement &st, const QList<Id> &binding) {
        Key k{st.predicateId};
        for (const Arg &a : st.args) {
            const Id t = a.isVar ? binding[paramOf(r, a)] : a.termId;
            if (t == 0)
                return -1;
            k.push_back(t);
        }
        return p.fact(k);
    };

    // Every binding of a rule: the cross product of its parameters' values,
    // cut as soon as a precondition on a fact no action changes is bound and
    // falls below the rule's threshold (it can never hold).
    auto groundAll = [&](const Rule &r, const std::function<void(const QList<Id> &)> &emit) {
        std::vector<std::vector<Id>> values;
        for (const RuleParam &param : r.params)
            values.push_back(param.isConstant() ? std::vector<Id>{param.typeTermId}
                                                : below(param.typeTermId));
        QList<Id> binding(r.params.size(), 0);
        auto staticFails = [&]() {
            for (const Statement &st : r.section(Section::Precondition)) {
                if (changed.contains(st.predicateId))
                    continue;
                const int f = boundFact(r, st, binding);
                if (f >= 0 && validityOf(f) < r.effectiveThreshold())
                    return true;
            }
            return false;
        };
        std::function<void(qsizetype)> next = [&](qsizetype i) {
            if (i == r.params.size()) {
                emit(binding);
                return;
            }
            for (Id t : values[static_cast<std::size_t>(i)]) {
                binding[i] = t;
                if (!staticFails())
                    next(i + 1);
            }
            binding[i] = 0;
        };
        next(0);
    };

    // Static Logic rules to a fixpoint, round by round: each round matches
    // every rule's preconditions, one after another, against the facts that
    // hold (at the rule's threshold) — a lookup once a precondition is fully
    // bound — and a derived fact gets the minimum validity of its
    // preconditions, the highest over its derivations.
    for (const Rule &r : rules) {
        if (r.typeId != static_cast<int>(RuleType::Logic))
            continue;
        for (Section sec : {Section::Precondition, Section::EffectAdd, Section::EffectDel})
            for (const Statement &st : r.section(sec))
                if (changed.contains(st.predicateId))
                    p.error = QStringLiteral("Logic rule %1 reads or writes a changing fact: "
                                             "the solver knows only static Logic rules")
                                  .arg(r.name);
    }
    for (bool grew = true; grew && p.error.isEmpty();) {
        grew = false;
        std::map<Id, std::vector<int>> holding; // predicate -> facts that hold
        for (const auto &[f, v] : validity)
            if (v > 0)
                holding[p.keys[static_cast<std::size_t>(f)][0]].push_back(f);
        std::vector<std::pair<int, int>> derived;
        for (const Rule &r : rules) {
            if (r.typeId != static_cast<int>(RuleType::Logic))
                continue;
            const QList<Statement> &pre = r.section(Section::Precondition);
            const int threshold = r.effectiveThreshold();
            QList<Id> binding(r.params.size(), 0);
            for (qsizetype i = 0; i < r.params.size(); ++i)
                if (r.params[i].isConstant())
                    binding[i] = r.params[i].typeTermId;
            std::function<void(qsizetype, int)> match = [&](qsizetype s, int v) {
                if (s == pre.size()) {
                    // A parameter no precondition binds ranges over its type.
                    const qsizetype free = binding.indexOf(0);
                    if (free < 0) {
                        for (int h : atoms(r, Section::EffectAdd, binding))
                            derived.emplace_back(h, v);
                        return;
                    }
                    for (Id t : below(r.params[free].typeTermId)) {
                        binding[free] = t;
                        match(s, v);
                    }
                    binding[free] = 0;
                    return;
                }
                const Statement &st = pre[s];
                if (const int f = boundFact(r, st, binding); f >= 0) {
                    if (validityOf(f) >= threshold)
                        match(s + 1, std::min(v, validityOf(f)));
                    return;
                }
                for (int f : holding[st.predicateId]) {
                    const Key &k = p.keys[static_cast<std::size_t>(f)];
                    if (k.size() != static_cast<std::size_t>(st.args.size()) + 1 ||
                        validityOf(f) < threshold)
                        continue;
                    QList<qsizetype> set;
                    bool ok = true;
                    for (qsizetype j = 0; ok && j < st.args.size(); ++j) {
                        const Arg &a = st.args[j];
                        const Id t = k[static_cast<std::size_t>(j) + 1];
                        if (!a.isVar) {
                            ok = t == a.termId;
                            continue;
                        }
                        const qsizetype i = paramOf(r, a);
                        if (binding[i] != 0) {
                            ok = binding[i] == t;
                        } else if ((ok = fits(t, r.params[i].typeTermId))) {
                            binding[i] = t;
                            set << i;
                        }
                    }
                    if (ok)
                        match(s + 1, std::min(v, validityOf(f)));
                    for (qsizetype i : set)
                        binding[i] = 0;
                }
            };
            match(0, 100);
        }
        for (const auto &[h, v] : derived)
            if (int &cur = validity[h]; cur < v) {
                cur = v;
                grew = true;
            }
    }

    // Action rules with effects are the operators (one without is a reflex).
    for (const Rule &r : rules) {
        if (r.typeId != static_cast<int>(RuleType::Action) ||
            (r.section(Section::EffectAdd).isEmpty() && r.section(Section::EffectDel).isEmpty()))
            continue;
        groundAll(r, [&](const QList<Id> &b) {
            Action a{r.id,
                     b,
                     atoms(r, Section::Precondition, b),
                     atoms(r, Section::EffectAdd, b),
                     atoms(r, Section::EffectDel, b),
                     r.effectiveThreshold()};
            p.actionOf[{r.id, Key(b.cbegin(), b.cend())}] = static_cast<int>(p.actions.size());
            p.actions.push_back(std::move(a));
        });
    }
    for (const Key &k : goals)
        p.goals.push_back(p.fact(k));
    p.goals = distinct(p.goals);
    p.initial.assign(p.keys.size(), 0);
    for (const auto &[f, v] : validity)
        p.initial[static_cast<std::size_t>(f)] = std::max(0, v);
    return p;
}

struct Answer
{
    bool found = false;
    int levels = 0;
    int validity = 0;
    bool gaveUp = false; // the instance was too big for the budget
};

class Solver
{
public:
    static constexpr int MaxApplicable = 10;

    Solver(const Problem &p, Semantics sem)
        : m_p(p)
        , m_sem(sem)
        , m_n(p.actions.size())
        , m_interferes(m_n * m_n, 0)
        , m_addsPre(m_n * m_n, 0)
        , m_coAdd(m_n * m_n, 0)
        , m_mark(p.keys.size(), 0)
    {
        auto meets = [](const std::vector<int> &a, const std::vector<int> &b) {
            return std::any_of(a.begin(), a.end(),
                               [&](int x) { return std::find(b.begin(), b.end(), x) != b.end(); });
        };
        // Effect- is applied before Effect+, so a fact an action both deletes
        // and adds stays: it is no delete of that action's.
        std::vector<std::vector<int>> del(m_n);
        for (std::size_t a = 0; a < m_n; ++a)
            for (int f : p.actions[a].del)
                if (std::find(p.actions[a].add.begin(), p.actions[a].add.end(), f) ==
                    p.actions[a].add.end())
                    del[a].push_back(f);
        for (std::size_t a = 0; a < m_n; ++a)
            for (std::size_t b = 0; b < m_n; ++b) {
                const Action &x = p.actions[a], &y = p.actions[b];
                m_interferes[a * m_n + b] = meets(del[a], y.pre) || meets(del[a], y.add) ||
                                            meets(del[b], x.pre) || meets(del[b], x.add);
                m_addsPre[a * m_n + b] = meets(x.add, y.pre);
                m_coAdd[a * m_n + b] = meets(x.add, y.add);
            }
    }

    bool applicable(const std::string &s, int a) const
    {
        const Action &x = m_p.actions[static_cast<std::size_t>(a)];
        return std::all_of(x.pre.begin(), x.pre.end(), [&](int f) {
            const int v = validityIn(s, f);
            return v > 0 && v >= x.threshold;
        });
    }
    bool interfere(int a, int b) const
    {
        return m_interferes[static_cast<std::size_t>(a) * m_n + static_cast<std::size_t>(b)];
    }

    // Applies a set of pairwise non-interfering actions, all applicable in s.
    // False when the set is no step under the semantics; else out is the next
    // state and least the lowest validity of the step's actions.
    bool step(const std::string &s, const std::vector<int> &set, std::string &out, int &least) const
    {
        std::vector<int> &val = m_val;
        val.assign(set.size(), 100);
        for (std::size_t i = 0; i < set.size(); ++i)
            for (int f : m_p.actions[static_cast<std::size_t>(set[i])].pre)
                val[i] = std::min(val[i], validityIn(s, f));
        if (m_sem != Semantics::Brief) {
            for (bool lowered = true; lowered;) {
                lowered = false;
                for (std::size_t i = 0; i < set.size(); ++i)
                    for (std::size_t j = 0; j < set.size(); ++j) {
                        const std::size_t ji = static_cast<std::size_t>(set[j]) * m_n +
                                               static_cast<std::size_t>(set[i]);
                        const bool links = i != j && (m_addsPre[ji] ||
                                                      (m_sem == Semantics::Leveled && m_coAdd[ji]));
                        if (links && val[j] < val[i]) {
                            val[i] = val[j];
                            lowered = true;
                        }
                    }
            }
            for (std::size_t i = 0; i < set.size(); ++i)
                if (val[i] < m_p.actions[static_cast<std::size_t>(set[i])].threshold)
                    return false;
        }
        out = s;
        least = 100;
        for (int a : set)
            for (int f : m_p.actions[static_cast<std::size_t>(a)].del)
                out[static_cast<std::size_t>(f)] = 0;
        // Then the adds; a fact two actions add gets the lower validity.
        ++m_stamp;
        for (std::size_t i = 0; i < set.size(); ++i) {
            least = std::min(least, val[i]);
            for (int f : m_p.actions[static_cast<std::size_t>(set[i])].add) {
                const auto fi = static_cast<std::size_t>(f);
                if (m_mark[fi] != m_stamp) {
                    m_mark[fi] = m_stamp;
                    out[fi] = static_cast<char>(val[i]);
                } else if (val[i] < validityIn(out, f)) {
                    out[fi] = static_cast<char>(val[i]);
                }
            }
        }
        return true;
    }

    // The goals' lowest validity in s, or -1 when one is below the goal threshold.
    int goalValidity(const std::string &s) const
    {
        int v = 100;
        for (int g : m_p.goals) {
            const int gv = validityIn(s, g);
            if (gv < GoalThreshold)
                return -1;
            v = std::min(v, gv);
        }
        return v;
    }

    // Breadth-first over states, one parallel step per level. A state is only
    // expanded at the first level it is reached at (a shortest plan never
    // passes a state later than that), keeping the best validity so far.
    Answer solve(qint64 budget) const
    {
        Answer answer;
        std::unordered_map<std::string, int> frontier{{m_p.initialState(), 100}};
        Search search;
        const std::string initial = m_p.initialState();
        int applicableFirst = 0;
        for (int a = 0; a < static_cast<int>(m_n); ++a)
            applicableFirst += applicable(initial, a);
        if (applicableFirst > MaxApplicable) {
            answer.gaveUp = true; // steps are sets of actions: 2^n of them
            return answer;
        }
        search.seen.insert(initial);
        search.budget = budget;
        for (int level = 0;; ++level) {
            int best = -1;
            for (const auto &[s, least] : frontier)
                if (const int g = goalValidity(s); g >= 0)
                    best = std::max(best, std::min(least, g));
            if (best >= 0)
                return {true, level, best, false};
            search.next.clear();
            for (const auto &[s, least] : frontier) {
                search.app.clear();
                for (int a = 0; a < static_cast<int>(m_n); ++a)
                    if (applicable(s, a))
                        search.app.push_back(a);
                search.least = least;
                if (!extend(search, s, 0)) {
                    answer.gaveUp = true;
                    return answer;
                }
            }
            if (search.next.empty())
                return answer; // no plan: every reachable state was expanded
            for (const auto &kv : search.next)
                search.seen.insert(kv.first);
            frontier = std::move(search.next);
        }
    }

private:
    struct Search
    {
        std::unordered_set<std::string> seen;      // states of earlier levels
        std::unordered_map<std::string, int> next; // the next level, best validity so far
        std::vector<int> app, chosen;
        std::string out;
        int least = 100;
        qint64 work = 0, budget = 0;
    };

    // Every non-empty set of pairwise non-interfering applicable actions that
    // extends search.chosen with actions from app[from...]; false over budget.
    bool extend(Search &search, const std::string &s, std::size_t from) const
    {
        for (std::size_t k = from; k < search.app.size(); ++k) {
            const int a = search.app[k];
            if (std::any_of(search.chosen.begin(), search.chosen.end(),
                            [&](int b) { return interfere(a, b); }))
                continue;
            if (++search.work > search.budget)
                return false;
            search.chosen.push_back(a);
            int stepLeast = 100;
            // A set that is no step has none as a superset either: more
            // actions only lower validities.
            if (step(s, search.chosen, search.out, stepLeast)) {
                if (!search.seen.contains(search.out)) {
                    const int v = std::min(search.least, stepLeast);
                    const auto [it, added] = search.next.emplace(search.out, v);
                    if (!added)
                        it->second = std::max(it->second, v);
                }
                if (!extend(search, s, k + 1))
                    return false;
            }
            search.chosen.pop_back();
        }
        return true;
    }

private:
    const Problem &m_p;
    Semantics m_sem;
    std::size_t m_n;
    std::vector<char> m_interferes, m_addsPre, m_coAdd; // [a * n + b]
    mutable std::vector<int> m_val, m_mark;             // scratch of step()
    mutable int m_stamp = 0;
};

QString keyText(const Model &m, const Key &k)
{
    QStringList terms;
    for (std::size_t i = 1; i < k.size(); ++i)
        terms << m.termName(k[i]);
    return QStringLiteral("%1(%2)").arg(m.predicate(k[0])->name, terms.join(QStringLiteral(", ")));
}

QString actionText(const Model &m, const Action &a)
{
    QStringList terms;
    for (Id t : a.binding)
        terms << m.termName(t);
    return QStringLiteral("%1(%2)").arg(m.rule(a.rule)->name, terms.join(QStringLiteral(", ")));
}

// Replays the planner's plan in the solver's semantics: the empty string when
// it is a plan whose validity is plan.validity, else what is wrong. Counts the
// steps whose validity is not the one their preconditions had before the
// parallel step (the planner annotates its steps one after another).
QString replay(const Model &m,
               const reason::World &world,
               const Problem &p,
               Semantics sem,
               const reason::Plan &plan,
               int *stepValidityDiffs = nullptr)
{
    const Solver solver(p, sem);
    auto keyOf = [&](reason::FactId f) {
        const reason::Fact fact = world.facts().fact(f);
        Key k{fact.predicate};
        k.insert(k.end(), fact.terms.cbegin(), fact.terms.cend());
        return k;
    };
    auto sameFacts = [&](const std::vector<reason::FactId> &theirs, const std::vector<int> &mine) {
        std::set<Key> a, b;
        for (reason::FactId f : theirs)
            a.insert(keyOf(f));
        for (int f : mine)
            b.insert(p.keys[static_cast<std::size_t>(f)]);
        return a == b;
    };
    std::vector<std::vector<int>> levels(static_cast<std::size_t>(std::max(plan.levels, 0)));
    std::vector<std::vector<int>> stepsAt(levels.size());
    int lastLevel = 0;
    for (int i = 0; i < static_cast<int>(plan.steps.size()); ++i) {
        const reason::PlanStep &st = plan.steps[static_cast<std::size_t>(i)];
        const auto it = p.actionOf.find({st.rule, Key(st.terms.cbegin(), st.terms.cend())});
        if (it == p.actionOf.end()) {
            QStringList terms;
            for (Id t : st.terms)
                terms << m.termName(t);
            return QStringLiteral("step %1 %2(%3) is no binding of the rule (a term outside its "
                                  "parameter's type?)")
                .arg(i + 1)
                .arg(m.rule(st.rule) ? m.rule(st.rule)->name : QStringLiteral("?"),
                     terms.join(QStringLiteral(", ")));
        }
        const Action &a = p.actions[static_cast<std::size_t>(it->second)];
        if (!sameFacts(st.pre, a.pre) || !sameFacts(st.add, a.add) || !sameFacts(st.del, a.del))
            return QStringLiteral("step %1 %2: its statements are not the rule's, bound")
                .arg(i + 1)
                .arg(actionText(m, a));
        if (st.level < lastLevel || st.level >= plan.levels)
            return QStringLiteral("step %1 has level %2 (levels %3, previous %4)")
                .arg(i + 1)
                .arg(st.level)
                .arg(plan.levels)
                .arg(lastLevel);
        lastLevel = st.level;
        levels[static_cast<std::size_t>(st.level)].push_back(it->second);
        stepsAt[static_cast<std::size_t>(st.level)].push_back(i);
    }
    std::string s = p.initialState(), out;
    int validity = 100;
    for (std::size_t l = 0; l < levels.size(); ++l) {
        const std::vector<int> &set = levels[l];
        if (set.empty())
            return QStringLiteral("parallel step %1 is empty").arg(l + 1);
        for (std::size_t i = 0; i < set.size(); ++i) {
            if (!solver.applicable(s, set[i]))
                return QStringLiteral("parallel step %1: %2 does not apply")
                    .arg(l + 1)
                    .arg(actionText(m, p.actions[static_cast<std::size_t>(set[i])]));
            for (std::size_t j = 0; j < i; ++j)
                if (solver.interfere(set[i], set[j]))
                    return QStringLiteral("parallel step %1: %2 and %3 interfere")
                        .arg(l + 1)
                        .arg(actionText(m, p.actions[static_cast<std::size_t>(set[i])]),
                             actionText(m, p.actions[static_cast<std::size_t>(set[j])]));
        }
        std::vector<int> before(set.size(), 100);
        for (std::size_t i = 0; i < set.size(); ++i)
            for (int f : p.actions[static_cast<std::size_t>(set[i])].pre)
                before[i] = std::min(before[i], validityIn(s, f));
        int least = 100;
        if (!solver.step(s, set, out, least))
            return QStringLiteral("parallel step %1 is no step in the %2 semantics (an action "
                                  "of it can fall below its threshold)")
                .arg(l + 1)
                .arg(QLatin1String(semanticsName(sem)));
        if (stepValidityDiffs)
            for (std::size_t i = 0; i < set.size(); ++i)
                if (plan.steps[static_cast<std::size_t>(stepsAt[l][i])].validity != before[i])
                    ++*stepValidityDiffs;
        validity = std::min(validity, least);
        s = out;
    }
    const int g = solver.goalValidity(s);
    if (g < 0)
        return QStringLiteral("the goals do not hold with validity >= %1 after the plan")
            .arg(GoalThreshold);
    validity = std::min(validity, g);
    if (validity != plan.validity) {
        // What the plan's validity would be with its steps done one after
        // another, in the planner's order: tells where a difference comes from.
        std::string seq = p.initialState();
        int sequential = 100;
        for (const std::vector<int> &set : levels)
            for (int a : set) {
                int least = 100;
                solver.step(seq, {a}, out, least);
                sequential = std::min(sequential, least);
                seq = out;
            }
        sequential = std::min(sequential, std::max(solver.goalValidity(seq), 0));
        return QStringLiteral("the plan's validity is %1 when replayed, the planner says %2 (%3 "
                              "with its steps done one after another in its order)")
            .arg(validity)
            .arg(plan.validity)
            .arg(sequential);
    }
    return {};
}

QString planText(const Model &m, const reason::Plan &plan)
{
    QStringList lines;
    for (const reason::PlanStep &st : plan.steps) {
        QStringList terms;
        for (Id t : st.terms)
            terms << m.termName(t);
        lines << QStringLiteral("  [%1] %2(%3) validity %4")
                     .arg(st.level + 1)
                     .arg(m.rule(st.rule)->name, terms.join(QStringLiteral(", ")))
                     .arg(st.validity);
    }
    return lines.join(QLatin1Char('\n'));
}

// ---------------- the random model generator ----------------

struct GenTerm
{
    QString name;
    QStringList parents;
};

struct GenPredicate
{
    QString name;
    int arity = 1;
    bool isStatic = false; // no Action rule changes it
};

// Writes one tiny random model, in the text notation, with one task (the
// context and the goals) named Проверка.
class Generator
{
public:
    explicit Generator(quint32 seed)
        : m_rng(seed)
    {}

    QString model()
    {
        terms();
        predicates();
        QString text = QStringLiteral("# random planning model\nПредикаты:\n");
        for (const GenPredicate &p : m_preds)
            text += QStringLiteral("  Состояние %1(%2)\n")
                        .arg(p.name,
                             p.arity == 1 ? QStringLiteral("Терм") : QStringLiteral("Терм, Терм"));
        const bool edgesInGroup = chance(40);
        text += QStringLiteral("Термы:\n");
        for (const GenTerm &t : m_terms)
            text += edgesInGroup ? QStringLiteral("  %1\n").arg(t.name)
                                 : QStringLiteral("  %1 это %2\n")
                                       .arg(t.name, t.parents.join(QStringLiteral(", ")));
        QStringList context;
        if (edgesInGroup) {
            // Typing must not depend on the context: the edges' group is
            // usually left out of it.
            text += QStringLiteral("Группа: Классы\n");
            for (const GenTerm &t : m_terms)
                for (const QString &parent : t.parents)
                    text += QStringLiteral("  %1 это %2\n").arg(t.name, parent);
            if (chance(25))
                context << QStringLiteral("Классы");
        }
        const QString ruleText = rules();
        text += groups(context) + ruleText;
        m_context = context;
        return text;
    }

    // The context's groups, in order.
    const QStringList &context() const { return m_context; }
    // A few facts as goals might be written: mostly what some action adds.
    QStringList goalCandidates() { return goals(); }

private:
    bool chance(int percent) { return static_cast<int>(m_rng.bounded(100)) < percent; }
    int between(int lo, int hi) { return lo + static_cast<int>(m_rng.bounded(hi - lo + 1)); }
    template<typename T> const T &pick(const QList<T> &list)
    {
        return list[static_cast<qsizetype>(m_rng.bounded(static_cast<quint32>(list.size())))];
    }

    void terms()
    {
        m_terms = {{QStringLiteral("Место"), {QStringLiteral("Терм")}},
                   {QStringLiteral("Комната"), {QStringLiteral("Место")}},
                   {QStringLiteral("Дверь"), {QStringLiteral("Терм")}},
                   // The decoy: no parameter is typed Окно, but its terms
                   // stand in the same facts as doors and rooms do.
                   {QStringLiteral("Окно"), {QStringLiteral("Терм")}},
                   {QStringLiteral("Предмет"), {QStringLiteral("Терм")}},
                   {QStringLiteral("Кухня"), {QStringLiteral("Комната")}},
                   {QStringLiteral("Дверь-кухни"), {QStringLiteral("Дверь")}},
                   {QStringLiteral("Окно-кухни"), {QStringLiteral("Окно")}},
                   {QStringLiteral("Стол"), {QStringLiteral("Предмет")}}};
        if (chance(50))
            m_terms << GenTerm{QStringLiteral("Спальня"), {QStringLiteral("Комната")}};
        if (chance(40))
            m_terms << GenTerm{QStringLiteral("Прихожая"), {QStringLiteral("Место")}};
        if (chance(40))
            m_terms << GenTerm{QStringLiteral("Дверь-спальни"), {QStringLiteral("Дверь")}};
        if (chance(30))
            m_terms << GenTerm{QStringLiteral("Стул"), {QStringLiteral("Предмет")}};
        // One constant under two parent types.
        const QList<GenTerm> twoParents = {
            {QStringLiteral("Дверь-балконная"), {QStringLiteral("Дверь"), QStringLiteral("Окно")}},
            {QStringLiteral("Ниша"), {QStringLiteral("Место"), QStringLiteral("Предмет")}},
            {QStringLiteral("Шкаф-купе"), {QStringLiteral("Предмет"), QStringLiteral("Дверь")}}};
        m_terms << pick(twoParents);
        m_paramTypes = {QStringLiteral("Место"), QStringLiteral("Комната"), QStringLiteral("Дверь"),
                        QStringLiteral("Предмет")};
        for (const GenTerm &t : m_terms)
            m_pool << t.name;
    }

    // The terms strictly below a type, as the generator wrote the DAG.
    QStringList members(const QString &type) const
    {
        QStringList out, stack{type};
        while (!stack.isEmpty()) {
            const QString t = stack.takeLast();
            for (const GenTerm &c : m_terms)
                if (c.parents.contains(t) && !out.contains(c.name)) {
                    out << c.name;
                    stack << c.name;
                }
        }
        return out;
    }

    void predicates()
    {
        const QStringList names = {QStringLiteral("_НАХОДИТСЯ-В_"), QStringLiteral("_ОТКРЫТ_"),
                                   QStringLiteral("_РЯДОМ-С_"), QStringLiteral("_ВИДНО_")};
        const int n = between(2, 4);
        for (int i = 0; i < n; ++i)
            m_preds << GenPredicate{names[i], between(1, 2), i > 0 && chance(30)};
        for (const GenPredicate &p : m_preds)
            (p.isStatic ? m_static : m_fluent) << p;
    }

    QString randomFact(const GenPredicate &p)
    {
        QStringList args;
        for (int i = 0; i < p.arity; ++i)
            args << pick(m_pool);
        return QStringLiteral("%1(%2)").arg(p.name, args.join(QStringLiteral(", ")));
    }

    QString groups(QStringList &context)
    {
        const QStringList names = {QStringLiteral("База"), QStringLiteral("Утро"),
                                   QStringLiteral("Старт")};
        const QList<int> validities = {30, 50, 60, 70, 90, 100, 100};
        const int n = between(1, 3);
        QList<QStringList> facts(n);
        QString text;
        for (int g = 0; g < n; ++g) {
            text += QStringLiteral("Группа: %1\n").arg(names[g]);
            const int count = between(2, 6);
            for (int i = 0; i < count; ++i) {
                // Mostly what some action needs, so that plans exist.
                const GenRule &r = pick(m_rules);
                const QString f = !r.pre.isEmpty() && chance(65) ? instance(r, pick(r.pre))
                                                                 : randomFact(pick(m_preds));
                if (facts[g].contains(f))
                    continue;
                facts[g] << f;
                text += QStringLiteral("  %1 : %2\n").arg(f).arg(pick(validities));
            }
            // A later group overrides a fact of an earlier one, even to false.
            if (g > 0 && chance(70)) {
                const QString f = pick(facts[between(0, g - 1)]);
                if (!facts[g].contains(f)) {
                    facts[g] << f;
                    text += QStringLiteral("  %1 : %2\n")
                                .arg(f)
                                .arg(pick(QList<int>{0, 30, 50, 70, 90, 100}));
                }
            }
            if (g == 0 && !m_shared.isEmpty() && chance(50) && !facts[g].contains(m_shared)) {
                facts[g] << m_shared;
                text += QStringLiteral("  %1 : %2\n")
                            .arg(m_shared)
                            .arg(pick(QList<int>{50, 70, 90, 100}));
            }
            m_groupFacts << facts[g];
        }
        QStringList order(names.begin(), names.begin() + n);
        if (n >= 2 && chance(25))
            order.swapItemsAt(0, 1);
        if (n == 3 && chance(20))
            order.removeAt(between(0, 2)); // a group outside the context does not count
        context << order;
        return text;
    }

    struct GenRule
    {
        QStringList vars, types;
        QList<QPair<GenPredicate, QStringList>> pre, add;
    };

    // A statement of the rule bound as the planner could bind it.
    QString instance(const GenRule &r, const QPair<GenPredicate, QStringList> &st)
    {
        QHash<QString, QString> value;
        for (int i = 0; i < r.vars.size(); ++i) {
            const QStringList m = members(r.types[i]);
            value[r.vars[i]] = m.isEmpty() ? pick(m_pool) : pick(m);
        }
        QStringList bound;
        for (const QString &a : st.second)
            bound << value.value(a, a);
        return QStringLiteral("%1(%2)").arg(st.first.name, bound.join(QStringLiteral(", ")));
    }

    QString statement(const GenPredicate &p, const GenRule &r, QStringList *args = nullptr)
    {
        QStringList a;
        for (int i = 0; i < p.arity; ++i)
            a << (!r.vars.isEmpty() && chance(85) ? pick(r.vars) : pick(m_pool));
        if (args)
            *args = a;
        return QStringLiteral("%1(%2)").arg(p.name, a.join(QStringLiteral(", ")));
    }

    QString params(GenRule &r, int n)
    {
        const QStringList vars = {QStringLiteral("?а"), QStringLiteral("?б"), QStringLiteral("?в")};
        QStringList list;
        for (int i = 0; i < n; ++i) {
            r.vars << vars[i];
            r.types << pick(m_paramTypes);
            list << QStringLiteral("%1 %2").arg(r.types.last(), r.vars.last());
        }
        if (chance(15))
            list << pick(m_pool); // a fixed constant parameter, bound to itself

        return QStringLiteral("(Параметры: %1)\n").arg(list.join(QStringLiteral(", ")));
    }

    QString rules()
    {
        const QList<int> thresholds = {-1, 40, 50, 60, 80};
        QString text;
        // A fact several rules add, or add and read: where actions of one
        // parallel step meet (one lowering the validity of what another
        // adds or reads).
        if (chance(50))
            m_shared = randomFact(pick(m_fluent));
        const int n = between(2, 5);
        for (int i = 0; i < n; ++i) {
            GenRule r;
            text += QStringLiteral("Действие: Действие-%1\n").arg(i + 1);
            text += params(r, pick(QList<int>{1, 1, 2, 2, 3}));
            QStringList pre, add, del, fluentPre;
            const int npre = pick(QList<int>{0, 1, 1, 1, 2, 2, 2, 3});
            for (int k = 0; k < npre; ++k) {
                QStringList args;
                const GenPredicate &p = pick(m_preds);
                pre << statement(p, r, &args);
                r.pre << qMakePair(p, args);
                if (!p.isStatic)
                    fluentPre << pre.last();
            }
            if (!m_shared.isEmpty() && chance(25))
                pre << m_shared;
            for (int k = between(1, 2); k > 0; --k) {
                QStringList args;
                const GenPredicate &p = pick(m_fluent);
                add << statement(p, r, &args);
                r.add << qMakePair(p, args);
            }
            if (!m_shared.isEmpty() && chance(40))
                add << m_shared;
            if (!fluentPre.isEmpty() && chance(60))
                del << pick(fluentPre); // a move: the precondition goes away
            if (chance(25))
                del << statement(pick(m_fluent), r);
            text += QStringLiteral("(Предусловие: %1)\n(Эффект+: %2)\n")
                        .arg(pre.join(QLatin1Char(' ')), add.join(QLatin1Char(' ')));
            if (!del.isEmpty())
                text += QStringLiteral("(Эффект-: %1)\n").arg(del.join(QLatin1Char(' ')));
            if (const int t = pick(thresholds); t >= 0)
                text += QStringLiteral("(Порог: %1)\n").arg(t);
            m_rules << r;
        }
        if (chance(15)) {
            // A reflex: an Action rule with no effects is never a plan step.
            GenRule r;
            text += QStringLiteral("Действие: Рефлекс\n") + params(r, 1) +
                    QStringLiteral("(Предусловие: %1)\n").arg(statement(pick(m_preds), r));
        }
        if (!m_static.isEmpty() && chance(50)) {
            // A static Logic rule: derived once, before planning.
            GenRule r;
            text += QStringLiteral("Логика: Вывод\n") + params(r, between(1, 2));
            QStringList pre;
            for (int k = between(1, 2); k > 0; --k)
                pre << statement(pick(m_static), r);
            text += QStringLiteral("(Предусловие: %1)\n(Эффект+: %2)\n")
                        .arg(pre.join(QLatin1Char(' ')), statement(pick(m_static), r));
            if (const int t = pick(QList<int>{-1, 40, 60}); t >= 0)
                text += QStringLiteral("(Порог: %1)\n").arg(t);
        }
        return text;
    }

    QStringList goals()
    {
        QStringList out;
        for (int k = pick(QList<int>{1, 2, 2}); k > 0; --k) {
            QString g;
            if (chance(65)) {
                // What some action adds.
                const GenRule &r = pick(m_rules);
                g = instance(r, pick(r.add));
            } else if (chance(60)) {
                g = randomFact(pick(m_fluent));
            } else {
                g = pick(pick(m_groupFacts));
            }
            if (!out.contains(g))
                out << g;
        }
        return out;
    }

    QRandomGenerator m_rng;
    QList<GenTerm> m_terms;
    QStringList m_pool, m_paramTypes;
    QList<GenPredicate> m_preds, m_static, m_fluent;
    QList<GenRule> m_rules;
    QList<QStringList> m_groupFacts;
    QStringList m_context;
    QString m_shared;
};

// ---------------- running both ----------------

// One model for every case: each case is loaded as one journalled edit and
// undone afterwards (creating a model file costs more than loading and
// planning a tiny model).
class Models
{
public:
    Models()
    {
        // A throwaway file: no need to wait for the disk on every load.
        if (const Status s = m_fixture.db->exec(QStringLiteral("PRAGMA synchronous = OFF")); !s)
            qFatal("%s", qPrintable(s.error()));
    }
    Model &model() { return *m_fixture.model; }
    bool isEmpty() const
    {
        const Model &m = *m_fixture.model;
        return m.terms().size() == 1 && m.predicates().size() == 1 && m.props().isEmpty() &&
               m.groups().isEmpty() && m.rules().isEmpty() && m.tasks().isEmpty();
    }

private:
    test::Fixture m_fixture;
};

Models *g_models = nullptr; // while the test runs

struct Case
{
    Model *model = nullptr;
    std::unique_ptr<reason::World> world;
    Problem problem;
    reason::PlanResult result;
    QString error;
    std::optional<Edit> edit;

    Case() = default;
    Case(const Case &) = delete;
    Case &operator=(const Case &) = delete;
    Case(Case &&) = default;
    ~Case()
    {
        world.reset();
        if (edit)
            if (const Status s = model->undo(*edit); !s)
                qFatal("cannot undo a case: %s", qPrintable(s.error()));
    }
};

// Loads the text into the empty model (undone when the case goes).
Case loadCase(const QString &text)
{
    Case c;
    if (!g_models->isEmpty())
        qFatal("the previous case was not undone");
    c.model = &g_models->model();
    auto doc = notation::parse(text, QStringLiteral("random.txt"));
    if (!doc) {
        c.error = doc.error();
        return c;
    }
    auto loaded = notation::load(*c.model, doc.value(), true);
    if (!loaded) {
        c.error = loaded.error();
        return c;
    }
    c.edit = loaded->edit;
    return c;
}

// Plans the goals in the context with the planner, and reads the problem for the solver.
void planCase(Case &c, const QList<Id> &context, const std::vector<Key> &goals)
{
    c.problem = readProblem(*c.model, context, goals);
    c.world = std::make_unique<reason::World>(*c.model);
    std::vector<reason::FactId> facts;
    for (const Key &k : goals)
        facts.push_back(
            c.world->facts().intern(k[0], std::span<const Id>(k.data() + 1, k.size() - 1)));
    reason::Planner planner(*c.world);
    c.result = planner.plan(context, facts);
}

// Plans a task of the loaded model (its context and goals).
void planTask(Case &c, const QString &taskName)
{
    const std::optional<Id> taskId = c.model->taskId(taskName);
    if (!taskId) {
        c.error = QStringLiteral("no task %1").arg(taskName);
        return;
    }
    const Task task = *c.model->task(*taskId);
    std::vector<Key> goals;
    for (Id propId : task.goal) {
        const Prop pr = *c.model->prop(propId);
        Key k{pr.predicateId};
        k.insert(k.end(), pr.terms.cbegin(), pr.terms.cend());
        goals.push_back(k);
    }
    planCase(c, task.context, goals);
}

// A fact written NAME(T1, ..., Tn), as the generator writes them.
std::optional<Key> resolve(const Model &m, const QString &fact)
{
    const qsizetype open = fact.indexOf(QLatin1Char('('));
    const std::optional<Id> pred = m.predicateId(fact.left(open));
    if (!pred)
        return std::nullopt;
    Key k{*pred};
    const QString args = fact.mid(open + 1, fact.size() - open - 2);
    for (const QString &t : args.split(QStringLiteral(", "))) {
        const std::optional<Id> id = m.termId(t);
        if (!id)
            return std::nullopt;
        k.push_back(*id);
    }
    return k;
}

// Goals for a random model: facts a random walk of a few parallel steps (in
// the solver's semantics) makes hold that did not at the start, so that most
// cases have a plan; sometimes one of the generator's own guesses instead,
// which often has none.
std::vector<Key> walkGoals(const Problem &p, quint32 seed, const std::vector<Key> &guesses)
{
    QRandomGenerator rng(seed ^ 0x9e3779b9u);
    // Half the walks take steps the planner's semantics has not, so that
    // the weaker semantics get cases where they differ.
    const Solver solver(p, rng.bounded(2) ? Semantics::Leveled : Semantics::Brief);
    std::string s = p.initialState(), out;
    int least = 100;
    for (int k = 1 + static_cast<int>(rng.bounded(3)); k > 0; --k) {
        std::vector<int> app;
        for (int a = 0; a < static_cast<int>(p.actions.size()); ++a)
            if (solver.applicable(s, a))
                app.push_back(a);
        std::shuffle(app.begin(), app.end(), rng);
        std::vector<int> chosen;
        for (int a : app) {
            if (!chosen.empty() && rng.bounded(100) < 50)
                continue;
            if (std::any_of(chosen.begin(), chosen.end(),
                            [&](int b) { return solver.interfere(a, b); }))
                continue;
            chosen.push_back(a);
            if (!solver.step(s, chosen, out, least))
                chosen.pop_back();
        }
        if (chosen.empty())
            break;
        solver.step(s, chosen, out, least);
        s = out;
    }
    std::vector<Key> reached;
    for (std::size_t f = 0; f < p.keys.size(); ++f)
        if (validityIn(s, static_cast<int>(f)) >= GoalThreshold &&
            (f >= p.initial.size() || p.initial[f] < GoalThreshold))
            reached.push_back(p.keys[f]);
    std::vector<Key> goals;
    for (int k = 1 + static_cast<int>(rng.bounded(3)); k > 0; --k) {
        const bool guess = reached.empty() || rng.bounded(100) < 20;
        const std::vector<Key> &from = guess ? guesses : reached;
        if (from.empty())
            continue;
        const Key &g = from[rng.bounded(static_cast<quint32>(from.size()))];
        if (std::find(goals.begin(), goals.end(), g) == goals.end())
            goals.push_back(g);
    }
    return goals;
}

QString outcomeText(const reason::PlanResult &r)
{
    switch (r.outcome) {
    case reason::PlanResult::Outcome::Found:
        return QStringLiteral("a plan of %1 parallel step(s), validity %2")
            .arg(r.plan.levels)
            .arg(r.plan.validity);
    case reason::PlanResult::Outcome::NoPlan:
        return QStringLiteral("no plan");
    case reason::PlanResult::Outcome::Cancelled:
        return QStringLiteral("cancelled");
    case reason::PlanResult::Outcome::LengthExceeded:
        return QStringLiteral("length exceeded");
    }
    return {};
}

QString answerText(const Answer &a)
{
    if (a.gaveUp)
        return QStringLiteral("gave up");
    return a.found ? QStringLiteral("a plan of %1 parallel step(s), validity %2")
                         .arg(a.levels)
                         .arg(a.validity)
                   : QStringLiteral("no plan");
}

// Empty when the planner's answer is the solver's and its plan replays; else why not.
QString compare(const Case &c, const Answer &a, Semantics sem)
{
    const reason::PlanResult &r = c.result;
    const bool found = r.outcome == reason::PlanResult::Outcome::Found;
    if (found != a.found || (found && (r.plan.levels != a.levels || r.plan.validity != a.validity)))
        return QStringLiteral("planner: %1; brute force (%2): %3")
            .arg(outcomeText(r), QLatin1String(semanticsName(sem)), answerText(a));
    if (found)
        if (const QString e = replay(*c.model, *c.world, c.problem, sem, r.plan); !e.isEmpty())
            return QStringLiteral("the planner's plan does not replay (%1): %2")
                .arg(QLatin1String(semanticsName(sem)), e);
    return {};
}

constexpr qint64 Budget = 10000;

struct Expected
{
    bool found = true;
    int levels = 0;
    int validity = 100;
};

// For a handcrafted case: empty when the planner and the solver (in the
// given semantics) both give the expected answer and the planner's plan
// replays; else what differs.
QString verdict(const Case &c, Expected e, Semantics sem = Semantics::Leveled)
{
    if (!c.error.isEmpty())
        return c.error;
    const Answer a = Solver(c.problem, sem).solve(1000000);
    const Answer want{e.found, e.found ? e.levels : 0, e.found ? e.validity : 0, false};
    const bool found = c.result.outcome == reason::PlanResult::Outcome::Found;
    QStringList out;
    if (found != e.found ||
        (found && (c.result.plan.levels != e.levels || c.result.plan.validity != e.validity)))
        out << QStringLiteral("the planner gives %1, expected %2")
                   .arg(outcomeText(c.result), answerText(want));
    if (a.gaveUp)
        out << QStringLiteral("the brute force (%1) gave up: too many states")
                   .arg(QLatin1String(semanticsName(sem)));
    else if (a.found != e.found || (a.found && (a.levels != e.levels || a.validity != e.validity)))
        out << QStringLiteral("the brute force (%1) gives %2, expected %3")
                   .arg(QLatin1String(semanticsName(sem)), answerText(a), answerText(want));
    if (found)
        if (const QString r = replay(*c.model, *c.world, c.problem, sem, c.result.plan);
            !r.isEmpty())
            out << QStringLiteral("the planner's plan does not replay: ") + r;
    if (!out.isEmpty() && found)
        out << QStringLiteral("the planner's plan:\n") + planText(*c.model, c.result.plan);
    return out.join(QLatin1Char('\n'));
}

// Whether a step of the planner's plan binds the term.
bool planUses(const Case &c, const QString &term)
{
    const std::optional<Id> id = c.model->termId(term);
    for (const reason::PlanStep &st : c.result.plan.steps)
        if (id && st.terms.contains(*id))
            return true;
    return false;
}

// The apartment of the handcrafted cases: Прихожая leads to Кухня through
// Дверь-кухни, and round through Гостиная (Дверь-гостиной, then Дверь-купе);
// Окно-кухни also "connects" Прихожая and Кухня, but it is a window. Балкон
// has no way in. %1 is the groups, %2 the rule's threshold section, %3 the tasks.
QString apartment(const QString &groups, const QString &threshold, const QString &tasks)
{
    return QStringLiteral(R"(Предикаты:
  Позиция РБ-В_(Помещение) "Где РБ-2"
  Позиция _СОЕДИНЯЕТ_(Проём, Помещение, Помещение)
  Состояние _НАХОДИТСЯ-В-СОСТОЯНИИ_(Проём, Состояние-проёма)
Термы:
  Помещение это Терм
  Проём это Терм
  Дверь это Проём
  Окно это Проём
  Состояние-проёма это Терм
  Открыта это Состояние-проёма
  Прихожая это Помещение
  Гостиная это Помещение
  Кухня это Помещение
  Балкон это Помещение
  Дверь-кухни это Дверь
  Дверь-гостиной это Дверь
  Дверь-купе-кухни это Дверь
  Окно-кухни это Окно
Группа: Карта
  _СОЕДИНЯЕТ_(Дверь-кухни, Прихожая, Кухня)
  _СОЕДИНЯЕТ_(Дверь-гостиной, Прихожая, Гостиная)
  _СОЕДИНЯЕТ_(Дверь-купе-кухни, Гостиная, Кухня)
  _СОЕДИНЯЕТ_(Окно-кухни, Прихожая, Кухня)
Группа: Старт
  РБ-В_(Прихожая)
%1
Действие: Проезд-через_из_в_
(Параметры: Дверь ?д, Помещение ?из, Помещение ?в)
(Предусловие:
  РБ-В_(?из)
  _СОЕДИНЯЕТ_(?д, ?из, ?в)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(?д, Открыта))
(Эффект+: РБ-В_(?в))
(Эффект-: РБ-В_(?из))
%2
%3)")
        .arg(groups, threshold, tasks);
}

// step evaluations per instance: keeps each one tiny

} // namespace

class TestPlannerBrute : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<Models> m_models;

private Q_SLOTS:
    void initTestCase()
    {
        m_models = std::make_unique<Models>();
        g_models = m_models.get();
    }
    void cleanupTestCase()
    {
        g_models = nullptr;
        m_models.reset();
    }
    void randomModels();
    void typingWindowIsNoDoor();
    void typingTwoParents();
    void thresholdBelowIsNotPassed();
    void shortestBeforeMostValid();
    void laterGroupOverrides();
    void unreachableGoalHasNoPlan();
    void goalsThatExcludeEachOther();
    void goalsAlreadyHold();
    void loweringWithinAStep();
    void parallelStepReadsTheStateBeforeIt();
    void sameFactAddedAtTwoValidities();
    void logicRuleOverChangingFacts();
    void sampleTasks();
};

void TestPlannerBrute::randomModels()
{
    // SEMA_PLANNER_BRUTE_CASES=N compares more cases (seeds 1, 2, ...), by hand.
    const int more = qEnvironmentVariableIntValue("SEMA_PLANNER_BRUTE_CASES");
    const int wanted = more > 0 ? more : 250;
    int compared = 0, tooBig = 0, found = 0, noPlan = 0, parallel = 0, seed = 0;
    int briefDiffs = 0, independentDiffs = 0, stepValidityDiffs = 0;
    QString firstBrief, firstIndependent;
    QStringList failures;
    QString firstText, firstOutcome; // the first failing case, to load again from its text
    while (compared < wanted && seed < 4 * wanted) {
        ++seed;
        Generator gen(static_cast<quint32>(seed));
        const QString model = gen.model();
        Case c = loadCase(model);
        QVERIFY2(c.error.isEmpty(),
                 qPrintable(QStringLiteral("seed %1: %2\n%3").arg(seed).arg(c.error, model)));
        const Model &m = *c.model;
        QList<Id> context;
        for (const QString &g : gen.context())
            context << *m.groupId(g);
        std::vector<Key> guesses;
        for (const QString &g : gen.goalCandidates())
            if (const std::optional<Key> k = resolve(m, g))
                guesses.push_back(*k);
        const std::vector<Key> goals =
            walkGoals(readProblem(m, context, {}), static_cast<quint32>(seed), guesses);
        QVERIFY(!goals.empty());
        planCase(c, context, goals);
        QVERIFY2(c.problem.error.isEmpty(), qPrintable(c.problem.error));

        const Answer leveled = Solver(c.problem, Semantics::Leveled).solve(Budget);
        if (leveled.gaveUp) {
            ++tooBig;
            continue;
        }
        ++compared;
        const bool planFound = c.result.outcome == reason::PlanResult::Outcome::Found;
        found += leveled.found;
        noPlan += !leveled.found;
        parallel += planFound &&
                    c.result.plan.steps.size() > static_cast<std::size_t>(c.result.plan.levels);
        // The whole case as one file: the model and the task the planner was given.
        QStringList goalText;
        for (const Key &k : goals)
            goalText << keyText(m, k);
        const QString text =
            model +
            QStringLiteral("Задача: Проверка\n(Контекст: %1)\n(Цель: %2)\n")
                .arg(gen.context().join(QStringLiteral(", ")), goalText.join(QLatin1Char(' ')));
        const QString where = QStringLiteral("seed %1\n%2planner's plan:\n%3\n")
                                  .arg(seed)
                                  .arg(text, planText(m, c.result.plan));
        const qsizetype failuresBefore = failures.size();
        if (const QString e = compare(c, leveled, Semantics::Leveled); !e.isEmpty())
            failures << QStringLiteral("%1\n%2").arg(e, where);
        if (planFound) {
            // Any plan of the planner is one in the weaker semantics too.
            for (Semantics s : {Semantics::Brief, Semantics::Independent})
                if (const QString e = replay(m, *c.world, c.problem, s, c.result.plan,
                                             s == Semantics::Brief ? &stepValidityDiffs : nullptr);
                    !e.isEmpty())
                    failures << QStringLiteral("%1 (%2)\n%3")
                                    .arg(e, QLatin1String(semanticsName(s)), where);
        }
        // Where the weaker semantics give another answer (a shorter or more
        // valid plan, never a worse one): counted and shown, not failed.
        for (Semantics s : {Semantics::Brief, Semantics::Independent}) {
            const Answer a = Solver(c.problem, s).solve(Budget);
            if (a.gaveUp)
                continue;
            const bool weaker = a.found >= leveled.found &&
                                (!leveled.found || a.levels < leveled.levels ||
                                 (a.levels == leveled.levels && a.validity >= leveled.validity));
            if (!weaker)
                failures << QStringLiteral("the %1 semantics gives %2, the leveled %3: the solver "
                                           "is wrong\n%4")
                                .arg(QLatin1String(semanticsName(s)), answerText(a),
                                     answerText(leveled), where);
            if (a.found != leveled.found || a.levels != leveled.levels ||
                a.validity != leveled.validity) {
                int &count = s == Semantics::Brief ? briefDiffs : independentDiffs;
                QString &first = s == Semantics::Brief ? firstBrief : firstIndependent;
                if (count++ == 0)
                    first = QStringLiteral("%1: %2 against the planner's %3\n%4")
                                .arg(QLatin1String(semanticsName(s)), answerText(a),
                                     outcomeText(c.result), where);
            }
        }
        if (firstText.isEmpty() && failures.size() > failuresBefore) {
            firstText = text;
            firstOutcome = outcomeText(c.result);
        }
    }
    if (!failures.isEmpty()) {
        // The printed text must be the whole case: loaded on its own, with its
        // task, it gives the planner's answer again.
        Case again = loadCase(firstText);
        planTask(again, QStringLiteral("Проверка"));
        failures[0] +=
            again.error.isEmpty() && outcomeText(again.result) == firstOutcome
                ? QStringLiteral("(the text alone gives the planner's answer again)")
                : QStringLiteral("(the text alone does NOT give the planner's answer "
                                 "again: %1)")
                      .arg(again.error.isEmpty() ? outcomeText(again.result) : again.error);
    }
    qInfo("%d random models compared (%d with a plan, %d with none, %d with a parallel step), "
          "%d too big skipped",
          compared, found, noPlan, parallel, tooBig);
    qInfo("differences with the weaker semantics: brief %d, independent %d; planner step "
          "validities not those before their parallel step: %d",
          briefDiffs, independentDiffs, stepValidityDiffs);
    if (!firstBrief.isEmpty())
        qInfo("first brief difference, %s", qPrintable(firstBrief));
    if (!firstIndependent.isEmpty())
        qInfo("first independent difference, %s", qPrintable(firstIndependent));
    for (const QString &f : std::as_const(failures))
        qWarning("%s", qPrintable(f));
    QVERIFY2(failures.isEmpty(), qPrintable(QStringLiteral("%1 mismatch(es), the first:\n%2")
                                                .arg(failures.size())
                                                .arg(failures.value(0))));
    QVERIFY2(compared >= 200,
             qPrintable(QStringLiteral("only %1 instances small enough").arg(compared)));
    // The cases must exercise what is compared.
    QVERIFY(found >= 100);
    QVERIFY(noPlan >= 20);
    QVERIFY(parallel >= 20);
}

// A parameter typed Дверь never binds Окно-кухни, though through the window
// the kitchen is one step away.
void TestPlannerBrute::typingWindowIsNoDoor()
{
    const QString text = apartment(QStringLiteral(R"(Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-купе-кухни, Открыта)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Окно-кухни, Открыта))"),
                                   {}, QStringLiteral(R"(Задача: В-кухню
(Контекст: Карта, Утро, Старт)
(Цель: РБ-В_(Кухня)))"));
    Case c = loadCase(text);
    planTask(c, QStringLiteral("В-кухню"));
    const QString v = verdict(c, {true, 2, 100});
    QVERIFY2(v.isEmpty(), qPrintable(v));
    QVERIFY(!planUses(c, QStringLiteral("Окно-кухни")));
    QVERIFY(planUses(c, QStringLiteral("Гостиная")));
}

// A term under two parent types binds as either: a French window that is
// also a door is passed, and the plan is one step.
void TestPlannerBrute::typingTwoParents()
{
    QString text = apartment(QStringLiteral(R"(Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-купе-кухни, Открыта)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Окно-кухни, Открыта))"),
                             {}, QStringLiteral(R"(Задача: В-кухню
(Контекст: Карта, Утро, Старт)
(Цель: РБ-В_(Кухня)))"));
    text.replace(QStringLiteral("Окно-кухни это Окно"),
                 QStringLiteral("Окно-кухни это Окно, Дверь"));
    Case c = loadCase(text);
    planTask(c, QStringLiteral("В-кухню"));
    const QString v = verdict(c, {true, 1, 100});
    QVERIFY2(v.isEmpty(), qPrintable(v));
    QVERIFY(planUses(c, QStringLiteral("Окно-кухни")));
}

// Дверь-кухни is open only as an assumption of 40, below the threshold 50:
// the robot goes round through Гостиная, and the plan is as valid as its
// least sure door, Дверь-купе-кухни at 70.
void TestPlannerBrute::thresholdBelowIsNotPassed()
{
    const QString groups = QStringLiteral(R"(Группа: Вечер
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта) : 40
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта) : 90
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-купе-кухни, Открыта) : 70)");
    const QString task = QStringLiteral(R"(Задача: В-кухню
(Контекст: Карта, Вечер, Старт)
(Цель: РБ-В_(Кухня)))");
    {
        Case c = loadCase(apartment(groups, {}, task));
        planTask(c, QStringLiteral("В-кухню"));
        const QString v = verdict(c, {true, 2, 70});
        QVERIFY2(v.isEmpty(), qPrintable(v));
        QVERIFY(!planUses(c, QStringLiteral("Дверь-кухни")));
        QCOMPARE(c.result.plan.steps.size(), 2u);
        QCOMPARE(c.result.plan.steps[0].validity, 90);
        QCOMPARE(c.result.plan.steps[1].validity, 70);
    }
    {
        // At threshold 80 the 70 of Дверь-купе-кухни is not enough either.
        Case c = loadCase(apartment(groups, QStringLiteral("(Порог: 80)"), task));
        planTask(c, QStringLiteral("В-кухню"));
        const QString v = verdict(c, {false});
        QVERIFY2(v.isEmpty(), qPrintable(v));
    }
}

// The shortest plan comes first, though a longer one is more valid: through
// Дверь-кухни at 50 rather than round at 70. At 40 with threshold 40 the
// robot can drive through it, but is then in Кухня only with validity 40,
// below what a goal needs (50).
void TestPlannerBrute::shortestBeforeMostValid()
{
    const QString groups = QStringLiteral(R"(Группа: Вечер
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта) : %1
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта) : 90
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-купе-кухни, Открыта) : 70)");
    const QString task = QStringLiteral(R"(Задача: В-кухню
(Контекст: Карта, Вечер, Старт)
(Цель: РБ-В_(Кухня)))");
    {
        Case c = loadCase(apartment(groups.arg(50), {}, task));
        planTask(c, QStringLiteral("В-кухню"));
        const QString v = verdict(c, {true, 1, 50});
        QVERIFY2(v.isEmpty(), qPrintable(v));
        QVERIFY(planUses(c, QStringLiteral("Дверь-кухни")));
    }
    {
        Case c = loadCase(apartment(groups.arg(40), QStringLiteral("(Порог: 40)"), task));
        planTask(c, QStringLiteral("В-кухню"));
        const QString v = verdict(c, {true, 2, 70});
        QVERIFY2(v.isEmpty(), qPrintable(v));
        QVERIFY(!planUses(c, QStringLiteral("Дверь-кухни")));
    }
}

// A later group of the context overrides an earlier one, down to false (0).
void TestPlannerBrute::laterGroupOverrides()
{
    Case c = loadCase(apartment(QStringLiteral(R"(Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта) : 90
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта) : 100
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-купе-кухни, Открыта) : 60
Группа: Вечер
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта) : 30
Группа: Ночь
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта) : 0
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-купе-кухни, Открыта) : 0)"),
                                {}, QStringLiteral(R"(Задача: Вечер-затем-утро
(Контекст: Карта, Вечер, Утро, Старт)
(Цель: РБ-В_(Кухня))
Задача: Утро-затем-вечер
(Контекст: Карта, Утро, Вечер, Старт)
(Цель: РБ-В_(Кухня))
Задача: Утро-затем-ночь
(Контекст: Карта, Утро, Ночь, Старт)
(Цель: РБ-В_(Кухня))
Задача: Ночь-затем-утро
(Контекст: Карта, Ночь, Утро, Старт)
(Цель: РБ-В_(Кухня)))")));
    QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
    const struct
    {
        const char *task;
        Expected expected;
    } cases[] = {
        {"Вечер-затем-утро", {true, 1, 90}}, // Утро's 90 for Дверь-кухни wins
        {"Утро-затем-вечер", {true, 2, 60}}, // Вечер's 30: round through Гостиная
        {"Утро-затем-ночь", {false}},        // both ways to Кухня closed
        {"Ночь-затем-утро", {true, 1, 90}},
    };
    for (const auto &k : cases) {
        planTask(c, QString::fromUtf8(k.task));
        const QString v = verdict(c, k.expected);
        QVERIFY2(v.isEmpty(),
                 qPrintable(QStringLiteral("%1: %2").arg(QString::fromUtf8(k.task), v)));
    }
}

// No way leads to Балкон: no plan, and the planner names the goal as one
// that can never hold.
void TestPlannerBrute::unreachableGoalHasNoPlan()
{
    Case c = loadCase(apartment(QStringLiteral(R"(Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта))"),
                                {}, QStringLiteral(R"(Задача: На-балкон
(Контекст: Карта, Утро, Старт)
(Цель: РБ-В_(Балкон)))")));
    planTask(c, QStringLiteral("На-балкон"));
    const QString v = verdict(c, {false});
    QVERIFY2(v.isEmpty(), qPrintable(v));
    QCOMPARE(c.result.unreachable.size(), 1u);
    QVERIFY(!c.result.goalsConflict);
}

// Each goal can be reached, never both: the robot is in one room at a time.
void TestPlannerBrute::goalsThatExcludeEachOther()
{
    Case c = loadCase(apartment(QStringLiteral(R"(Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-гостиной, Открыта))"),
                                {}, QStringLiteral(R"(Задача: Везде
(Контекст: Карта, Утро, Старт)
(Цель: РБ-В_(Кухня) РБ-В_(Гостиная)))")));
    planTask(c, QStringLiteral("Везде"));
    const QString v = verdict(c, {false});
    QVERIFY2(v.isEmpty(), qPrintable(v));
    QVERIFY(c.result.unreachable.empty());
    QVERIFY(c.result.goalsConflict);
}

// Goals that already hold need no step, and the plan is as valid as they
// are. Where РБ-2 is in Прихожая only with validity 40, it cannot drive from
// there (threshold 50).
void TestPlannerBrute::goalsAlreadyHold()
{
    Case c = loadCase(apartment(QStringLiteral(R"(Группа: Утро
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта)
Группа: Где-то
  РБ-В_(Прихожая) : 70
Группа: Вряд-ли
  РБ-В_(Прихожая) : 40)"),
                                {}, QStringLiteral(R"(Задача: Уже-там
(Контекст: Карта, Утро, Старт)
(Цель: РБ-В_(Прихожая))
Задача: Наверное-там
(Контекст: Карта, Утро, Где-то)
(Цель: РБ-В_(Прихожая) _СОЕДИНЯЕТ_(Дверь-кухни, Прихожая, Кухня))
Задача: Вряд-ли-там
(Контекст: Карта, Утро, Вряд-ли)
(Цель: РБ-В_(Кухня)))")));
    QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
    const struct
    {
        const char *task;
        Expected expected;
    } cases[] = {
        {"Уже-там", {true, 0, 100}},
        {"Наверное-там", {true, 0, 70}},
        {"Вряд-ли-там", {false}},
    };
    for (const auto &k : cases) {
        planTask(c, QString::fromUtf8(k.task));
        const QString v = verdict(c, k.expected);
        QVERIFY2(v.isEmpty(),
                 qPrintable(QStringLiteral("%1: %2").arg(QString::fromUtf8(k.task), v)));
    }
}

// Two actions of one parallel step, one adding a fact another reads, at a
// lower validity than it had: done in that order, the second could not
// apply. The issue's semantics (preconditions read before the step) would
// allow the step; the planner does not, and neither does the solver's
// "independent" semantics: a parallel step must be valid in every order,
// since the robot does its actions one after another.
void TestPlannerBrute::loweringWithinAStep()
{
    Case c = loadCase(QStringLiteral(R"(Предикаты:
  Состояние _ЕСТЬ-НОЧНИК_(Комната)
  Состояние _ОСВЕЩЕНА_(Комната)
  Состояние _ВИДНА_(Дверь)
  Состояние _СФОТОГРАФИРОВАНА_(Дверь)
Термы:
  Комната это Терм
  Дверь это Терм
  Кухня это Комната
  Дверь-кухни это Дверь
Группа: Вечер
  _ЕСТЬ-НОЧНИК_(Кухня) : 60
  _ВИДНА_(Дверь-кухни) : 90
Действие: Включение-ночника_
(Параметры: Комната ?к)
(Предусловие: _ЕСТЬ-НОЧНИК_(?к))
(Эффект+: _ОСВЕЩЕНА_(?к) _ВИДНА_(Дверь-кухни))
Действие: Фотосъёмка_
(Параметры: Дверь ?д)
(Предусловие: _ВИДНА_(?д))
(Эффект+: _СФОТОГРАФИРОВАНА_(?д))
(Порог: 80)
Задача: Проверка
(Контекст: Вечер)
(Цель: _ОСВЕЩЕНА_(Кухня) _СФОТОГРАФИРОВАНА_(Дверь-кухни)))"));
    planTask(c, QStringLiteral("Проверка"));
    for (Semantics s : {Semantics::Leveled, Semantics::Independent}) {
        const QString v = verdict(c, {true, 2, 60}, s);
        QVERIFY2(v.isEmpty(), qPrintable(v));
    }
    const QString brief = verdict(c, {true, 1, 60}, Semantics::Brief);
    QVERIFY2(brief.contains(QStringLiteral("the planner gives a plan of 2")), qPrintable(brief));
    QVERIFY2(!brief.contains(QStringLiteral("brute force")), qPrintable(brief));
    // Фотосъёмка first: done second, it would read _ВИДНА_ at 60.
    QCOMPARE(c.result.plan.steps.size(), 2u);
    QCOMPARE(c.model->rule(c.result.plan.steps[0].rule)->name, QStringLiteral("Фотосъёмка_"));
}

// An action of a parallel step that adds a precondition of another action
// of the same step, at a higher validity than it had, does not make that
// precondition surer for the other: all the actions of a step apply in the
// state before it. Осмотр-двери_(Дверь-кухни) relies on _ВИДНА_ at 70, and
// so does the plan. With a second door seen at 90 the plan through it is
// the most valid one of one step.
void TestPlannerBrute::parallelStepReadsTheStateBeforeIt()
{
    const QString text = QStringLiteral(R"(Предикаты:
  Состояние _ОСВЕЩЕНА_(Комната)
  Состояние _ВИДНА_(Дверь)
  Состояние _ОСМОТРЕНА_(Комната)
Термы:
  Комната это Терм
  Дверь это Терм
  Кухня это Комната
  Дверь-кухни это Дверь
  %1
Группа: Вечер
  _ВИДНА_(Дверь-кухни) : 70
  %2
Действие: Включение-света_
(Параметры: Комната ?к)
(Эффект+: _ОСВЕЩЕНА_(?к) _ВИДНА_(Дверь-кухни))
Действие: Осмотр_через_
(Параметры: Комната ?к, Дверь ?д)
(Предусловие: _ВИДНА_(?д))
(Эффект+: _ОСМОТРЕНА_(?к))
Задача: Проверка
(Контекст: Вечер)
(Цель: _ОСВЕЩЕНА_(Кухня) _ОСМОТРЕНА_(Кухня)))");
    QStringList failures;
    {
        Case c = loadCase(text.arg(QString(), QString()));
        planTask(c, QStringLiteral("Проверка"));
        if (const QString v = verdict(c, {true, 1, 70}); !v.isEmpty())
            failures << QStringLiteral("one door: ") + v;
    }
    {
        Case c = loadCase(text.arg(QStringLiteral("Дверь-спальни это Дверь"),
                                   QStringLiteral("_ВИДНА_(Дверь-спальни) : 90")));
        planTask(c, QStringLiteral("Проверка"));
        if (const QString v = verdict(c, {true, 1, 90}); !v.isEmpty())
            failures << QStringLiteral("two doors: ") + v;
        else if (!planUses(c, QStringLiteral("Дверь-спальни")))
            failures << QStringLiteral("two doors: the plan does not go through Дверь-спальни");
    }
    QVERIFY2(failures.isEmpty(), qPrintable(failures.join(QLatin1Char('\n'))));
}

// Two actions that would give one fact different validities interfere: done
// one after the other, the fact ends with the validity of whichever ran last,
// so they are not independent and cannot share a parallel step
// (docs/planner.md). Открывание-двери_ (threshold 80, on a fact of 90) and
// Включение-света_ (on an assumption of 60) both mark the kitchen checked:
// two parallel steps, validity 60.
void TestPlannerBrute::sameFactAddedAtTwoValidities()
{
    Case c = loadCase(QStringLiteral(R"(Предикаты:
  Состояние _ЗАКРЫТА_(Дверь)
  Состояние _ОТКРЫТА_(Дверь)
  Состояние _СВЕТ-ВЫКЛЮЧЕН_(Комната)
  Состояние _СВЕТ-ВКЛЮЧЕН_(Комната)
  Состояние _ПРОВЕРЕНА_(Комната)
Термы:
  Комната это Терм
  Дверь это Терм
  Кухня это Комната
  Дверь-кухни это Дверь
Группа: Вечер
  _ЗАКРЫТА_(Дверь-кухни) : 90
  _СВЕТ-ВЫКЛЮЧЕН_(Кухня) : 60
Действие: Открывание-двери_
(Параметры: Дверь ?д)
(Предусловие: _ЗАКРЫТА_(?д))
(Эффект+: _ОТКРЫТА_(?д) _ПРОВЕРЕНА_(Кухня))
(Эффект-: _ЗАКРЫТА_(?д))
(Порог: 80)
Действие: Включение-света_
(Параметры: Комната ?к)
(Предусловие: _СВЕТ-ВЫКЛЮЧЕН_(?к))
(Эффект+: _СВЕТ-ВКЛЮЧЕН_(?к) _ПРОВЕРЕНА_(?к))
(Эффект-: _СВЕТ-ВЫКЛЮЧЕН_(?к))
Задача: Проверка
(Контекст: Вечер)
(Цель: _ОТКРЫТА_(Дверь-кухни) _СВЕТ-ВКЛЮЧЕН_(Кухня)))"));
    planTask(c, QStringLiteral("Проверка"));
    const QString v = verdict(c, {true, 2, 60}, Semantics::Leveled);
    QVERIFY2(v.isEmpty(), qPrintable(v));
}

// The state is always closed under the Logic rules (DESIGN §3), also under
// one that reads a fact actions change: once in Кухня, lit at 80, РБ-2 sees
// it. (The solver knows static Logic rules only: the planner is checked by
// hand here.)
void TestPlannerBrute::logicRuleOverChangingFacts()
{
    Case c = loadCase(QStringLiteral(R"(Предикаты:
  Позиция РБ-В_(Помещение)
  Позиция _СОЕДИНЯЕТ_(Помещение, Помещение)
  Состояние _ОСВЕЩЕНО_(Помещение)
  Состояние РБ-ВИДИТ_(Помещение)
Термы:
  Помещение это Терм
  Прихожая это Помещение
  Кухня это Помещение
Группа: Вечер
  РБ-В_(Прихожая)
  _СОЕДИНЯЕТ_(Прихожая, Кухня)
  _ОСВЕЩЕНО_(Кухня) : 80
Действие: Проезд_из_в_
(Параметры: Помещение ?из, Помещение ?в)
(Предусловие: РБ-В_(?из) _СОЕДИНЯЕТ_(?из, ?в))
(Эффект+: РБ-В_(?в))
(Эффект-: РБ-В_(?из))
Логика: Видимость
(Параметры: Помещение ?п)
(Предусловие: РБ-В_(?п) _ОСВЕЩЕНО_(?п))
(Эффект+: РБ-ВИДИТ_(?п))
Задача: Проверка
(Контекст: Вечер)
(Цель: РБ-ВИДИТ_(Кухня)))"));
    planTask(c, QStringLiteral("Проверка"));
    QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
    QVERIFY2(c.result.outcome == reason::PlanResult::Outcome::Found,
             qPrintable(outcomeText(c.result)));
    QCOMPARE(c.result.plan.levels, 1);
    QCOMPARE(c.result.plan.validity, 80);
}

// The sample apartment's own tasks, with the lengths and validities its
// comments work out by hand: the planner and the brute force agree on them.
void TestPlannerBrute::sampleTasks()
{
    QFile f(QStringLiteral(SEMA_SOURCE_DIR "/samples/apartment.txt"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    Case c = loadCase(QString::fromUtf8(f.readAll()));
    QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
    const struct
    {
        const char *task;
        Expected expected;
    } tasks[] = {
        {"В-кухню-утром", {true, 3, 70}},
        {"В-кабинет-вечером", {true, 6, 70}},
        {"На-балкон-нельзя", {false, 0, 0}},
        {"Из-кабинета-на-кухню-на-сквозняке", {true, 7, 100}},
        {"Выключить-свет-в-спальне", {true, 6, 60}},
        {"На-зарядку-вечером", {true, 7, 70}},
        {"К-книжному-шкафу", {true, 1, 100}},
    };
    QStringList failures;
    for (const auto &t : tasks) {
        planTask(c, QString::fromUtf8(t.task));
        if (const QString v = verdict(c, t.expected); !v.isEmpty())
            failures << QString::fromUtf8(t.task) + QStringLiteral(": ") + v;
    }
    QVERIFY2(failures.isEmpty(), qPrintable(failures.join(QLatin1Char('\n'))));
}

QTEST_GUILESS_MAIN(TestPlannerBrute)
#include "tst_planner_brute.moc"
