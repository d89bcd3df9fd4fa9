#pragma once

#include "check/diagnostic.h"
#include "export/dot.h"
#include "model/types.h"
#include "notation/keywords.h"
#include "reason/facts.h"
#include "reason/planner.h"
#include "util/result.h"

#include <QHash>
#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>

#include <atomic>
#include <functional>

// Carried in item data (the Why Not? tab's facts).
Q_DECLARE_METATYPE(sema::check::ElementRef)

namespace sema::reason {
class World;
}

namespace sema::ui {

// What the plan panel asks the planner: a goal in a context, in model terms
// (IDs and facts), so that it can cross to the worker thread, which reads the
// model through its own connection.
struct PlanRequest
{
    QString databasePath;
    QList<Id> context;
    QList<reason::Fact> goals;
    QString name; // the plan's name when saved; empty: "Цель-…" from the goals
    notation::Language language = notation::Language::Russian;
    int maxLevels = reason::PlannerOptions{}.maxLevels;
};

// A node of a drawn graph: the element a click on it opens, and what a
// tooltip or a context menu says of it.
struct GraphTarget
{
    check::ElementRef element; // Kind::Model: nothing to open
    QString text;
    QList<Id> terms; // a step's or an event's binding, to open one of them
};

struct DrawnGraph
{
    DotGraph graph;
    QHash<QString, GraphTarget> targets; // by node ID
};

// What the worker found, ready to show on the GUI thread: nothing in it
// refers to the worker's World.
struct PlanReport
{
    reason::PlanResult::Outcome outcome = reason::PlanResult::Outcome::NoPlan;
    QString error; // the model could not be read; nothing else is set
    QStringList warnings;
    QString name;
    QString text; // the plan in the paper's notation (a Script's text)
    QJsonObject json;
    int length = 0, levels = 0, validity = 0;
    struct Step
    {
        Id rule = 0;
        QList<Id> terms;
        QString action;
        int validity = 0;
    };
    QList<Step> steps;
    QStringList unreachable; // goal facts no state can reach, as text
    bool goalsConflict = false;
    bool groundingStopped = false;
    int graphLevels = 0, levelOff = -1;
    qsizetype groundFacts = 0, groundActions = 0;
    qint64 milliseconds = 0;
    DrawnGraph planGraph;            // when found
    DrawnGraph planningGraph;        // when a graph was built
    DrawnGraph planningGraphMutexes; // the same with mutex pairs
    bool found() const { return outcome == reason::PlanResult::Outcome::Found; }
};

// What opening a fact of a plan shows: its prop in the group of the context
// that gives it its validity (else the prop wherever it is, else its predicate).
check::ElementRef
factElement(const reason::World &world, const QList<Id> &context, reason::FactId f);

// Plans on the calling thread, through a read-only connection of its own;
// progress(stage, level) as the planner reports it.
PlanReport runPlanJob(const PlanRequest &request,
                      const std::atomic<bool> *cancel,
                      const std::function<void(const QString &, int)> &progress = {});

// The plan's outcome in a sentence, for the panel's status line.
QString outcomeText(const PlanReport &report);

} // namespace sema::ui
