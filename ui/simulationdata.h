#pragma once

#include "monitor/simulation.h"
#include "notation/keywords.h"
#include "reason/facts.h"

#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>

#include <atomic>
#include <functional>

// The header, not a forward declaration of the template (see problemsdock.h).
#include "util/result.h"

namespace sema::ui::sim {

// A simulation's runs and statistics as the GUI thread keeps them. A FactId
// means something only in the World that interned it, which lives and dies on
// the worker thread; what comes back are model-level facts (predicate and
// terms) and the texts the worker printed with its Report.

// What to simulate: the task and the Monitor's options.
struct Request
{
    QString databasePath;
    QList<Id> context;         // groups, in order
    QList<reason::Fact> goals; // predicate and terms
    int maxReplans = 5;
    bool scriptsFirst = true;
    notation::Language language = notation::Language::Russian;
};

struct BeliefDelta
{
    int fact = -1; // index into Run::facts
    int from = 0, to = 0;
};

using Kind = monitor::TraceEntry::Kind;

struct Entry
{
    Kind kind = Kind::Check;
    int plan = 0, step = 0, runStep = 0;
    monitor::Moment when = monitor::Moment::Before;
    int fact = -1; // index into Run::facts; -1: none
    bool holds = true;
    QString place, text; // Report::place, Report::describe
    QList<int> added, removed;
    QList<BeliefDelta> beliefs;
};

struct PlanInfo
{
    bool found = false;
    QString source;      // "the Script …" or "the planner's plan"
    QStringList actions; // one per step, in the notation
    int validity = 0;
};

struct Run
{
    quint64 seed = 0;
    QString task; // "goal … in the context …", printed
    monitor::RunResult::End end = monitor::RunResult::End::NoPlan;
    int steps = 0, replans = 0;
    QList<reason::Fact> facts;  // every fact the run mentions
    QStringList factTexts;      // the same, printed
    QList<bool> derived;        // the same: held by Logic rules, not believed by itself
    QList<int> world;           // true when the run starts (after the draw)
    QList<BeliefDelta> beliefs; // what the Monitor believes at the start (from 0)
    QList<Entry> entries;
    QList<PlanInfo> plans;
    QString endText;
    QString text;     // Report::text
    QJsonObject json; // Report::json
    QStringList warnings;
    bool reached() const { return end == monitor::RunResult::End::Reached; }
};

struct FailureRow
{
    reason::Fact fact;
    QString text;
    int failures = 0, runs = 0, unreached = 0, validity = 0;
};

struct Stats
{
    QString task;
    int requested = 0, runs = 0, reached = 0, noPlan = 0, replanLimit = 0;
    quint64 firstSeed = 1;
    double meanSteps = 0, meanReplans = 0;
    bool cancelled = false;
    qint64 milliseconds = 0;
    QList<FailureRow> failures; // most frequent first
    QString text;               // Report::text
    QJsonObject json;           // Report::json
    QStringList warnings;
    int notReached() const { return runs - reached - noPlan - replanLimit; }
    double successRate() const { return runs ? double(reached) / runs : 0.0; }
};

// Both run on the calling thread with their own read-only connection to the
// file; cancel may be set from another thread.
Result<Run> simulate(const Request &request, quint64 seed, const std::atomic<bool> *cancel);
Result<Stats> monteCarlo(const Request &request,
                         quint64 firstSeed,
                         int runs,
                         const std::atomic<bool> *cancel,
                         const std::function<void(int done, int runs)> &progress);

} // namespace sema::ui::sim
