#pragma once

// What the sema-cli commands share: the exit codes of DESIGN §5 and the
// streams they write to.

#include "model/types.h"
#include "notation/keywords.h"
#include "reason/facts.h"
#include "store/database.h"
#include "util/result.h"

#include <QCommandLineParser>
#include <QStringList>
#include <QTextStream>

#include <memory>
#include <optional>
#include <vector>

namespace sema {
class Model;
namespace reason {
class World;
}
} // namespace sema

namespace sema::cli {

enum Exit { Ok = 0, InputErrors = 1, Usage = 2, NoPlan = 3, NotReached = 4 };

QTextStream &err();
QTextStream &out();
// "sema-cli: message" on stderr; returns code.
int fail(int code, const QString &message);
QString userName();
Result<std::unique_ptr<Database>> openForReading(const QString &path);

// --context G1,G2: groups by name or numeric ID, in order.
Result<QList<Id>> contextGroups(const Model &model, const QString &list);

// What to plan for: --task NAME, and --context and --goal (which override the
// task's). command names the command in the errors ("plan needs …").
struct Goal
{
    QList<Id> context;
    std::vector<reason::FactId> facts;
    QString name; // the task's, when planning a task
};
Result<Goal> goalFromOptions(const Model &model,
                             reason::World &world,
                             const QCommandLineParser &p,
                             const QString &command);

// A model opened read-only with the reasoner's snapshot of it, and the goal
// the options name: what plan, simulate and export --pddl start from.
struct GoalModel
{
    std::unique_ptr<Database> db;
    std::unique_ptr<Model> model;
    std::unique_ptr<reason::World> world;
    Goal goal;
};
Result<GoalModel>
openGoal(const QString &path, const QCommandLineParser &p, const QString &command);

// --NAME N: an integer of at least `least`, or fallback when absent.
Result<int> intOption(const QCommandLineParser &p, const QString &name, int fallback, int least);
// --lang en: English keywords; Russian otherwise.
notation::Language languageOf(const QCommandLineParser &p);

int cmdPlan(const QStringList &args, const QCommandLineParser &p);
int cmdValidate(const QStringList &args, const QCommandLineParser &p);
int cmdExportPddl(const QStringList &args, const QCommandLineParser &p);
int cmdSimulate(const QStringList &args, const QCommandLineParser &p);
int cmdTest(const QStringList &args, const QCommandLineParser &p);
int cmdWhy(const QStringList &args, const QCommandLineParser &p);
int cmdPush(const QStringList &args, const QCommandLineParser &p);
int cmdPull(const QStringList &args, const QCommandLineParser &p);
int cmdHistory(const QStringList &args, const QCommandLineParser &p);
int cmdRevert(const QStringList &args);
int cmdServerInit(const QStringList &args, const QCommandLineParser &p);
// The password a server asks for, read from the terminal without echo; nothing
// when stdin is not a terminal (Database::setPasswordPrompt).
std::optional<QString> askPassword(const QString &connection, bool again);

} // namespace sema::cli
