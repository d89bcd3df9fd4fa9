#include "export/pddl.h"

#include "model/model.h"
#include "notation/keywords.h"
#include "reason/grounding.h"
#include "reason/planner.h"
#include "reason/world.h"
#include "store/database.h"

#include <QFileInfo>
#include <QSet>

#include <algorithm>
#include <map>
#include <set>

namespace sema::pddl {

namespace {

using reason::FactId;

// Unique identifiers of one PDDL name space, taken in a fixed order.
class Namer
{
public:
    Namer()
    {
        // Words PDDL readers treat specially.
        for (const char *w :
             {"and",    "not",    "or",     "imply",  "exists",     "forall",   "when",
              "either", "object", "define", "domain", "problem",    "number",   "at",
              "over",   "start",  "end",    "all",    "total-cost", "increase", "decrease"})
            m_used.insert(QLatin1String(w));
    }
    QString take(const QString &base)
    {
        QString name = base;
        for (int n = 2; m_used.contains(name); ++n)
            name = base + QLatin1Char('-') + QString::number(n);
        m_used.insert(name);
        return name;
    }

private:
    QSet<QString> m_used;
};

struct Schema
{
    const Rule *rule = nullptr;
    QStringList vars;                    // per parameter: its PDDL variable, "" for a constant
    QList<std::pair<Id, QString>> typed; // (type-term, variable) per variable parameter
    QHash<QString, QString> byName;      // the rule's variable -> its PDDL variable
};

QString levelSuffix(int validity)
{
    return QStringLiteral("-v%1").arg(validity);
}

QString ruleKind(int typeId)
{
    return notation::spelling(notation::ruleHeader(typeId), notation::Language::Russian);
}

class Builder
{
public:
    Builder(reason::World &world, const Problem &problem)
        : m_world(world)
        , m_model(world.model())
        , m_problem(problem)
    {}

    Export run();

private:
    void classifyRules();
    void chooseLevels();
    void nameModel();
    void collectFacts();
    QString atom(const Statement &st, const Schema &s, int level) const;
    QString factAtom(FactId f, int level) const;
    QString signature(Id predicate) const;
    QString actionText(const Schema &s, int level) const;
    QString header(const QString &what) const;
    QString domainText() const;
    QString problemText() const;
    int levelOf(int validity) const
    {
        const auto it = std::lower_bound(m_e.levels.begin(), m_e.levels.end(), validity);
        return static_cast<int>(it - m_e.levels.begin());
    }

    reason::World &m_world;
    const Model &m_model;
    const Problem &m_problem;
    reason::Grounding m_g;
    Export m_e;
    QHash<Id, QString> m_termName, m_predicateBase, m_ruleBase;
    QHash<Id, Predicate> m_predicates;
    std::vector<Schema> m_schemas;
    std::set<Id> m_constants, m_objects, m_usedPredicates, m_types;
    std::vector<std::pair<FactId, int>> m_init; // the context's facts kept, with validity
    int m_goalLevel = 0;
    QString m_domainName, m_problemName;
};

Export Builder::run()
{
    m_g = reason::ground(m_world, m_world.context(m_problem.context));
    m_e.warnings = m_g.warnings;
    classifyRules();
    chooseLevels();
    nameModel();
    collectFacts();
    m_e.domain = domainText();
    m_e.problem = problemText();
    for (const QStringList &names : std::as_const(m_e.actions))
        for (const QString &n : names)
            m_e.actionCount += n.isEmpty() ? 0 : 1;
    m_e.objectCount = static_cast<qsizetype>(m_objects.size() + m_constants.size());
    for (Id type : m_types)
        m_e.initCount += static_cast<qsizetype>(m_world.below(type).size());
    for (const auto &[f, v] : m_init)
        for (int l = 0; l < static_cast<int>(m_e.levels.size()) && m_e.levels[l] <= v; ++l)
            ++m_e.initCount;
    return std::move(m_e);
}

// Which rules become actions; what is left out, and why, goes to the comments.
void Builder::classifyRules()
{
    for (const Rule &r : m_world.rules()) {
        const QString head = QStringLiteral("%1: %2").arg(ruleKind(r.typeId), r.name);
        if (r.typeId == static_cast<int>(RuleType::Event)) {
            m_e.omitted << head + QStringLiteral(" — an event: not the robot's choice");
            continue;
        }
        if (r.typeId == static_cast<int>(RuleType::Logic)) {
            bool fluent = false;
            for (Section sec : {Section::Precondition, Section::EffectAdd})
                for (const Statement &st : r.section(sec))
                    fluent = fluent || m_g.fluentPredicates.contains(st.predicateId);
            m_e.omitted << head + (fluent ? QStringLiteral(" — reads facts that actions change: "
                                                           "STRIPS has no derived predicates "
                                                           "(Sema's planner re-derives it after "
                                                           "every step)")
                                          : QStringLiteral(" — static: its conclusions are in "
                                                           "the initial state"));
            continue;
        }
        if (r.section(Section::EffectAdd).isEmpty() && r.section(Section::EffectDel).isEmpty()) {
            m_e.omitted << head + QStringLiteral(" — a reflex (no effects): never a plan step");
            continue;
        }
        Schema s;
        s.rule = &r;
        Namer vars;
        for (const RuleParam &p : r.params) {
            if (p.isConstant()) {
                s.vars << QString();
                continue;
            }
            const QString v =
                QLatin1Char('?') + vars.take(identifier(p.varName, QStringLiteral("v")));
            s.byName.insert(p.varName, v);
            s.vars << v;
            s.typed.append({p.typeTermId, v});
        }
        QString problem;
        for (int si = 0; si < SectionCount && problem.isEmpty(); ++si)
            for (const Statement &st : r.sections[si]) {
                if (m_world.arity(st.predicateId) != st.args.size())
                    problem = QStringLiteral("a statement has %1 terms, its predicate %2 slots")
                                  .arg(st.args.size())
                                  .arg(m_world.arity(st.predicateId));
                for (const Arg &a : st.args)
                    if (a.isVar && !s.byName.contains(a.varName))
                        problem = QStringLiteral("%1 is not one of its parameters").arg(a.varName);
            }
        if (!problem.isEmpty()) {
            // Sema's planner cannot read such a rule either (sema-cli check names it).
            m_e.warnings << head + QStringLiteral(": ") + problem + QStringLiteral("; left out");
            m_e.omitted << head + QStringLiteral(" — ") + problem;
            continue;
        }
        for (int si = 0; si < SectionCount; ++si)
            for (const Statement &st : r.sections[si]) {
                m_usedPredicates.insert(st.predicateId);
                for (const Arg &a : st.args)
                    if (!a.isVar)
                        m_constants.insert(a.termId);
            }
        for (const auto &[type, v] : s.typed)
            m_types.insert(type);
        m_schemas.push_back(std::move(s));
    }
    for (FactId f : m_problem.goals)
        m_usedPredicates.insert(m_world.facts().predicate(f));
}

// The validity levels to tell apart. Sema's planner first searches at its
// lowest bound (Planner::plan): the lowest validity in the context that
// reaches the lowest threshold of a ground action or of the goals; facts
// below it take no part. When every fact an action could read (or a goal
// names) is either below that bound or at least the highest threshold, a
// precondition that holds holds at every threshold: one level is exact.
// Otherwise the problem keeps one copy of each predicate per threshold, as
// the planner's own STRIPS encoding does.
void Builder::chooseLevels()
{
    int lowest = reason::Planner::GoalThreshold;
    for (const reason::GroundRule &a : m_g.actions)
        lowest = std::min(lowest, a.threshold);
    int bound = 100;
    for (const auto &[f, v] : m_g.initial)
        if (v >= lowest)
            bound = std::min(bound, v);
    std::set<int> thresholds{reason::Planner::GoalThreshold};
    QSet<Id> read;
    for (const Schema &s : m_schemas) {
        thresholds.insert(s.rule->effectiveThreshold());
        for (const Statement &st : s.rule->section(Section::Precondition))
            read.insert(st.predicateId);
    }
    const std::set<FactId> goals(m_problem.goals.begin(), m_problem.goals.end());
    const int top = *thresholds.rbegin();
    bool uniform = true;
    for (const auto &[f, v] : m_g.initial)
        if (v >= bound && v < top &&
            (read.contains(m_world.facts().predicate(f)) || goals.contains(f)))
            uniform = false;
    m_e.levels = {bound};
    if (!uniform)
        for (int t : thresholds)
            if (t > bound)
                m_e.levels.push_back(t);
    m_goalLevel =
        m_e.levels.size() == 1 ? 0 : levelOf(std::max(bound, reason::Planner::GoalThreshold));
}

// Names for the whole model, in ID order: a term keeps its name in every
// context and every export of the same model.
void Builder::nameModel()
{
    Namer objects, predicates, actions;
    QList<Term> terms = m_model.terms();
    std::sort(terms.begin(), terms.end(), [](const Term &a, const Term &b) { return a.id < b.id; });
    for (const Term &t : terms)
        m_termName.insert(t.id, objects.take(identifier(t.name, QStringLiteral("t"))));
    QList<Predicate> preds = m_model.predicates();
    std::sort(preds.begin(), preds.end(), [](const auto &a, const auto &b) { return a.id < b.id; });
    for (const Predicate &p : preds) {
        m_predicates.insert(p.id, p);
        m_predicateBase.insert(p.id, predicates.take(identifier(p.name, QStringLiteral("p"))));
    }
    QList<Rule> rules = m_world.rules();
    std::sort(rules.begin(), rules.end(), [](const Rule &a, const Rule &b) { return a.id < b.id; });
    for (const Rule &r : rules)
        if (r.typeId == static_cast<int>(RuleType::Action))
            m_ruleBase.insert(r.id, actions.take(identifier(r.name, QStringLiteral("a"))));
    // Type predicates come after the model's own: they never rename one.
    for (Id t : m_types)
        m_e.typePredicates.insert(t, predicates.take(QStringLiteral("is-") + m_termName.value(t)));

    const int L = static_cast<int>(m_e.levels.size());
    for (const Predicate &p : preds) {
        QStringList names;
        for (int l = 0; l < L; ++l)
            names << (L == 1 ? m_predicateBase.value(p.id)
                             : predicates.take(m_predicateBase.value(p.id) +
                                               levelSuffix(m_e.levels[l])));
        m_e.predicates.insert(p.id, names);
    }
    for (const Schema &s : m_schemas) {
        const QString base = m_ruleBase.value(s.rule->id);
        const int first = L == 1 ? 0 : levelOf(s.rule->effectiveThreshold());
        QStringList names;
        for (int l = 0; l < L; ++l)
            names << (L == 1      ? base
                      : l < first ? QString()
                                  : actions.take(base + levelSuffix(m_e.levels[l])));
        m_e.actions.insert(s.rule->id, names);
        m_e.parameters.insert(s.rule->id, s.vars);
    }
    m_e.objects = m_termName;
    m_domainName = identifier(m_problem.domainName, QStringLiteral("d"));
    m_problemName =
        identifier(m_problem.problemName.isEmpty() ? QStringLiteral("goal") : m_problem.problemName,
                   QStringLiteral("p"));
}

// The initial state: the context's facts (closed under the static Logic
// rules) at or above the bound, of predicates the actions or goals name —
// a fact of any other predicate cannot change a plan.
void Builder::collectFacts()
{
    const reason::FactTable &facts = m_world.facts();
    QSet<Id> badArity;
    for (const auto &[f, v] : m_g.initial) {
        const Id p = facts.predicate(f);
        if (v < m_e.levels.front() || !m_usedPredicates.contains(p))
            continue;
        if (static_cast<int>(facts.terms(f).size()) != m_world.arity(p)) {
            badArity.insert(p);
            continue;
        }
        m_init.emplace_back(f, v);
        for (Id t : facts.terms(f))
            m_objects.insert(t);
    }
    for (Id p : badArity)
        m_e.warnings << QStringLiteral("facts of %1 with a number of terms other than its %2 "
                                       "slots are left out")
                            .arg(m_predicates.value(p).name)
                            .arg(m_world.arity(p));
    for (Id type : m_types)
        for (Id t : m_world.below(type))
            m_objects.insert(t);
    for (FactId f : m_problem.goals)
        for (Id t : facts.terms(f))
            m_objects.insert(t);
    for (Id c : m_constants)
        m_objects.erase(c);
}

QString Builder::atom(const Statement &st, const Schema &s, int level) const
{
    QString out = QLatin1Char('(') + m_e.predicates.value(st.predicateId).value(level);
    for (const Arg &a : st.args)
        out +=
            QLatin1Char(' ') + (a.isVar ? s.byName.value(a.varName) : m_termName.value(a.termId));
    return out + QLatin1Char(')');
}

QString Builder::factAtom(FactId f, int level) const
{
    const reason::FactTable &facts = m_world.facts();
    QString out = QLatin1Char('(') + m_e.predicates.value(facts.predicate(f)).value(level);
    for (Id t : facts.terms(f))
        out += QLatin1Char(' ') + m_termName.value(t);
    return out + QLatin1Char(')');
}

// "_НАХОДИТСЯ-В_(Элемент-среды, Помещение)": the original, for a comment.
QString Builder::signature(Id predicate) const
{
    const Predicate p = m_predicates.value(predicate);
    QStringList slots;
    for (Id t : p.slots)
        slots << m_model.termName(t);
    return p.name + QLatin1Char('(') + slots.join(QStringLiteral(", ")) + QLatin1Char(')');
}

QString Builder::actionText(const Schema &s, int level) const
{
    const Rule &r = *s.rule;
    const int L = static_cast<int>(m_e.levels.size());
    QStringList params, pre, eff;
    for (const QString &v : s.vars)
        if (!v.isEmpty())
            params << v;
    for (const auto &[type, v] : s.typed)
        pre << QLatin1Char('(') + m_e.typePredicates.value(type) + QLatin1Char(' ') + v +
                   QLatin1Char(')');
    for (const Statement &st : r.section(Section::Precondition))
        pre << atom(st, s, level);
    // Effect+ holds at the level of the preconditions and below; above it no
    // longer (Sema gives it the minimum validity of the preconditions).
    QSet<QString> added;
    for (const Statement &st : r.section(Section::EffectAdd))
        for (int j = 0; j < L; ++j) {
            const QString a = atom(st, s, j);
            if (L == 1 || j <= level) {
                eff << a;
                added.insert(a);
            } else {
                eff << QStringLiteral("(not ") + a + QLatin1Char(')');
            }
        }
    for (const Statement &st : r.section(Section::EffectDel))
        for (int j = 0; j < L; ++j)
            if (const QString a = atom(st, s, j); !added.contains(a))
                eff << QStringLiteral("(not ") + a + QLatin1Char(')');
    eff.removeDuplicates();

    QString out = QStringLiteral("  ; %1: %2, threshold %3")
                      .arg(ruleKind(r.typeId), r.name)
                      .arg(r.effectiveThreshold());
    if (L > 1)
        out += QStringLiteral("; every precondition with validity >= %1").arg(m_e.levels[level]);
    QStringList mapping;
    for (int i = 0; i < r.params.size(); ++i) {
        const RuleParam &p = r.params[i];
        mapping << (p.isConstant()
                        ? QStringLiteral("%1 (fixed: %2)")
                              .arg(m_model.termName(p.typeTermId), m_termName.value(p.typeTermId))
                        : QStringLiteral("%1 %2 = %3")
                              .arg(m_model.termName(p.typeTermId), p.varName, s.vars[i]));
    }
    out += QStringLiteral("\n  ; (%1)\n").arg(mapping.join(QStringLiteral(", ")));
    out += QStringLiteral("  (:action %1\n    :parameters (%2)\n    :precondition (and")
               .arg(m_e.actions.value(r.id).value(level), params.join(QLatin1Char(' ')));
    for (const QString &p : std::as_const(pre))
        out += QStringLiteral("\n      ") + p;
    out += QStringLiteral(")\n    :effect (and");
    for (const QString &e : std::as_const(eff))
        out += QStringLiteral("\n      ") + e;
    return out + QStringLiteral("))\n");
}

QString Builder::header(const QString &what) const
{
    QStringList groups;
    for (Id g : m_problem.context)
        groups << m_model.groupLabel(g);
    QString h = QStringLiteral("; Sema: the %1 of model %2, context %3.\n")
                    .arg(what, QFileInfo(m_model.database().path()).fileName(),
                         groups.join(QStringLiteral(", ")));
    if (m_e.levels.size() == 1)
        h += QStringLiteral("; Validity: only facts with validity >= %1 are in the initial "
                            "state (the lowest\n; bound Sema's planner searches at); every fact "
                            "an action could read there\n; reaches every threshold, so "
                            "thresholds change nothing: the same plans as Sema.\n")
                 .arg(m_e.levels.front());
    else {
        QStringList levels;
        for (int v : m_e.levels)
            levels << QString::number(v);
        h += QStringLiteral("; Validity levels %1: p-vN means \"p holds with validity >= N\"; "
                            "action a-vN\n; is rule a with every precondition at >= N (its "
                            "threshold at most N); its\n; Effect+ facts then hold at N and below. "
                            "Facts below %2 are left out, as\n; Sema's planner does at its lowest "
                            "bound: the same plans as Sema.\n; Fast Downward's translator "
                            "cannot tell which level of a fact an action\n; deletes and makes "
                            "these deletes conditional effects; for astar(lmcut()),\n; which "
                            "has none, run it with --translate-options\n; "
                            "--invariant-generation-max-candidates 0.\n")
                 .arg(levels.join(QStringLiteral(", ")))
                 .arg(m_e.levels.front());
    }
    h += QStringLiteral("; Not expressible: validity itself (Sema prefers, among the shortest "
                        "plans, the\n; most valid one), Event rules, reflexes and control "
                        "facts.\n; Original names are in the comments; identifiers are "
                        "transliterated.\n");
    return h;
}

QString Builder::domainText() const
{
    QString out = header(QStringLiteral("planning domain"));
    out += QStringLiteral("; Typing: a parameter of type T needs (is-T ?x), one fact per term "
                          "below T in the\n; classification (a term may have several parents, "
                          "which PDDL types cannot say).\n");
    for (const QString &o : m_e.omitted)
        out += QStringLiteral("; left out: ") + o + QLatin1Char('\n');
    out += QStringLiteral("(define (domain %1)\n  (:requirements :strips)\n").arg(m_domainName);
    if (!m_constants.empty()) {
        std::map<QString, Id> sorted;
        for (Id c : m_constants)
            sorted.emplace(m_termName.value(c), c);
        out += QStringLiteral("  (:constants\n");
        for (const auto &[name, id] : sorted)
            out += QStringLiteral("    %1 ; %2\n").arg(name, m_model.termName(id));
        out += QStringLiteral("  )\n");
    }
    out += QStringLiteral("  (:predicates\n");
    for (Id p : m_usedPredicates) {
        QString args;
        for (int i = 1; i <= m_world.arity(p); ++i)
            args += QStringLiteral(" ?a%1").arg(i);
        const QStringList names = m_e.predicates.value(p);
        for (int l = 0; l < names.size(); ++l)
            out +=
                QStringLiteral("    (%1%2) ; %3%4\n")
                    .arg(names[l], args, signature(p),
                         names.size() == 1 ? QString()
                                           : QStringLiteral(", validity >= %1").arg(m_e.levels[l]));
    }
    for (Id t : m_types)
        out += QStringLiteral("    (%1 ?x) ; ?x is below %2\n")
                   .arg(m_e.typePredicates.value(t), m_model.termName(t));
    out += QStringLiteral("  )\n");
    for (const Schema &s : m_schemas) {
        const QStringList names = m_e.actions.value(s.rule->id);
        for (int l = 0; l < names.size(); ++l)
            if (!names[l].isEmpty())
                out += actionText(s, l);
    }
    return out + QStringLiteral(")\n");
}

QString Builder::problemText() const
{
    QString out = header(QStringLiteral("planning problem"));
    out +=
        QStringLiteral("(define (problem %1)\n  (:domain %2)\n").arg(m_problemName, m_domainName);
    std::map<QString, Id> objects;
    for (Id t : m_objects)
        objects.emplace(m_termName.value(t), t);
    out += QStringLiteral("  (:objects\n");
    for (const auto &[name, id] : objects)
        out += QStringLiteral("    %1 ; %2\n").arg(name, m_model.termName(id));
    out += QStringLiteral("  )\n  (:init\n");
    QStringList typing;
    for (Id type : m_types)
        for (Id t : m_world.below(type))
            typing << QStringLiteral("(%1 %2)").arg(m_e.typePredicates.value(type),
                                                    m_termName.value(t));
    typing.sort();
    for (const QString &t : std::as_const(typing))
        out += QStringLiteral("    ") + t + QLatin1Char('\n');
    // A fact's copies stay together, in the order of its lowest one.
    std::map<QString, std::pair<FactId, int>> facts;
    for (const auto &[f, v] : m_init)
        facts.emplace(factAtom(f, 0), std::pair{f, v});
    for (const auto &[text, fv] : facts) {
        const auto [f, v] = fv;
        for (int l = 0; l < static_cast<int>(m_e.levels.size()) && m_e.levels[l] <= v; ++l)
            out += QStringLiteral("    ") + factAtom(f, l) +
                   (v < 100 ? QStringLiteral(" ; validity %1").arg(v) : QString()) +
                   QLatin1Char('\n');
    }
    out += QStringLiteral("  )\n  (:goal (and");
    QStringList goals;
    for (FactId f : m_problem.goals)
        goals << factAtom(f, m_goalLevel);
    goals.removeDuplicates();
    for (const QString &g : std::as_const(goals))
        out += QStringLiteral("\n    ") + g;
    out += QStringLiteral("))\n)\n");
    return out;
}

} // namespace

Export exportPddl(reason::World &world, const Problem &problem)
{
    Builder b(world, problem);
    Export e = b.run();
    return e;
}

QString planText(const Export &e, const reason::Plan &plan)
{
    QString out;
    for (const reason::PlanStep &step : plan.steps) {
        const QStringList names = e.actions.value(step.rule);
        int level = 0;
        for (int l = 0; l < static_cast<int>(e.levels.size()) && l < names.size(); ++l)
            if (e.levels[static_cast<std::size_t>(l)] <= step.validity && !names[l].isEmpty())
                level = l;
        QString line = QLatin1Char('(') + names.value(level);
        const QStringList params = e.parameters.value(step.rule);
        for (qsizetype i = 0; i < step.terms.size(); ++i)
            if (!params.value(i).isEmpty()) // a fixed constant is no PDDL parameter
                line += QLatin1Char(' ') + e.objects.value(step.terms[i]);
        out += line + QStringLiteral(")\n");
    }
    return out;
}

} // namespace sema::pddl
