// Scripts and tasks.
#include "checks.h"

#include <algorithm>

namespace sema::check::detail {

namespace {

// The live sub-scripts a script calls.
QList<Id> subscripts(const Mirror &m, Id id)
{
    QList<Id> out;
    auto it = m.scripts.constFind(id);
    if (it == m.scripts.cend() || !it->present || !it->live)
        return out;
    for (const ActionRow &a : it->actions)
        if (a.live && a.isScript && !out.contains(a.id))
            out << a.id;
    std::sort(out.begin(), out.end()); // the same cycle path whatever the rows' order
    return out;
}

// A path of sub-script calls from id back to itself, or empty.
QList<Id> callCycle(const Mirror &m, Id id)
{
    QHash<Id, Id> cameFrom;
    QList<Id> queue{id};
    for (qsizetype i = 0; i < queue.size(); ++i) {
        for (Id next : subscripts(m, queue[i])) {
            if (next == id) {
                QList<Id> path{id};
                for (Id x = queue[i]; x != id; x = cameFrom.value(x))
                    path.insert(1, x);
                path << id;
                return path;
            }
            if (!cameFrom.contains(next)) {
                cameFrom.insert(next, queue[i]);
                queue << next;
            }
        }
    }
    return {};
}

void checkRuleStep(const Mirror &m, const ScriptRec &s, const ActionRow &a, Sink &out)
{
    const Field where{Part::Step, a.stepNo};
    auto rule = m.rules.constFind(a.id);
    if (rule == m.rules.cend() || !rule->present || !rule->live) {
        out.add(CheckId::ScriptStepMissing, where, {number(a.stepNo), ref(Arg::Rule, a.id)});
        return;
    }
    if (rule->typeId != int(RuleType::Action)) {
        out.add(CheckId::ScriptStepNotAction, where, {number(a.stepNo), ref(Arg::Rule, a.id)});
        return;
    }
    QList<const ActionTermRow *> terms;
    for (const ActionTermRow &t : s.actionTerms)
        if (t.live && t.stepNo == a.stepNo)
            terms << &t;
    std::sort(terms.begin(), terms.end(), [](auto *x, auto *y) { return x->termNo < y->termNo; });
    const QList<const VarRow *> params = liveInOrder(rule->vars, &VarRow::no);
    if (terms.size() != params.size())
        out.add(
            CheckId::ScriptStepTermCount, where,
            {number(a.stepNo), ref(Arg::Rule, a.id), number(terms.size()), number(params.size())});
    for (qsizetype i = 0; i < terms.size(); ++i) {
        const Id t = terms[i]->termId;
        if (!m.isLiveTerm(t)) {
            out.add(CheckId::ScriptMissingTerm, where, {number(a.stepNo), ref(Arg::Term, t)});
            continue;
        }
        if (i >= params.size() || !m.isLiveTerm(params[i]->termId))
            continue;
        const VarRow &p = *params[i];
        const bool fixed = p.name.isEmpty();
        if (fixed ? t != p.termId : !m.fits(t, p.termId))
            out.add(fixed ? CheckId::ScriptStepFixedParam : CheckId::ScriptStepTermType, where,
                    {number(a.stepNo), number(i + 1), ref(Arg::Term, t), ref(Arg::Term, p.termId)});
    }
}

} // namespace

void checkScript(const Mirror &m, Id id, Sink &out)
{
    auto found = m.scripts.constFind(id);
    if (found == m.scripts.cend() || !found->present || !found->live)
        return;
    const ScriptRec &s = *found;
    checkNameAndDesc(
        s.name, s.desc, m.scriptsByName.value(s.name), id,
        {CheckId::ScriptEmptyName, CheckId::ScriptDuplicateName, CheckId::ScriptDescTooLong}, out);
    const QList<const ActionRow *> steps = liveInOrder(s.actions, &ActionRow::stepNo);
    QList<qint64> numbers;
    for (const ActionRow *a : steps)
        numbers << a->stepNo;
    if (s.stepCount != steps.size())
        out.add(CheckId::ScriptStepCount, {Part::Count},
                {number(s.stepCount), number(steps.size())});
    QList<Id> bad = badNumbering(numbers);
    for (const ConditionRow &c : s.conditions)
        if (c.live && (c.stepNo < 0 || c.stepNo > steps.size()) && !bad.contains(c.stepNo))
            bad << c.stepNo;
    std::sort(bad.begin(), bad.end());
    if (!bad.isEmpty())
        out.add(CheckId::ScriptStepNumbering, {Part::Step, bad.first()},
                {list(Arg::Ids, bad), number(steps.size())});
    for (const ActionRow *a : steps) {
        if (!a->isScript)
            checkRuleStep(m, s, *a, out);
        else if (auto sub = m.scripts.constFind(a->id);
                 sub == m.scripts.cend() || !sub->present || !sub->live)
            out.add(CheckId::ScriptStepMissing, {Part::Step, a->stepNo},
                    {number(a->stepNo), ref(Arg::Script, a->id)});
    }
    if (const QList<Id> cycle = callCycle(m, id); !cycle.isEmpty())
        out.add(CheckId::ScriptSubscriptCycle, {Part::Whole}, {list(Arg::Scripts, cycle)});
    bool controlReported = false;
    for (const ConditionRow &c : s.conditions) {
        if (!c.live)
            continue;
        if (!m.isLiveProp(c.factId))
            out.add(CheckId::ScriptConditionMissingProp, {Part::Condition, c.stepNo, c.factId},
                    {number(c.stepNo), number(c.factId)});
        if (steps.isEmpty() && c.stepNo == 0 && c.control && !controlReported) {
            controlReported = true;
            out.add(CheckId::ScriptControlInEmpty, {Part::Condition, 0, c.factId},
                    {ref(Arg::Prop, c.factId)});
        }
    }
}

void checkTask(const Mirror &m, Id id, Sink &out)
{
    auto found = m.tasks.constFind(id);
    if (found == m.tasks.cend() || !found->present || !found->live)
        return;
    for (const TaskGroupRow &g : found->groups)
        if (g.live && !m.isLiveGroup(g.groupId))
            out.add(CheckId::TaskContextMissingGroup, {Part::Context, g.pos}, {number(g.groupId)});
    for (const TaskGoalRow &g : found->goals) {
        if (!g.live)
            continue;
        const Field where{Part::Goal, g.goalNo};
        if (!m.isLiveProp(g.factId)) {
            out.add(CheckId::TaskGoalMissing, where, {number(g.goalNo), number(g.factId)});
            continue;
        }
        const PropView &v = *m.propView(g.factId);
        if (!m.isLivePredicate(v.predicateId)) {
            out.add(CheckId::TaskGoalMissingPredicate, where,
                    {number(g.goalNo), ref(Arg::Predicate, v.predicateId)});
        } else if (const qsizetype slots = get(m.predicates, v.predicateId).slotList.size();
                   slots != v.terms.size()) {
            out.add(CheckId::TaskGoalArity, where,
                    {number(g.goalNo), ref(Arg::Prop, g.factId), number(v.terms.size()),
                     number(slots)});
        }
        for (Id t : v.terms)
            if (!m.isLiveTerm(t))
                out.add(CheckId::TaskGoalMissingTerm, where, {number(g.goalNo), ref(Arg::Term, t)});
    }
}

} // namespace sema::check::detail
