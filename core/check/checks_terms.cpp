#include "checks.h"
#include "model/validation.h"

#include <algorithm>

namespace sema::check::detail {

void checkNameAndDesc(const QString &name,
                      const QString &desc,
                      const QList<Id> &sameName,
                      Id self,
                      const NameChecks &checks,
                      Sink &out)
{
    if (name.isEmpty()) {
        out.add(checks.empty, {Part::Name});
    } else if (sameName.size() > 1) {
        QList<Id> others = sameName;
        others.removeAll(self);
        std::sort(others.begin(), others.end());
        out.add(checks.duplicate, {Part::Name}, {text(name), list(Arg::Ids, others)});
    }
    if (desc.size() > validation::MaxDescLength)
        out.add(checks.descTooLong, {Part::Desc}, {number(desc.size())});
}

QList<Id> sorted(QList<qint64> numbers)
{
    std::sort(numbers.begin(), numbers.end());
    return numbers;
}

QList<Id> badNumbering(QList<qint64> numbers)
{
    std::sort(numbers.begin(), numbers.end());
    QList<Id> bad;
    for (qsizetype i = 0; i < numbers.size(); ++i) {
        const bool repeated = i > 0 && numbers[i] == numbers[i - 1];
        if (numbers[i] < 1 || numbers[i] > numbers.size() || repeated)
            bad << numbers[i];
    }
    return bad;
}

bool typesMeet(const Mirror &m, Id a, Id b)
{
    if (m.fits(a, b) || m.fits(b, a))
        return true;
    for (Id x : m.below({b}))
        if (m.fits(x, a))
            return true;
    return false;
}

namespace {

// A path around the cycle through id, by classification edges (each это the next).
QList<Id> cycleThrough(const Mirror &m, Id id)
{
    QHash<Id, Id> cameFrom;
    QList<Id> queue{id};
    for (qsizetype i = 0; i < queue.size(); ++i) {
        const Id t = queue[i];
        QList<Id> parents = m.parents.value(t);
        std::sort(parents.begin(), parents.end()); // the same path whatever the edges' order
        for (Id p : parents) {
            if (p == id) {
                QList<Id> path{id};
                for (Id x = t; x != id; x = cameFrom.value(x))
                    path.insert(1, x);
                path << id;
                return path;
            }
            if (!cameFrom.contains(p)) {
                cameFrom.insert(p, t);
                queue << p;
            }
        }
    }
    return {};
}

bool hasBadSpace(const QString &name)
{
    return std::any_of(name.begin(), name.end(),
                       [](QChar c) { return c.isSpace() || c.category() == QChar::Other_Control; });
}

} // namespace

void checkModel(const Mirror &m, Sink &out)
{
    if (!m.rootTerm())
        out.add(CheckId::ModelNoRoot);
    for (const DuplicateKey &d : m.duplicateKeys)
        out.add(CheckId::ModelDuplicateKey, {Part::Key}, {text(d.table), text(d.key)});
}

void checkTerm(const Mirror &m, Id id, Sink &out)
{
    const QList<Id> &ancestors = m.ancestors(id);
    const bool onCycle = std::binary_search(ancestors.begin(), ancestors.end(), id);
    if (m.isLiveTerm(id)) {
        const TermRec &t = get(m.terms, id);
        checkNameAndDesc(
            t.name, t.desc, m.termsByName.value(t.name), id,
            {CheckId::TermEmptyName, CheckId::TermDuplicateName, CheckId::TermDescTooLong}, out);
        if (hasBadSpace(t.name)) {
            QString suggested = t.name.simplified();
            suggested.replace(QLatin1Char(' '), QLatin1Char('-'));
            out.add(CheckId::TermNaming, {Part::Name}, {text(suggested)});
        }
        if (onCycle)
            out.add(CheckId::TermCycle, {Part::Whole}, {list(Arg::Path, cycleThrough(m, id))});
        const std::optional<Id> root = m.rootTerm();
        // Reported on the top of each subtree cut off from the root: the terms
        // below it are cut off by the same missing edge.
        if (root && id != *root && m.parents.value(id).isEmpty())
            out.add(CheckId::TermOutsideHierarchy, {Part::Whole},
                    {ref(Arg::Term, *root), text(t.name)});
        qsizetype total = 0;
        const QList<Id> same = m.sameVolume(id, 10, &total); // the message names a few
        if (!same.isEmpty())
            out.add(CheckId::TermSameVolume, {Part::Whole}, {list(Arg::Terms, same, total)});
    }
    // TermTypes: exactly the ancestors by classification, never the term itself.
    QList<Id> stored = m.termTypes.value(id);
    std::sort(stored.begin(), stored.end());
    stored.erase(std::unique(stored.begin(), stored.end()), stored.end());
    QList<Id> expected = ancestors;
    expected.removeAll(id);
    if (stored != expected) {
        QList<Id> missing, extra;
        std::set_difference(expected.begin(), expected.end(), stored.begin(), stored.end(),
                            std::back_inserter(missing));
        std::set_difference(stored.begin(), stored.end(), expected.begin(), expected.end(),
                            std::back_inserter(extra));
        out.add(CheckId::TermStaleClosure, {Part::TermTypes},
                {list(Arg::Terms, missing), list(Arg::Terms, extra)});
    }
}

} // namespace sema::check::detail
