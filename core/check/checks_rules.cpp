#include "checks.h"

#include <algorithm>
#include <map>

namespace sema::check::detail {

namespace {

using Stmt = RuleStatement;

// Can the statement's slot i hold the term t, as far as the rule's own typing says?
bool argAccepts(const Mirror &m, const StatementRow &arg, const QHash<QString, Id> &types, Id t)
{
    if (!arg.isVar)
        return arg.termId == t;
    auto type = types.constFind(arg.varName);
    return type == types.cend() || m.fits(t, *type);
}

// Some prop in some live group, with a validity at the threshold or above, fits
// the statement; or some other rule's Effect+ could make one.
bool satisfiable(
    const Mirror &m, Id ruleId, const Stmt &st, const QHash<QString, Id> &types, qint64 threshold)
{
    for (Id propId : m.propsByPredicate.value(st.predicateId)) {
        const PropView &v = get(m.props, propId).view;
        if (v.terms.size() != st.args.size())
            continue;
        bool fits = true;
        // The same variable twice in the statement takes the same term.
        for (qsizetype i = 0; fits && i < v.terms.size(); ++i) {
            const StatementRow &a = st.args[i];
            fits = argAccepts(m, a, types, v.terms[i]);
            for (qsizetype j = 0; fits && a.isVar && j < i; ++j)
                fits = !st.args[j].isVar || st.args[j].varName != a.varName ||
                       v.terms[j] == v.terms[i];
        }
        if (!fits)
            continue;
        for (const MemberRow &r : get(m.memberships, propId))
            if (r.live && r.validity >= threshold && m.isLiveGroup(r.groupId))
                return true;
    }
    for (auto it = m.rules.cbegin(); it != m.rules.cend(); ++it) {
        if (it.key() == ruleId || !it->present || !it->live)
            continue;
        const QHash<QString, Id> &otherTypes = it->types;
        for (const Stmt &effect : it->grouped) {
            if (effect.section != int(Section::EffectAdd) || effect.predicateId != st.predicateId ||
                effect.args.size() != st.args.size())
                continue;
            bool meets = true;
            for (qsizetype i = 0; meets && i < st.args.size(); ++i) {
                const StatementRow &a = st.args[i], &b = effect.args[i];
                if (!a.isVar && !b.isVar)
                    meets = a.termId == b.termId;
                else if (!b.isVar)
                    meets = argAccepts(m, a, types, b.termId);
                else if (!a.isVar)
                    meets = argAccepts(m, b, otherTypes, a.termId);
                else if (types.contains(a.varName) && otherTypes.contains(b.varName))
                    meets = typesMeet(m, types[a.varName], otherTypes[b.varName]);
            }
            if (meets)
                return true;
        }
    }
    return false;
}

} // namespace

void checkRule(const Mirror &m, Id id, Sink &out)
{
    auto found = m.rules.constFind(id);
    if (found == m.rules.cend() || !found->present || !found->live)
        return;
    const RuleRec &r = *found;
    checkNameAndDesc(r.name, r.desc, m.rulesByName.value(r.name), id,
                     {CheckId::RuleEmptyName, CheckId::RuleDuplicateName, CheckId::RuleDescTooLong},
                     out);
    if (!m.ruleTypes.contains(r.typeId))
        out.add(CheckId::RuleUnknownType, {Part::Type}, {number(r.typeId)});

    const QList<const VarRow *> vars = liveInOrder(r.vars, &VarRow::no);
    QList<qint64> numbers;
    for (const VarRow *v : vars)
        numbers << v->no;
    if (r.paramCount != vars.size())
        out.add(CheckId::RuleParamCount, {Part::Count},
                {number(r.paramCount), number(vars.size())});
    if (const QList<Id> bad = badNumbering(numbers); !bad.isEmpty())
        out.add(CheckId::RuleParamNumbering, {Part::Param, bad.first()},
                {list(Arg::Ids, sorted(numbers)), number(vars.size())});
    QHash<QString, QList<Id>> byName;
    QList<QString> names;
    for (const VarRow *v : vars) {
        if (!v->name.isEmpty() && !v->name.startsWith(QLatin1Char('?')))
            out.add(CheckId::RuleVarName, {Part::Param, v->no}, {number(v->no), text(v->name)});
        if (!v->name.isEmpty()) {
            if (!byName.contains(v->name))
                names << v->name;
            byName[v->name] << v->no;
        }
        if (!m.isLiveTerm(v->termId))
            out.add(CheckId::RuleMissingTerm, {Part::Param, v->no}, {ref(Arg::Term, v->termId)});
    }
    for (const QString &name : names)
        if (byName[name].size() > 1)
            out.add(CheckId::RuleDuplicateVar, {Part::Param, byName[name].first()},
                    {text(name), list(Arg::Ids, byName[name])});
    const QHash<QString, Id> &types = r.types;

    QSet<QString> used;
    const QList<Stmt> &statements = r.grouped;
    for (const Stmt &st : statements) {
        const Field where{Part::Statement, st.section, st.no};
        QList<qint64> argNumbers;
        for (const StatementRow &arg : st.args)
            argNumbers << arg.termNo;
        QSet<QString> reported;
        for (const StatementRow &arg : st.args) {
            if (!arg.isVar) {
                if (!m.isLiveTerm(arg.termId))
                    out.add(CheckId::RuleMissingTerm, where, {ref(Arg::Term, arg.termId)});
                continue;
            }
            used.insert(arg.varName);
            if (!types.contains(arg.varName) && !reported.contains(arg.varName)) {
                reported.insert(arg.varName);
                out.add(st.section == int(Section::Precondition) ? CheckId::RuleUndeclaredVar
                                                                 : CheckId::RuleEffectVarNotParam,
                        where, {text(arg.varName.isEmpty() ? QStringLiteral("?") : arg.varName)});
            } else if (types.contains(arg.varName) && arg.termId != types[arg.varName]) {
                out.add(CheckId::RuleVarTypeMismatch, where,
                        {text(arg.varName), ref(Arg::Term, arg.termId),
                         ref(Arg::Term, types[arg.varName])});
            }
        }
        if (!m.isLivePredicate(st.predicateId)) {
            out.add(CheckId::RuleMissingPredicate, where, {ref(Arg::Predicate, st.predicateId)});
            continue;
        }
        const QList<Id> slots = get(m.predicates, st.predicateId).slotList;
        if (st.args.size() != slots.size() || !badNumbering(argNumbers).isEmpty()) {
            out.add(CheckId::RuleStatementArity, where,
                    {ref(Arg::Predicate, st.predicateId), number(st.args.size()),
                     list(Arg::Ids, argNumbers), number(slots.size())});
            continue;
        }
        for (qsizetype i = 0; i < slots.size(); ++i) {
            const StatementRow &a = st.args[i];
            if (!m.isLiveTerm(slots[i]))
                continue;
            if (!a.isVar) {
                if (m.isLiveTerm(a.termId) && !m.fits(a.termId, slots[i]))
                    out.add(CheckId::RuleConstantSlotType, where,
                            {ref(Arg::Term, a.termId), number(i + 1),
                             ref(Arg::Predicate, st.predicateId), ref(Arg::Term, slots[i])});
                continue;
            }
            auto type = types.constFind(a.varName);
            // A statement that types the variable otherwise is already one error.
            if (type == types.cend() || !m.isLiveTerm(*type) || m.fits(*type, slots[i]) ||
                a.termId != *type)
                continue;
            const QList<Arg> args{text(a.varName), ref(Arg::Term, *type), number(i + 1),
                                  ref(Arg::Predicate, st.predicateId), ref(Arg::Term, slots[i])};
            out.add(typesMeet(m, *type, slots[i]) ? CheckId::RuleVarSlotPartial
                                                  : CheckId::RuleVarSlotType,
                    where, args);
        }
    }
    for (const VarRow *v : vars)
        if (!v->name.isEmpty() && !used.contains(v->name))
            out.add(CheckId::RuleUnusedParam, {Part::Param, v->no}, {text(v->name)});

    if (r.threshold && (*r.threshold < 0 || *r.threshold > 100))
        out.add(CheckId::RuleThresholdRange, {Part::Threshold}, {number(*r.threshold)});
    if (r.probability && (*r.probability < 0 || *r.probability > 100))
        out.add(CheckId::RuleProbabilityRange, {Part::Probability}, {number(*r.probability)});
    if (r.typeId == int(RuleType::Event) && !r.probability)
        out.add(CheckId::RuleEventWithoutProbability, {Part::Probability});
    if (r.typeId != int(RuleType::Event) && r.probability)
        out.add(CheckId::RuleProbabilityNotEvent, {Part::Probability}, {number(*r.probability)});

    // A reflex (an Action with no effects) reacts to sensor facts, which come
    // from the world, not from groups: it is not expected to be applicable from them.
    const bool reflex = std::none_of(statements.begin(), statements.end(), [](const Stmt &st) {
        return st.section != int(Section::Precondition);
    });
    if (r.typeId == int(RuleType::Action) && !reflex) {
        const qint64 threshold = r.threshold.value_or(DefaultThreshold);
        for (const Stmt &st : statements) {
            if (st.section != int(Section::Precondition) || !m.isLivePredicate(st.predicateId) ||
                st.args.size() != get(m.predicates, st.predicateId).slotList.size())
                continue;
            if (!satisfiable(m, id, st, types, threshold))
                out.add(CheckId::RuleNeverApplicable, {Part::Statement, st.section, st.no},
                        {number(st.no), ref(Arg::Predicate, st.predicateId), number(threshold)});
        }
    }
}

} // namespace sema::check::detail
