#pragma once

// A small reader and simulator of the STRIPS PDDL that export --pddl writes,
// independent of the exporter: the tests check its files with it as a
// classical planner would read them.

#include <QHash>
#include <QList>
#include <QSet>
#include <QString>
#include <QStringList>

#include <optional>

namespace sema::test::pddl {

struct Atom
{
    QString predicate;
    QStringList args; // objects, constants or ?variables
};

struct Action
{
    QString name;
    QStringList params;
    QList<Atom> pre, add, del;
};

struct Task
{
    QString domain, problem, problemDomain;
    QHash<QString, int> arity; // predicate -> number of arguments
    QStringList constants, objects;
    QHash<QString, Action> actions;
    QList<Atom> init, goal;
};

// Reads domain and problem; every problem found (unbalanced parentheses,
// non-ASCII outside comments, an identifier PDDL does not allow, a name
// declared twice, an undeclared predicate, object or variable, a wrong
// arity) is appended to errors.
std::optional<Task> read(const QString &domain, const QString &problem, QStringList &errors);

// A state: the true ground atoms, as "predicate arg1 arg2".
using State = QSet<QString>;

QString ground(const Atom &a, const QHash<QString, QString> &binding);
State initialState(const Task &t);
bool holds(const Task &t, const State &s, const QList<Atom> &atoms);

// Applies an action to objects (one per parameter): false, and s unchanged,
// when a precondition does not hold. Deletes first, then adds (PDDL).
bool apply(const Task &t, const QString &action, const QStringList &objects, State &s);

// Every binding of the action's parameters whose preconditions hold in s.
QList<QStringList> applicable(const Task &t, const Action &a, const State &s);

// The atoms reachable when no action deletes anything.
State relaxedClosure(const Task &t);

// The length of a shortest sequential plan (breadth first), or -1 when
// there is none within maxStates states.
int shortestPlan(const Task &t, int maxStates);

} // namespace sema::test::pddl
