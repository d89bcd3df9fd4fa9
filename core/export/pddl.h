#pragma once

#include "model/types.h"
#include "reason/facts.h"
#include "util/result.h"

#include <QHash>
#include <QList>
#include <QString>
#include <QStringList>

#include <vector>

namespace sema::reason {
class World;
struct Plan;
} // namespace sema::reason

namespace sema::pddl {

// A planning problem as `sema-cli plan` poses it: a context and goal facts.
struct Problem
{
    QList<Id> context; // groups, in order
    std::vector<reason::FactId> goals;
    QString domainName;  // any text; made a PDDL name
    QString problemName; // the task's name, or empty for "goal"
};

// The STRIPS domain and problem of one context, for Fast Downward and other
// classical planners. See docs/cli.md (export --pddl) for what PDDL cannot say.
struct Export
{
    QString domain, problem; // the texts of domain.pddl and problem.pddl

    // The validity levels the problem tells apart, lowest first. levels[0] is
    // the lowest bound the planner searches at (facts below it are left out).
    // With one level every predicate and action keeps its plain name; with
    // more, "p-vN" says "p holds with validity >= N" and action "a-vN" is the
    // rule applied to preconditions that all reach N.
    std::vector<int> levels;

    // The PDDL names given; a function of the model alone (the same term has
    // the same name in every context), lower case, unique per kind.
    QHash<Id, QString> objects;        // term -> object or constant
    QHash<Id, QStringList> predicates; // predicate -> its name at each level
    QHash<Id, QString> typePredicates; // type-term -> the unary "is-…" predicate
    QHash<Id, QStringList>
        actions; // Action rule -> its name at each level ("" below its threshold)
    QHash<Id, QStringList> parameters; // Action rule -> the PDDL variable of each rule parameter
                                       // ("" for a fixed constant parameter)

    qsizetype actionCount = 0, objectCount = 0, initCount = 0;
    QStringList omitted;  // the rules left out, each with why
    QStringList warnings; // what the model has that the export could not read
};

// The PDDL identifier of a model name: Cyrillic transliterated, symbols
// spelled out ("<" lt, ">" gt, "=" eq), lower case, only [a-z0-9_-], starting
// with a letter (prefix is prepended when it would not). Not yet unique.
QString identifier(const QString &name, const QString &prefix);

// The planning problem of the context exactly as Sema's planner searches it
// at its lowest validity bound: the same ground actions apply in the same
// states, so both have the same plans.
Export exportPddl(reason::World &world, const Problem &problem);

// A plan of Sema's in the PDDL plan format, one "(action object …)" per
// line, sequentially, in the names of e: what VAL's Validate and the other
// planners' tools read. A step applied to preconditions at validity v uses
// the action's copy at the highest level at or below v.
QString planText(const Export &e, const reason::Plan &plan);

// Writes DIR/domain.pddl and DIR/problem.pddl, creating DIR as needed. Both
// are written to temporary files first and renamed only when both are
// complete: a reader never sees a half-written file.
Status writePddl(const Export &e, const QString &dir);

} // namespace sema::pddl
