// sema-cli why: "Why not?" from the command line (docs/planner.md, docs/cli.md).
#include "cli.h"
#include "model/model.h"
#include "reason/whynot.h"
#include "reason/world.h"

#include <QJsonDocument>

namespace sema::cli {

namespace {

QString paramList(const Model &model, const Rule &rule)
{
    QStringList params;
    for (const RuleParam &p : rule.params)
        params << (p.isConstant() ? model.termName(p.typeTermId)
                                  : model.termName(p.typeTermId) + QLatin1Char(' ') + p.varName);
    return params.join(QStringLiteral(", "));
}

// --bind 'T1,_,T3': a term per parameter, '_' or '?' leaving it free.
Result<QList<std::optional<Id>>> pins(const Model &model, const Rule &rule, const QString &list)
{
    const QStringList parts = list.split(QLatin1Char(','));
    if (parts.size() != rule.params.size())
        return Error{QStringLiteral("--bind: %1 takes %2 parameter(s) (%3), --bind gives %4 "
                                    "term(s) ('_' or '?' leaves one free)")
                         .arg(rule.name)
                         .arg(rule.params.size())
                         .arg(paramList(model, rule))
                         .arg(parts.size())};
    QList<std::optional<Id>> out;
    for (qsizetype i = 0; i < parts.size(); ++i) {
        const QString name = parts[i].trimmed();
        if (name == QLatin1String("_") || name == QLatin1String("?")) {
            out << std::nullopt;
            continue;
        }
        const RuleParam &p = rule.params[i];
        if (name.isEmpty())
            return Error{QStringLiteral("--bind: term %1 of '%2' is empty (expected a term for "
                                        "%3, or '_' to leave it free)")
                             .arg(i + 1)
                             .arg(list, p.isConstant() ? model.termName(p.typeTermId) : p.varName)};
        const std::optional<Id> t = model.termId(name);
        if (!t)
            return Error{
                QStringLiteral("--bind: no term '%1' in the model (term %2, for %3 of "
                               "%4)")
                    .arg(name)
                    .arg(i + 1)
                    .arg(p.isConstant() ? model.termName(p.typeTermId) : p.varName, rule.name)};
        out << *t;
    }
    return out;
}

int whyRule(const QStringList &args, const QCommandLineParser &p)
{
    auto db = openForReading(args[0]);
    if (!db)
        return fail(Usage, db.error());
    Model model(*db.value(), userName());
    if (!p.isSet(QStringLiteral("context")))
        return fail(Usage, QStringLiteral("why --rule needs --context G1,G2"));
    Result<QList<Id>> context = contextGroups(model, p.value(QStringLiteral("context")));
    if (!context)
        return fail(Usage, context.error());
    const QString name = p.value(QStringLiteral("rule"));
    const std::optional<Id> id = model.ruleId(name);
    reason::World world(model);
    const Rule *rule = id ? world.rule(*id) : nullptr;
    if (!rule)
        return fail(Usage, QStringLiteral("--rule: no rule '%1' in the model").arg(name));
    QList<std::optional<Id>> fixed;
    if (p.isSet(QStringLiteral("bind"))) {
        Result<QList<std::optional<Id>>> b = pins(model, *rule, p.value(QStringLiteral("bind")));
        if (!b)
            return fail(Usage, b.error());
        fixed = *b;
    }
    const Result<int> max = intOption(p, QStringLiteral("max-bindings"), 50, 1);
    if (!max)
        return fail(Usage, max.error());
    const reason::RuleExplanation e =
        reason::explainRule(world, *rule, reason::plannerState(world, *context), fixed, *max);
    if (!e.error.isEmpty())
        return fail(InputErrors, e.error);
    const reason::WhyPrinter printer(world, languageOf(p));
    if (p.isSet(QStringLiteral("json")))
        out() << QString::fromUtf8(
            QJsonDocument(printer.json(*rule, e)).toJson(QJsonDocument::Indented));
    else
        out() << printer.text(*rule, e);
    out().flush();
    return e.applies() ? Ok : InputErrors;
}

} // namespace

int cmdWhy(const QStringList &args, const QCommandLineParser &p)
{
    if (args.size() != 1)
        return fail(Usage, QStringLiteral("why takes one model: MODEL.db --context G1,G2 (--task "
                                          "NAME | --rule NAME [--bind 'T1,_,T3'] | --goal "
                                          "'FACT')"));
    const bool rule = p.isSet(QStringLiteral("rule"));
    if (rule && (p.isSet(QStringLiteral("task")) || p.isSet(QStringLiteral("goal"))))
        return fail(Usage, QStringLiteral("why: --rule NAME explains a rule, --task and --goal "
                                          "explain goals; give one of them"));
    if (!rule && p.isSet(QStringLiteral("bind")))
        return fail(Usage, QStringLiteral("why: --bind pins the parameters of --rule NAME"));
    if (rule)
        return whyRule(args, p);
    if (!p.isSet(QStringLiteral("task")) && !p.isSet(QStringLiteral("goal")))
        return fail(Usage, QStringLiteral("why needs --task NAME, --rule NAME or --goal 'FACT'"));
    Result<GoalModel> opened = openGoal(args[0], p, QStringLiteral("why"));
    if (!opened)
        return fail(Usage, opened.error());
    reason::World &world = *opened->world;
    const reason::GoalExplanation e =
        reason::explainGoals(world, opened->goal.context, opened->goal.facts);
    const reason::WhyPrinter printer(world, languageOf(p));
    if (p.isSet(QStringLiteral("json")))
        out() << QString::fromUtf8(QJsonDocument(printer.json(e)).toJson(QJsonDocument::Indented));
    else
        out() << printer.text(e);
    out().flush();
    return e.reachable() ? Ok : InputErrors;
}

} // namespace sema::cli
