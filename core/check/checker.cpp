#include "checker.h"

#include "checks.h"
#include "store/database.h"

#include <QElapsedTimer>
#include <QScopeGuard>
#include <QVarLengthArray>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace sema::check {

using namespace detail;
using detail::get;

Checker::Checker(Mirror mirror)
    : m_mirror(std::move(mirror))
{}

// Reading is the first half of the progress, checking the second.
Result<Checker> Checker::run(const Database &db, const Progress &progress)
{
    const Error cancelled{tr("the check was cancelled")};
    QElapsedTimer timer;
    timer.start();
    Result<Mirror> mirror = Mirror::read(db, progress ? [&](int percent) {
        return progress(percent / 2);
    } : std::function<bool(int)>());
    if (!mirror)
        return mirror.error().isEmpty() ? cancelled : Error{mirror.error()};
    const qint64 read = timer.elapsed();
    Checker c(std::move(mirror).value());
    if (!c.checkAll(progress))
        return cancelled;
    if (progress)
        progress(100);
    if (qEnvironmentVariableIsSet("SEMA_PROFILE"))
        qInfo("check: read %lld ms, checks %lld ms", read, timer.elapsed() - read);
    return c;
}

QList<Diagnostic> Checker::checkOne(const ElementRef &e) const
{
    QList<Diagnostic> out;
    Sink sink(e, out);
    switch (e.kind) {
    case Kind::Model:
        checkModel(m_mirror, sink);
        break;
    case Kind::Term:
        checkTerm(m_mirror, e.id, sink);
        break;
    case Kind::Predicate:
        checkPredicate(m_mirror, e.id, sink);
        break;
    case Kind::Prop:
        checkProp(m_mirror, e.id, sink);
        break;
    case Kind::Group:
        checkMembership(m_mirror, e.id, e.member, sink);
        break;
    case Kind::Rule:
        checkRule(m_mirror, e.id, sink);
        break;
    case Kind::Script:
        checkScript(m_mirror, e.id, sink);
        break;
    case Kind::Task:
        checkTask(m_mirror, e.id, sink);
        break;
    }
    std::sort(out.begin(), out.end());
    return out;
}

namespace {

template<class Hash> void addAll(QSet<ElementRef> &out, Kind kind, const Hash &hash)
{
    for (auto it = hash.cbegin(); it != hash.cend(); ++it)
        out.insert({kind, it.key()});
}

void addIds(QSet<ElementRef> &out, Kind kind, const auto &ids)
{
    for (Id id : ids)
        out.insert({kind, id});
}

QSet<ElementRef> everyOwner(const Mirror &m)
{
    QSet<ElementRef> all{{Kind::Model, 0}};
    addAll(all, Kind::Term, m.terms);
    addAll(all, Kind::Term, m.termTypes);
    addAll(all, Kind::Predicate, m.predicates);
    addAll(all, Kind::Prop, m.props);
    for (auto it = m.memberships.cbegin(); it != m.memberships.cend(); ++it)
        for (const MemberRow &r : *it)
            all.insert({Kind::Group, r.groupId, it.key()});
    addAll(all, Kind::Rule, m.rules);
    addAll(all, Kind::Script, m.scripts);
    addAll(all, Kind::Task, m.tasks);
    return all;
}

} // namespace

// Every element checked once. The checks only read the mirror, so once the
// ancestors are memoised (the one thing most checks would write) two threads
// take chunks of the elements; the memberships, whose check memoises state
// facts, stay on this thread, which joins the others when done with them.
bool Checker::checkAll(const Progress &progress)
{
    const Mirror &m = m_mirror;
    QElapsedTimer timer;
    timer.start();
    m.memoiseAncestors();
    std::vector<ElementRef> pool{{Kind::Model, 0}};
    pool.reserve(size_t(m.terms.size() + m.props.size() + m.predicates.size() + 64));
    auto add = [&pool](Kind kind, const auto &hash) {
        for (auto it = hash.cbegin(); it != hash.cend(); ++it)
            pool.push_back({kind, it.key()});
    };
    add(Kind::Term, m.terms);
    for (auto it = m.termTypes.cbegin(); it != m.termTypes.cend(); ++it)
        if (!m.terms.contains(it.key()))
            pool.push_back({Kind::Term, it.key()});
    add(Kind::Predicate, m.predicates);
    add(Kind::Prop, m.props);
    add(Kind::Rule, m.rules);
    add(Kind::Script, m.scripts);
    add(Kind::Task, m.tasks);

    using Found = QList<std::pair<ElementRef, QList<Diagnostic>>>;
    auto keep = [this](Found &found, const ElementRef &e) {
        if (QList<Diagnostic> d = checkOne(e); !d.isEmpty())
            found.append({e, std::move(d)});
    };
    std::atomic<size_t> nextChunk{0};
    std::atomic<bool> stop{false};
    auto checkPool = [&](Found &found, bool reports) {
        constexpr size_t Chunk = 4096;
        for (size_t from; !stop && (from = nextChunk.fetch_add(Chunk)) < pool.size();) {
            for (size_t i = from; i < std::min(from + Chunk, pool.size()); ++i)
                keep(found, pool[i]);
            if (reports && progress &&
                !progress(50 + int(50 * std::min(from, pool.size()) / pool.size())))
                stop = true;
        }
    };
    Found theirs, mine;
    std::thread other([&] { checkPool(theirs, false); });
    auto joinOther = qScopeGuard([&] { other.join(); });
    for (auto it = m.memberships.cbegin(); it != m.memberships.cend(); ++it) {
        QVarLengthArray<Id, 8> seen;
        for (const MemberRow &r : *it) {
            if (!seen.contains(r.groupId)) {
                seen.append(r.groupId);
                keep(mine, {Kind::Group, r.groupId, it.key()});
            }
        }
    }
    if (progress && !progress(50))
        stop = true;
    checkPool(mine, true);
    joinOther.dismiss();
    other.join();
    if (stop)
        return false;
    m_byOwner.clear();
    m_byOwner.reserve(theirs.size() + mine.size());
    for (Found *found : {&theirs, &mine})
        for (auto &[e, d] : *found)
            m_byOwner.insert(e, std::move(d));
    if (qEnvironmentVariableIsSet("SEMA_PROFILE"))
        qInfo("check: all checks %lld ms", timer.elapsed());
    return true;
}

// A change of the classification predicates, of the service rows, or of the
// root Терм changes what every check reads.
bool Checker::recheckEverything(const Touched &t)
{
    return t.everything || t.termNames.contains(QStringLiteral("Терм"));
}

// Every element whose diagnostics the touched rows can change (docs/checks.md
// says what each check reads; this is the same list read backwards).
QSet<ElementRef> Checker::affected(const Touched &t) const
{
    const Mirror &m = m_mirror;
    if (recheckEverything(t))
        return everyOwner(m);
    QSet<ElementRef> out;
    if (!t.terms.isEmpty())
        out.insert({Kind::Model, 0});

    // Terms.
    QSet<Id> retyped = t.below + t.termLiveness;
    addIds(out, Kind::Term, t.terms);
    addIds(out, Kind::Term, t.termTypes);
    addIds(out, Kind::Term, t.below);
    addIds(out, Kind::Term, t.volumeChanged);
    addIds(out, Kind::Term, t.volumePeers);
    for (Id term : t.termLiveness) // a look-alike that went away or came back
        addIds(out, Kind::Term, m.volumeBucket(term));
    for (const QString &name : t.termNames)
        addIds(out, Kind::Term, m.termsByName.value(name));

    // Predicates: names, and slots whose terms changed status.
    addIds(out, Kind::Predicate, t.predicates);
    for (const QString &name : t.predicateNames)
        addIds(out, Kind::Predicate, m.predicatesByName.value(name));
    // A slot term whose subclasses changed (maybe its first gained or its last
    // lost) changes only the predicate; one that appeared or went away, its props too (they are
    // typed only against live slot terms).
    QSet<Id> predicatesOfChangedSlots, predicatesOfLiveSlots;
    if (!t.typeStatusChanged.isEmpty() || !t.termLiveness.isEmpty())
        for (auto it = m.predicates.cbegin(); it != m.predicates.cend(); ++it)
            for (const SlotRow &s : it->slots) {
                if (t.typeStatusChanged.contains(s.termId))
                    predicatesOfChangedSlots.insert(it.key());
                if (t.termLiveness.contains(s.termId))
                    predicatesOfLiveSlots.insert(it.key());
            }
    addIds(out, Kind::Predicate, predicatesOfChangedSlots);
    addIds(out, Kind::Predicate, predicatesOfLiveSlots);

    // Props.
    addIds(out, Kind::Prop, t.props);
    addIds(out, Kind::Prop, t.propPeers);
    addIds(out, Kind::Prop, t.memberProps);
    addIds(out, Kind::Prop, t.namedProps);
    for (Id term : retyped)
        addIds(out, Kind::Prop, m.propsByTerm.value(term));
    for (Id p : t.predicates + predicatesOfLiveSlots)
        addIds(out, Kind::Prop, m.propsByPredicate.value(p));

    // Memberships: the touched ones, those of touched props, and the state facts
    // about the same objects (group.conflicting-states compares them).
    auto memberOwners = [&](Id prop) {
        for (const MemberRow &r : get(m.memberships, prop))
            out.insert({Kind::Group, r.groupId, prop});
    };
    for (const auto &[g, prop] : t.memberships)
        out.insert({Kind::Group, g, prop});
    for (Id prop : t.props)
        memberOwners(prop);
    // The state facts about one object are compared within one group: a changed
    // membership re-checks that group's facts about the object, a changed prop
    // those of every group.
    QHash<QPair<Id, Id>, QSet<Id>> states; // (predicate, object) -> groups, or {} for all
    for (const auto &key : t.states)
        states[key].clear();
    for (const auto &[g, prop] : t.memberships)
        if (const PropView *v = m.propView(prop); v && v->live && !v->terms.isEmpty()) {
            auto it = states.find({v->predicateId, stateObject(*v)});
            if (it == states.end())
                states.insert({v->predicateId, stateObject(*v)}, {g});
            else if (!it->isEmpty())
                it->insert(g);
        }
    for (auto it = states.cbegin(); it != states.cend(); ++it)
        for (Id prop : stateCandidates(m, it.key().first, it.key().second)) {
            if (m.propView(prop)->predicateId != it.key().first)
                continue;
            for (const MemberRow &r : get(m.memberships, prop))
                if (it->isEmpty() || it->contains(r.groupId))
                    out.insert({Kind::Group, r.groupId, prop});
        }
    if (!t.groups.isEmpty() || !t.predicates.isEmpty())
        for (auto it = m.memberships.cbegin(); it != m.memberships.cend(); ++it)
            for (const MemberRow &r : *it)
                if (const PropView *v = m.propView(it.key());
                    t.groups.contains(r.groupId) || (v && t.predicates.contains(v->predicateId))) {
                    out.insert({Kind::Group, r.groupId, it.key()});
                    out.insert({Kind::Prop, it.key()});
                }

    // Rules: few, so any change to what typing, names or groups depend on
    // re-checks all; a prop or membership change re-checks the rules that use
    // its predicate.
    if (!t.rules.isEmpty() || !t.predicates.isEmpty() || !retyped.isEmpty() ||
        !t.groups.isEmpty()) {
        addAll(out, Kind::Rule, m.rules);
    } else {
        QSet<Id> predicates = t.predicatesOfProps;
        for (Id prop : t.memberProps)
            if (const PropView *v = m.propView(prop))
                predicates.insert(v->predicateId);
        if (!predicates.isEmpty())
            for (auto it = m.rules.cbegin(); it != m.rules.cend(); ++it)
                for (const StatementRow &s : it->statements)
                    if (predicates.contains(s.predicateId)) {
                        out.insert({Kind::Rule, it.key()});
                        break;
                    }
    }

    // Scripts and tasks: few as well.
    if (!t.scripts.isEmpty() || !t.rules.isEmpty() || !retyped.isEmpty()) {
        addAll(out, Kind::Script, m.scripts);
    } else if (!t.props.isEmpty()) {
        for (auto it = m.scripts.cbegin(); it != m.scripts.cend(); ++it)
            for (const ConditionRow &c : it->conditions)
                if (t.props.contains(c.factId)) {
                    out.insert({Kind::Script, it.key()});
                    break;
                }
    }
    if (!t.tasks.isEmpty() || !t.groups.isEmpty() || !t.props.isEmpty() ||
        !t.predicates.isEmpty() || !t.termLiveness.isEmpty())
        addAll(out, Kind::Task, m.tasks);
    return out;
}

Checker::Delta Checker::recheck(const QSet<ElementRef> &owners)
{
    Delta delta;
    for (const ElementRef &e : owners) {
        QList<Diagnostic> now = checkOne(e);
        const QList<Diagnostic> before = m_byOwner.value(e);
        if (now == before)
            continue;
        std::set_difference(before.begin(), before.end(), now.begin(), now.end(),
                            std::back_inserter(delta.removed));
        std::set_difference(now.begin(), now.end(), before.begin(), before.end(),
                            std::back_inserter(delta.added));
        if (now.isEmpty())
            m_byOwner.remove(e);
        else
            m_byOwner.insert(e, std::move(now));
    }
    std::sort(delta.added.begin(), delta.added.end());
    std::sort(delta.removed.begin(), delta.removed.end());
    return delta;
}

Checker::Delta Checker::update(const ChangeSet &changes, bool forward)
{
    const Touched touched = m_mirror.apply(changes, forward);
    QSet<ElementRef> owners = affected(touched);
    // When everything is re-checked, also the owners whose element is gone altogether.
    if (recheckEverything(touched))
        for (auto it = m_byOwner.cbegin(); it != m_byOwner.cend(); ++it)
            owners.insert(it.key());
    return recheck(owners);
}

QList<Diagnostic> Checker::diagnostics() const
{
    QList<Diagnostic> all;
    for (const QList<Diagnostic> &list : m_byOwner)
        all += list;
    std::sort(all.begin(), all.end());
    return all;
}

int Checker::count(Severity severity) const
{
    int n = 0;
    for (const QList<Diagnostic> &list : m_byOwner)
        for (const Diagnostic &d : list)
            n += info(d.check).severity == severity;
    return n;
}

QList<Diagnostic> Checker::exportBlockers() const
{
    QList<Diagnostic> blockers;
    for (const Diagnostic &d : diagnostics()) {
        const CheckInfo &i = info(d.check);
        if (i.severity == Severity::Error && !i.repairedByExport)
            blockers.append(d);
    }
    return blockers;
}

} // namespace sema::check
