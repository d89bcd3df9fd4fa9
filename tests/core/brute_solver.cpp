#include "brute_solver.h"

#include <QHash>
#include <QSet>
#include <QStringList>

#include <algorithm>
#include <functional>
#include <set>

namespace sema::brute {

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

int validityIn(const std::string &s, int f)
{
    return static_cast<unsigned char>(s[static_cast<std::size_t>(f)]);
}

namespace {

std::vector<int> distinct(std::vector<int> v)
{
    std::vector<int> out;
    for (int x : v)
        if (std::find(out.begin(), out.end(), x) == out.end())
            out.push_back(x);
    return out;
}

} // namespace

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

Solver::Solver(const Problem &p, Semantics sem)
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

bool Solver::applicable(const std::string &s, int a) const
{
    const Action &x = m_p.actions[static_cast<std::size_t>(a)];
    return std::all_of(x.pre.begin(), x.pre.end(), [&](int f) {
        const int v = validityIn(s, f);
        return v > 0 && v >= x.threshold;
    });
}

bool Solver::step(const std::string &s,
                  const std::vector<int> &set,
                  std::string &out,
                  int &least) const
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
                    const std::size_t ji =
                        static_cast<std::size_t>(set[j]) * m_n + static_cast<std::size_t>(set[i]);
                    const bool links =
                        i != j && (m_addsPre[ji] || (m_sem == Semantics::Leveled && m_coAdd[ji]));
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

int Solver::goalValidity(const std::string &s) const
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

Answer Solver::solve(qint64 budget) const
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

bool Solver::extend(Search &search, const std::string &s, std::size_t from) const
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

QString replay(const Model &m,
               const reason::World &world,
               const Problem &p,
               Semantics sem,
               const reason::Plan &plan,
               int *stepValidityDiffs)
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

} // namespace sema::brute
