#pragma once

#include "model/types.h"
#include "monitor/simulation.h"

#include <QStringList>

#include <atomic>
#include <optional>

namespace sema::reason {
class World;
}

namespace sema::monitor {

// A Task is the model's regression test: a goal in a context with what the
// engineer expects of it — a plan or none, at most so many steps, at least
// this validity, at least this success rate over simulated runs.
struct TaskResult
{
    Id task = 0;
    QString name;
    bool passed = false;
    bool found = false;
    int length = 0, validity = 0;
    std::optional<Statistics> simulation; // when the task expects a success rate
    QStringList problems;                 // why it failed
    qint64 milliseconds = 0;
};

// Runs when the task gives a success rate but no number of runs; the seeds
// are 1..runs, so a task's result never changes by chance.
constexpr int DefaultTaskRuns = 100;

TaskResult
runTask(reason::World &world, const Task &task, const std::atomic<bool> *cancel = nullptr);

// What happened, in a line: "plan of 3 step(s), validity 70, success 96.0% of
// 100 runs", or "no plan, as expected"; then why it failed, if it did.
QString describe(const Task &task, const TaskResult &result);
// "6 passed, 1 failed".
QString tally(int passed, int failed);

} // namespace sema::monitor
