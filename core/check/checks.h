#pragma once

// The checks of one element each: pure functions of the mirror, so a full
// check and an incremental one give the same diagnostics by construction.
#include "diagnostic.h"
#include "mirror.h"

namespace sema::check::detail {

// A record by ID without a copy; an empty one when there is none.
template<class Key, class T> const T &get(const QHash<Key, T> &hash, const Key &id)
{
    static const T none{};
    auto it = hash.constFind(id);
    return it == hash.cend() ? none : *it;
}

class Sink
{
public:
    Sink(ElementRef owner, QList<Diagnostic> &out)
        : m_owner(owner)
        , m_out(out)
    {}
    void add(CheckId check, Field field = {}, QList<Arg> args = {})
    {
        m_out.append({check, m_owner, field, std::move(args)});
    }

private:
    ElementRef m_owner;
    QList<Diagnostic> &m_out;
};

void checkModel(const Mirror &m, Sink &out);
void checkTerm(const Mirror &m, Id id, Sink &out);
void checkPredicate(const Mirror &m, Id id, Sink &out);
void checkProp(const Mirror &m, Id id, Sink &out);
void checkMembership(const Mirror &m, Id groupId, Id propId, Sink &out);
// The object a State prop is about: its slot 1; for a one-slot State predicate
// (РБ-НАХОДИТСЯ-В-СОСТОЯНИИ_(Заряд-низкий)) the robot itself, 0, and slot 1 is the state.
inline Id stateObject(const PropView &v)
{
    return v.terms.size() >= 2 ? v.terms[0] : 0;
}
// The props that may be states of the object: those about it, or for the robot
// every prop of the predicate.
inline const QList<Id> &stateCandidates(const Mirror &m, Id predicateId, Id object)
{
    return object ? get(m.propsByTerm, object) : get(m.propsByPredicate, predicateId);
}
// The lowest-numbered prop of the predicate about the object that the group holds as a fact.
std::optional<Id> stateFact(const Mirror &m, Id groupId, Id predicateId, Id object);
void checkRule(const Mirror &m, Id id, Sink &out);
void checkScript(const Mirror &m, Id id, Sink &out);
void checkTask(const Mirror &m, Id id, Sink &out);

// The checks every named element shares: an empty or repeated name, a long Desc.
struct NameChecks
{
    CheckId empty, duplicate, descTooLong;
};
void checkNameAndDesc(const QString &name,
                      const QString &desc,
                      const QList<Id> &sameName,
                      Id self,
                      const NameChecks &checks,
                      Sink &out);

// Numbers that break a 1..count numbering (out of range, or a repeat), sorted.
QList<Id> badNumbering(QList<qint64> numbers);
QList<Id> sorted(QList<qint64> numbers);

// Some term fits both types.
bool typesMeet(const Mirror &m, Id a, Id b);

} // namespace sema::check::detail
