// Predicates, props and groups.
#include "checks.h"

#include <algorithm>

namespace sema::check::detail {

void checkPredicate(const Mirror &m, Id id, Sink &out)
{
    if (!m.isLivePredicate(id))
        return;
    const PredicateRec &p = get(m.predicates, id);
    checkNameAndDesc(p.name, p.desc, m.predicatesByName.value(p.name), id,
                     {CheckId::PredicateEmptyName, CheckId::PredicateDuplicateName,
                      CheckId::PredicateDescTooLong},
                     out);
    if (p.name != p.name.toUpper())
        out.add(CheckId::PredicateNameCase, {Part::Name}, {text(p.name.toUpper())});
    if (!m.predicateTypes.contains(p.typeId))
        out.add(CheckId::PredicateUnknownType, {Part::Type}, {number(p.typeId)});
    QList<qint64> numbers;
    for (const SlotRow &s : p.slots)
        if (s.live)
            numbers << s.no;
    if (p.termCount != numbers.size())
        out.add(CheckId::PredicateTermCount, {Part::Count},
                {number(p.termCount), number(numbers.size())});
    const QList<Id> bad = badNumbering(numbers);
    if (!bad.isEmpty())
        out.add(CheckId::PredicateSlotNumbering, {Part::Slot, bad.first()},
                {list(Arg::Ids, sorted(numbers)), number(numbers.size())});
    if (p.typeId == int(PredicateType::Classification) && numbers.size() != 2)
        out.add(CheckId::PredicateClassificationArity, {Part::Count}, {number(numbers.size())});
    // Slots are known by position only when they are numbered 1..N.
    const QList<Id> slots = bad.isEmpty() ? p.slotList : QList<Id>();
    for (qsizetype i = 0; i < slots.size(); ++i) {
        if (!m.isLiveTerm(slots[i]))
            out.add(CheckId::PredicateMissingTerm, {Part::Slot, i + 1},
                    {number(i + 1), ref(Arg::Term, slots[i])});
        else if (!m.isTypeTerm(slots[i]))
            out.add(CheckId::PredicateConstantSlot, {Part::Slot, i + 1},
                    {number(i + 1), ref(Arg::Term, slots[i])});
    }
}

void checkProp(const Mirror &m, Id id, Sink &out)
{
    const PropRec &rec = get(m.props, id);
    const PropView &v = rec.view;
    if (!v.live)
        return;
    // Usually the rows are numbered 1..N in order, with one predicate: say so cheaply.
    bool numbered = true, onePredicate = true;
    qint64 expected = 1;
    for (const PropRow &r : rec.rows)
        if (r.live) {
            numbered = numbered && r.no == expected++;
            onePredicate = onePredicate && r.predicateId == v.predicateId;
        }
    if (!onePredicate) {
        QList<Id> predicates;
        for (const PropRow &r : rec.rows)
            if (r.live && !predicates.contains(r.predicateId))
                predicates << r.predicateId;
        std::sort(predicates.begin(), predicates.end());
        out.add(CheckId::PropMixedPredicates, {Part::Whole}, {list(Arg::Ids, predicates)});
    }
    if (!numbered) {
        QList<qint64> numbers;
        for (const PropRow &r : rec.rows)
            if (r.live)
                numbers << r.no;
        numbered = badNumbering(numbers).isEmpty(); // in order or not, 1..N is fine
        if (!numbered)
            out.add(CheckId::PropSlotNumbering, {Part::Slot, badNumbering(numbers).first()},
                    {list(Arg::Ids, sorted(numbers)), number(numbers.size())});
    }
    for (qsizetype i = 0; i < v.terms.size(); ++i)
        if (!m.isLiveTerm(v.terms[i]))
            out.add(CheckId::PropMissingTerm, {Part::Slot, i + 1},
                    {number(i + 1), ref(Arg::Term, v.terms[i])});
    if (!m.isLivePredicate(v.predicateId)) {
        out.add(CheckId::PropMissingPredicate, {Part::Whole}, {ref(Arg::Predicate, v.predicateId)});
    } else if (numbered) { // slots are known by position only when numbered 1..N
        const QList<Id> slots = get(m.predicates, v.predicateId).slotList;
        if (v.terms.size() != slots.size())
            out.add(CheckId::PropArity, {Part::Whole},
                    {number(v.terms.size()), ref(Arg::Predicate, v.predicateId),
                     number(slots.size())});
        for (qsizetype i = 0; i < std::min(v.terms.size(), slots.size()); ++i)
            if (m.isLiveTerm(v.terms[i]) && m.isLiveTerm(slots[i]) && !m.fits(v.terms[i], slots[i]))
                out.add(CheckId::PropSlotType, {Part::Slot, i + 1},
                        {number(i + 1), ref(Arg::Term, v.terms[i]), ref(Arg::Term, slots[i])});
    }
    QList<Id> same = m.propsByKey.value(PropKey{v.predicateId, v.terms});
    if (same.size() > 1) {
        same.removeAll(id);
        std::sort(same.begin(), same.end());
        out.add(CheckId::PropDuplicate, {Part::Whole}, {list(Arg::Ids, same)});
    }
    const auto memberships = m.membershipsOfProp.value(id);
    const bool grouped = std::any_of(memberships.begin(), memberships.end(),
                                     [&](const auto &g) { return m.isLiveGroup(g.first); });
    // Typing reads classification props whatever the groups, so they are never "false".
    const bool classification = m.classificationPredicates.contains(v.predicateId);
    if (!grouped && !classification && m.namedBy.value(id) == 0)
        out.add(CheckId::PropNoGroup);
}

void checkGroup(const Mirror &m, Id id, Sink &out)
{
    if (!m.isLiveGroup(id))
        return;
    const GroupRec &g = get(m.groups, id);
    QHash<Id, int> count;
    // State facts by (predicate, object): the first prop seen of each.
    QHash<QPair<Id, Id>, QList<Id>> states;
    QList<Id> order;
    for (const MemberRow &r : g.members) {
        if (!r.live)
            continue;
        if (count[r.propId]++ == 0)
            order << r.propId;
        if (r.validity < 0 || r.validity > 100)
            out.add(CheckId::GroupValidityRange, {Part::Member, r.propId},
                    {ref(Arg::Prop, r.propId), number(r.validity)});
        auto p = m.props.constFind(r.propId);
        if (p == m.props.cend() || p->rows.isEmpty()) {
            if (count[r.propId] == 1)
                out.add(CheckId::GroupMissingProp, {Part::Member, r.propId}, {number(r.propId)});
            continue;
        }
        const PropView &v = p->view;
        if (r.validity != 100 || !v.live || v.terms.size() < 2 || !m.isLivePredicate(v.predicateId) ||
            get(m.predicates, v.predicateId).typeId != int(PredicateType::State))
            continue;
        QList<Id> &same = states[{v.predicateId, v.terms[0]}];
        if (!same.contains(r.propId))
            same << r.propId;
    }
    for (Id prop : order)
        if (count[prop] > 1)
            out.add(CheckId::GroupDuplicateMember, {Part::Member, prop},
                    {ref(Arg::Prop, prop), number(count[prop])});
    for (auto it = states.cbegin(); it != states.cend(); ++it) {
        QList<Id> props = *it;
        std::sort(props.begin(), props.end());
        const PropView *first = m.propView(props.first());
        for (qsizetype i = 1; i < props.size(); ++i)
            if (m.propView(props[i])->terms != first->terms)
                out.add(CheckId::GroupConflictingStates, {Part::Member, props[i]},
                        {ref(Arg::Prop, props.first()), ref(Arg::Prop, props[i]),
                         ref(Arg::Term, it.key().second)});
    }
}

} // namespace sema::check::detail
