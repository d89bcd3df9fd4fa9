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
    const bool classification = m.classificationPredicates.contains(v.predicateId);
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
        const QList<Id> bad = badNumbering(numbers); // in order or not, 1..N is fine
        numbered = bad.isEmpty();
        if (!numbered)
            out.add(CheckId::PropSlotNumbering, {Part::Slot, bad.first()},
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
            out.add(
                CheckId::PropArity, {Part::Whole},
                {number(v.terms.size()), ref(Arg::Predicate, v.predicateId), number(slots.size())});
        // Classification props make the types, so they are not typed by them: a
        // missing "это Терм" is term.outside-hierarchy, once, not an error per edge.
        for (qsizetype i = 0; i < std::min(v.terms.size(), slots.size()) && !classification; ++i)
            if (m.isLiveTerm(v.terms[i]) && m.isLiveTerm(slots[i]) && !m.fits(v.terms[i], slots[i]))
                out.add(CheckId::PropSlotType, {Part::Slot, i + 1},
                        {number(i + 1), ref(Arg::Term, v.terms[i]), ref(Arg::Term, slots[i])});
    }
    const auto &key = get(m.propsByKey, PropKey{v.predicateId, v.terms});
    if (key.size() > 1) {
        QList<Id> same(key.begin(), key.end());
        same.removeAll(id);
        std::sort(same.begin(), same.end());
        out.add(CheckId::PropDuplicate, {Part::Whole}, {list(Arg::Ids, same)});
    }
    const MemberRows &rows = get(m.memberships, id);
    const bool grouped = std::any_of(rows.begin(), rows.end(), [&](const MemberRow &r) {
        return r.live && m.isLiveGroup(r.groupId);
    });
    // Typing reads classification props whatever the groups, so they are never "false".
    if (!grouped && !classification && m.namedBy.value(id) == 0)
        out.add(CheckId::PropNoGroup);
}

// One prop's membership of one group: the group's diagnostics are kept per
// member, so editing one validity of a large group re-checks that member only.
void checkMembership(const Mirror &m, Id groupId, Id propId, Sink &out)
{
    if (!m.isLiveGroup(groupId))
        return;
    int count = 0;
    bool fact = false;
    for (const MemberRow &r : get(m.memberships, propId)) {
        if (!r.live || r.groupId != groupId)
            continue;
        ++count;
        fact = fact || r.validity == 100;
        if (r.validity < 0 || r.validity > 100)
            out.add(CheckId::GroupValidityRange, {Part::Member, propId},
                    {ref(Arg::Prop, propId), number(r.validity)});
    }
    if (count == 0)
        return;
    if (count > 1)
        out.add(CheckId::GroupDuplicateMember, {Part::Member, propId},
                {ref(Arg::Prop, propId), number(count)});
    const PropRec &rec = get(m.props, propId);
    if (rec.rows.isEmpty()) {
        out.add(CheckId::GroupMissingProp, {Part::Member, propId}, {number(propId)});
        return;
    }
    // Two states of one object as facts: reported on each but the lowest-numbered prop.
    const PropView &v = rec.view;
    if (!fact || !v.live || v.terms.isEmpty() || !m.isLivePredicate(v.predicateId) ||
        get(m.predicates, v.predicateId).typeId != int(PredicateType::State))
        return;
    const Id object = stateObject(v);
    const std::optional<Id> first = stateFact(m, groupId, v.predicateId, object);
    if (first && *first != propId && m.propView(*first)->terms != v.terms)
        out.add(CheckId::GroupConflictingStates, {Part::Member, propId},
                {ref(Arg::Prop, *first), ref(Arg::Prop, propId),
                 object ? ref(Arg::Term, object) : ref(Arg::Robot, 0)});
}

std::optional<Id> stateFact(const Mirror &m, Id groupId, Id predicateId, Id object)
{
    const Mirror::StateKey key{groupId, predicateId, object};
    if (auto known = m.stateFacts.constFind(key); known != m.stateFacts.cend())
        return *known;
    std::optional<Id> first;
    for (Id prop : stateCandidates(m, predicateId, object)) {
        const PropView &v = *m.propView(prop);
        if (v.predicateId != predicateId || v.terms.isEmpty() || stateObject(v) != object ||
            (first && *first < prop))
            continue;
        for (const MemberRow &r : get(m.memberships, prop))
            if (r.live && r.groupId == groupId && r.validity == 100) {
                first = prop;
                break;
            }
    }
    m.stateFacts.insert(key, first);
    return first;
}

} // namespace sema::check::detail
