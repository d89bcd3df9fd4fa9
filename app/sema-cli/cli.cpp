#include "cli.h"

#include "model/model.h"
#include "notation/apply.h"
#include "reason/world.h"

namespace sema::cli {

QTextStream &err()
{
    static QTextStream s(stderr);
    return s;
}

QTextStream &out()
{
    static QTextStream s(stdout);
    return s;
}

int fail(int code, const QString &message)
{
    err() << "sema-cli: " << message << Qt::endl;
    return code;
}

QString userName()
{
    for (const char *var : {"SEMA_USER", "USER", "USERNAME"})
        if (qEnvironmentVariableIsSet(var) && !qEnvironmentVariable(var).isEmpty())
            return qEnvironmentVariable(var);
    return QStringLiteral("sema");
}

Result<std::unique_ptr<Database>> openForReading(const QString &path)
{
    return Database::open(path, Database::Mode::ReadOnly);
}

Result<QList<Id>> contextGroups(const Model &model, const QString &list)
{
    QList<Id> out;
    for (const QString &part : list.split(QLatin1Char(','))) {
        const QString name = part.trimmed();
        if (name.isEmpty())
            return Error{QStringLiteral("--context: an empty group name in '%1'").arg(list)};
        const std::optional<Id> g = model.groupId(name);
        if (!g)
            return Error{QStringLiteral("--context: no group '%1' in the model").arg(name)};
        out << *g;
    }
    return out;
}

Result<Goal> goalFromOptions(const Model &model,
                             reason::World &world,
                             const QCommandLineParser &p,
                             const QString &command)
{
    Goal goal;
    const QString taskName = p.value(QStringLiteral("task"));
    if (!taskName.isEmpty()) {
        const std::optional<Id> id = model.taskId(taskName);
        if (!id)
            return Error{QStringLiteral("--task: no task '%1' in the model").arg(taskName)};
        const Task t = *model.task(*id);
        goal.context = t.context;
        goal.name = t.name;
        Result<std::vector<reason::FactId>> facts = world.taskGoals(t);
        if (!facts)
            return Error{QStringLiteral("--task '%1': %2 (see sema-cli check)")
                             .arg(taskName, facts.error())};
        goal.facts = std::move(facts).value();
    }
    if (p.isSet(QStringLiteral("context"))) {
        Result<QList<Id>> c = contextGroups(model, p.value(QStringLiteral("context")));
        if (!c)
            return Error{c.error()};
        goal.context = *c;
    }
    const QStringList goals = p.values(QStringLiteral("goal"));
    if (!goals.isEmpty())
        goal.facts.clear();
    for (const QString &text : goals) {
        Result<std::pair<Id, QList<Id>>> f = notation::resolveFact(model, text);
        if (!f)
            return Error{QStringLiteral("--goal '%1': %2").arg(text, f.error())};
        goal.facts.push_back(
            world.facts().intern(f->first, {f->second.cbegin(), f->second.cend()}));
    }
    if (taskName.isEmpty() && !p.isSet(QStringLiteral("context")))
        return Error{QStringLiteral("%1 needs --context G1,G2 (or --task NAME)").arg(command)};
    if (goal.facts.empty())
        return Error{
            QStringLiteral("%1 needs at least one --goal 'FACT' (or --task NAME)").arg(command)};
    return goal;
}

Result<GoalModel> openGoal(const QString &path, const QCommandLineParser &p, const QString &command)
{
    auto db = openForReading(path);
    if (!db)
        return Error{db.error()};
    GoalModel out;
    out.db = std::move(db).value();
    out.model = std::make_unique<Model>(*out.db, userName());
    out.world = std::make_unique<reason::World>(*out.model);
    Result<Goal> goal = goalFromOptions(*out.model, *out.world, p, command);
    if (!goal)
        return Error{goal.error()};
    out.goal = std::move(goal).value();
    return out;
}

Result<int> intOption(const QCommandLineParser &p, const QString &name, int fallback, int least)
{
    if (!p.isSet(name))
        return fallback;
    bool ok = false;
    const int n = p.value(name).toInt(&ok);
    if (!ok || n < least)
        return Error{QStringLiteral("--%1 takes a number from %2, not '%3'")
                         .arg(name)
                         .arg(least)
                         .arg(p.value(name))};
    return n;
}

notation::Language languageOf(const QCommandLineParser &p)
{
    return p.value(QStringLiteral("lang")) == QLatin1String("en") ? notation::Language::English
                                                                  : notation::Language::Russian;
}

} // namespace sema::cli
