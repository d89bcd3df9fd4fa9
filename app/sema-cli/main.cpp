// sema-cli: the headless contract of DESIGN §5. Exit codes: 0 success,
// 1 errors found in the input, 2 bad usage / unreadable file / not a model.
#include "check/checker.h"
#include "cli.h"
#include "export/robotexport.h"
#include "model/model.h"
#include "notation/loader.h"
#include "notation/printer.h"
#include "store/database.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <QTranslator>

#include <cstdio>

using namespace sema;
using namespace sema::cli;

namespace {

// "12 terms, 3 predicates, …" for the summaries of load and export.
QString counts(std::initializer_list<std::pair<qint64, const char *>> items)
{
    QStringList parts;
    for (const auto &[n, what] : items)
        parts << QString::number(n) + QLatin1Char(' ') + QString::fromLatin1(what);
    return parts.join(QStringLiteral(", "));
}

const char *usageText =
    "Usage: sema-cli COMMAND MODEL.db [ARGS]\n"
    "\n"
    "  init   MODEL.db                 new empty model (schema, service rows, root term, ЭТО)\n"
    "  load   MODEL.db FILE.txt        add a text-notation file to a model (all or nothing)\n"
    "  dump   MODEL.db [--lang en]     the whole model in text notation, to stdout\n"
    "  check  MODEL.db [--json] [--lang ru]\n"
    "                                  consistency checks (docs/checks.md); exit 1 on errors\n"
    "  stats  MODEL.db                 counts of the model's elements\n"
    "  export MODEL.db --robot OUT.db [--force]\n"
    "                                  the database for the robot (live rows, TermTypes "
    "recomputed);\n"
    "                                  refused while the model has errors, unless --force\n"
    "  export MODEL.db --text FILE     the model in text notation, to a file\n"
    "  export MODEL.db --pddl DIR (--context G1,G2 --goal FACT… | --task NAME)\n"
    "                                  the planning problem as PDDL: DIR/domain.pddl and\n"
    "                                  DIR/problem.pddl\n"
    "  plan   MODEL.db (--context G1,G2 --goal FACT… | --task NAME) [--json] [--dot F] [--svg F]\n"
    "                                  the shortest, most valid plan (docs/planner.md)\n"
    "  validate MODEL.db PLAN.txt (--context G1,G2 | --task NAME)\n"
    "                                  check a plan step by step; exit 1 when it fails\n"
    "  simulate MODEL.db (--context G1,G2 --goal FACT… | --task NAME) [--seed N] [--runs K]\n"
    "           [--inject 'STEP[@during]:FACT'] [--sense 'STEP[@during]:FACT'] [--json]\n"
    "                                  the Monitor and a simulated agent (docs/monitor.md)\n"
    "  test   MODEL.db [--json]        run the model's Tasks; exit 1 when any fails\n"
    "  why    MODEL.db --context G1,G2 --rule NAME [--bind 'T1,_,T3'] [--max-bindings N]\n"
    "                                  why a rule does not apply: each binding's failing\n"
    "                                  preconditions; exit 1 when no binding applies\n"
    "  why    MODEL.db (--context G1,G2 --goal FACT… | --task NAME) [--json] [--lang ru]\n"
    "                                  which goals are unreachable and why, the earliest level\n"
    "                                  of the others; exit 1 when one is unreachable\n"
    "  push   MODEL.db CONNECTION [--force]\n"
    "                                  copy a model file to a team server (all or nothing)\n"
    "  pull   CONNECTION MODEL.db [--force]\n"
    "                                  copy a model from a team server to a file\n"
    "  history MODEL.db [--element KIND:NAME] [--limit N] [--json]\n"
    "                                  the latest changes (of one term, predicate, group,\n"
    "                                  rule, script or task): who, when, what\n"
    "  revert MODEL.db CHANGE          undo an old change, as a new edit\n"
    "  server-init CONNECTION [--reader USER]... [--editor USER]...\n"
    "                                  the roles sema_reader and sema_editor, granted every\n"
    "                                  model of the database (docs/server.md); USERs join them\n"
    "\n"
    "MODEL.db may everywhere be a model on a PostgreSQL server instead, named by a connection:\n"
    "postgresql://USER@HOST:PORT/DATABASE?model=NAME (a socket directory as ?host=/DIR). The\n"
    "password comes from ~/.pgpass or PGPASSFILE (or, on a terminal, a prompt), never from the\n"
    "connection. A command that writes a model a role may only read is refused, saying so.\n"
    "\n"
    "Exit codes: 0 success, 1 errors in the input, 2 bad usage or a file that is not a model,\n"
    "3 no plan exists, 4 the simulated robot did not reach the goal.\n";

int cmdInit(const QStringList &args)
{
    if (args.size() != 1)
        return fail(Usage, QStringLiteral("init takes one argument: MODEL.db"));
    auto db = Database::create(args[0], userName());
    if (!db)
        return fail(Usage, db.error());
    return Ok;
}

int cmdLoad(const QStringList &args)
{
    if (args.size() != 2)
        return fail(Usage, QStringLiteral("load takes two arguments: MODEL.db FILE.txt"));
    if (QFileInfo(args[1]).isDir())
        return fail(Usage, QStringLiteral("%1: is a directory, not a text file").arg(args[1]));
    if (!QFileInfo(args[1]).isFile())
        return fail(Usage, QStringLiteral("%1: no such file").arg(args[1]));
    auto db = Database::open(args[0], Database::Mode::ReadWrite);
    if (!db)
        return fail(Usage, db.error());
    if (const QString why = Model::readOnlyReason(*db.value()); !why.isEmpty())
        return fail(Usage, why + QStringLiteral("; nothing was loaded"));
    if (db.value()->flavour() == Database::Flavour::Paper) {
        Result<QString> backup = db.value()->upgrade();
        if (!backup)
            return fail(Usage, backup.error());
        err() << "sema-cli: " << args[0] << ": upgraded to a Sema model; the original is kept as "
              << backup.value() << Qt::endl;
    }
    Model model(*db.value(), userName());
    auto report = notation::loadFile(model, args[1]);
    if (!report)
        return fail(InputErrors, report.error());
    for (const QString &w : report->warnings)
        err() << "sema-cli: warning: " << w << Qt::endl;
    out() << args[1] << ": added "
          << counts({{report->terms, "terms"},
                     {report->predicates, "predicates"},
                     {report->groups, "groups"},
                     {report->props, "props"},
                     {report->memberships, "memberships"},
                     {report->rules, "rules"},
                     {report->scripts, "scripts"},
                     {report->tasks, "tasks"}})
          << Qt::endl;
    return Ok;
}

int cmdDump(const QStringList &args, const QString &lang)
{
    if (args.size() != 1)
        return fail(Usage, QStringLiteral("dump takes one argument: MODEL.db"));
    auto db = openForReading(args[0]);
    if (!db)
        return fail(Usage, db.error());
    Model model(*db.value(), userName());
    out() << notation::Printer(model, lang == QLatin1String("en") ? notation::Language::English
                                                                  : notation::Language::Russian)
                 .model();
    out().flush();
    return Ok;
}

int cmdStats(const QStringList &args)
{
    if (args.size() != 1)
        return fail(Usage, QStringLiteral("stats takes one argument: MODEL.db"));
    auto db = openForReading(args[0]);
    if (!db)
        return fail(Usage, db.error());
    Model model(*db.value(), userName());
    const Stats s = model.stats();
    out() << "schema:        "
          << (db.value()->flavour() == Database::Flavour::Sema ? "Sema" : "paper (another tool)")
          << "\n"
          << "terms:         " << s.terms << " (" << s.typeTerms << " type-terms)\n"
          << "TermTypes:     " << s.termTypes << "\n"
          << "predicates:    " << s.predicates << "\n"
          << "props:         " << s.props << " (" << s.propRows << " rows)\n"
          << "groups:        " << s.groups << " (" << s.memberships << " memberships)\n"
          << "rules:         " << (s.rules[0] + s.rules[1] + s.rules[2]) << " (logic " << s.rules[0]
          << ", action " << s.rules[1] << ", event " << s.rules[2] << ")\n"
          << "scripts:       " << s.scripts << "\n"
          << "tasks:         " << s.tasks << "\n"
          << "deleted terms: " << s.deleted << Qt::endl;
    return Ok;
}

QString severityName(check::Severity s)
{
    return s == check::Severity::Error ? QStringLiteral("error") : QStringLiteral("warning");
}

// "error term.duplicate-name Terms 17 «Шкаф», Name: message Fix: fix"
QString diagnosticLine(const check::Checker &c, const check::Diagnostic &d)
{
    const check::CheckInfo &info = check::info(d.check);
    QString line = severityName(info.severity) + QLatin1Char(' ') + QLatin1String(info.id) +
                   QLatin1Char(' ') + c.location(d);
    if (const QString field = check::Checker::fieldText(d.element.kind, d.field, true);
        !field.isEmpty())
        line += QStringLiteral(", ") + field;
    line += QStringLiteral(": ") + c.message(d);
    if (const QString fix = c.fix(d); !fix.isEmpty())
        line += QLatin1Char(' ') + check::Checker::tr("Fix: %1").arg(fix);
    return line;
}

QJsonObject diagnosticJson(const check::Checker &c, const check::Diagnostic &d)
{
    const check::CheckInfo &info = check::info(d.check);
    QJsonObject element{{QStringLiteral("kind"), check::Checker::kindName(d.element.kind)},
                        {QStringLiteral("id"), d.element.id}};
    if (const QString name = c.elementName(d.element); !name.isEmpty())
        element.insert(QStringLiteral("name"), name);
    QJsonObject o{{QStringLiteral("check"), QLatin1String(info.id)},
                  {QStringLiteral("severity"), severityName(info.severity)},
                  {QStringLiteral("element"), element},
                  {QStringLiteral("message"), c.message(d)}};
    if (const QString field = check::Checker::fieldText(d.element.kind, d.field); !field.isEmpty())
        o.insert(QStringLiteral("field"), field);
    if (const QString fix = c.fix(d); !fix.isEmpty())
        o.insert(QStringLiteral("fix"), fix);
    return o;
}

int cmdCheck(const QStringList &args, bool json)
{
    if (args.size() != 1)
        return fail(Usage, QStringLiteral("check takes one argument: MODEL.db"));
    auto db = openForReading(args[0]);
    if (!db)
        return fail(Usage, db.error());
    auto checker = check::Checker::run(*db.value());
    if (!checker)
        return fail(Usage, checker.error());
    const QList<check::Diagnostic> all = checker->diagnostics();
    const int errors = checker->count(check::Severity::Error);
    const int warnings = checker->count(check::Severity::Warning);
    if (json) {
        // One document, written a diagnostic at a time: a large model's tens of
        // thousands of diagnostics never sit in memory as one QJsonDocument.
        out() << "{\n  \"diagnostics\": [";
        for (qsizetype i = 0; i < all.size(); ++i)
            out() << (i ? ",\n    " : "\n    ")
                  << QString::fromUtf8(QJsonDocument(diagnosticJson(*checker, all[i]))
                                           .toJson(QJsonDocument::Compact));
        out() << (all.isEmpty() ? "],\n" : "\n  ],\n") << "  \"errors\": " << errors
              << ",\n  \"warnings\": " << warnings << "\n}\n";
    } else {
        for (const check::Diagnostic &d : all)
            out() << diagnosticLine(*checker, d) << '\n';
        out() << args[0] << ": " << check::Checker::tr("%n error(s)", nullptr, errors) << ", "
              << check::Checker::tr("%n warning(s)", nullptr, warnings) << Qt::endl;
    }
    out().flush();
    return errors > 0 ? InputErrors : Ok;
}

// The export gate: errors the export does not repair itself refuse it; with
// --force they are only counted in a warning.
int refuseExportWithErrors(const Database &db, const QString &path, bool force)
{
    auto checker = check::Checker::run(db);
    if (!checker)
        return fail(Usage, checker.error());
    const QList<check::Diagnostic> blockers = checker->exportBlockers();
    const qsizetype blocking = blockers.size();
    if (!force)
        for (const check::Diagnostic &d : blockers)
            err() << diagnosticLine(*checker, d) << '\n';
    if (blocking == 0)
        return Ok;
    if (force) {
        err() << "sema-cli: warning: " << path << ": exported with " << blocking
              << " error(s) (--force); see sema-cli check" << Qt::endl;
        return Ok;
    }
    return fail(InputErrors,
                QStringLiteral("%1: %2 error(s); not exported (fix them, or export with --force)")
                    .arg(path)
                    .arg(blocking));
}

int cmdExport(const QStringList &args, const QCommandLineParser &p)
{
    if (args.size() != 1)
        return fail(Usage, QStringLiteral("export takes one model: MODEL.db (--robot OUT.db | "
                                          "--text FILE | --pddl DIR)"));
    const bool robot = p.isSet(QStringLiteral("robot")), text = p.isSet(QStringLiteral("text")),
               pddl = p.isSet(QStringLiteral("pddl"));
    if (int(robot) + int(text) + int(pddl) != 1)
        return fail(Usage, QStringLiteral("export needs exactly one of --robot OUT.db, --text FILE "
                                          "or --pddl DIR"));
    if (pddl)
        return cmdExportPddl(args, p);
    auto db = openForReading(args[0]);
    if (!db)
        return fail(Usage, db.error());
    Model model(*db.value(), userName());
    if (text) {
        const QString target = p.value(QStringLiteral("text"));
        if (QFileInfo(target).exists() &&
            QFileInfo(target).canonicalFilePath() == QFileInfo(args[0]).canonicalFilePath())
            return fail(
                Usage,
                QStringLiteral("%1: is the model being exported; choose another file").arg(target));
        if (Status s = writeTextFile(target, notation::Printer(model).model()); !s)
            return fail(Usage, s.error());
        return Ok;
    }
    if (int refused =
            refuseExportWithErrors(*db.value(), args[0], p.isSet(QStringLiteral("force")));
        refused != Ok)
        return refused;
    auto report = exportRobotDatabase(model, p.value(QStringLiteral("robot")), userName());
    if (!report)
        return fail(Usage, report.error());
    out() << p.value(QStringLiteral("robot")) << ": "
          << counts({{report->terms, "terms"},
                     {report->termTypes, "TermTypes rows"},
                     {report->predicates, "predicates"},
                     {report->propRows, "prop rows"},
                     {report->memberships, "memberships"},
                     {report->rules, "rules"},
                     {report->scripts, "scripts"},
                     {report->tasks, "tasks"}})
          << Qt::endl;
    return Ok;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("sema-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SEMA_VERSION));
    out().setEncoding(QStringConverter::Utf8);
    err().setEncoding(QStringConverter::Utf8);
    Database::setWaitNotice([](const QString &path) {
        err() << "sema-cli: waiting: " << path << " is being written by another program (up to "
              << Database::BusyTimeoutMs / 1000 << " s)\n";
        err().flush();
    });
    Database::setPasswordPrompt(askPassword);

    QCommandLineParser p;
    p.setApplicationDescription(QString::fromUtf8(usageText));
    p.addHelpOption();
    p.addVersionOption();
    p.addPositionalArgument(
        QStringLiteral("command"),
        QStringLiteral("init, load, dump, check, stats, export, plan, validate, "
                       "simulate, test, why, push, pull, history, revert, server-init"));
    p.addOption({QStringLiteral("robot"), QStringLiteral("Export the robot database to FILE."),
                 QStringLiteral("FILE")});
    p.addOption({QStringLiteral("text"), QStringLiteral("Export the text notation to FILE."),
                 QStringLiteral("FILE")});
    p.addOption({QStringLiteral("pddl"),
                 QStringLiteral("Export the planning problem as PDDL into DIR."),
                 QStringLiteral("DIR")});
    p.addOption({QStringLiteral("lang"),
                 QStringLiteral("Language: of dump's keywords (default ru), of check's messages "
                                "(default en)."),
                 QStringLiteral("LANG")});
    p.addOption({QStringLiteral("json"),
                 QStringLiteral("check, plan, why, history: one JSON document on stdout.")});
    p.addOption({QStringLiteral("context"),
                 QStringLiteral("plan, export --pddl: the groups of the context, in order (names "
                                "or IDs)."),
                 QStringLiteral("G1,G2")});
    p.addOption({QStringLiteral("goal"),
                 QStringLiteral("plan, export --pddl: a goal fact (repeatable)."),
                 QStringLiteral("FACT")});
    p.addOption({QStringLiteral("task"),
                 QStringLiteral("plan, export --pddl: the context and goal of a saved task."),
                 QStringLiteral("NAME")});
    for (const auto &[name, what] :
         {std::pair{"dot", "plan: the plan as a Graphviz DOT file."},
          std::pair{"svg", "plan: the plan drawn as SVG."},
          std::pair{"graph-dot", "plan: the planning graph (the part leading to the goal) as DOT."},
          std::pair{"graph-svg", "plan: the planning graph drawn as SVG."}})
        p.addOption({QString::fromLatin1(name), QString::fromLatin1(what), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("max-levels"),
                 QStringLiteral("plan: give up past this many parallel steps."),
                 QStringLiteral("N")});
    for (const auto &[name, what, value] :
         {std::tuple{"seed", "simulate: the seed of the run (of the first run with --runs).", "N"},
          std::tuple{"runs", "simulate: Monte Carlo over this many seeds.", "K"},
          std::tuple{"inject", "simulate: make FACT false at a step: 'STEP[@during]:FACT'.",
                     "WHERE:FACT"},
          std::tuple{"sense", "simulate: a sensor reading at a step: 'STEP[@during]:FACT'.",
                     "WHERE:FACT"},
          std::tuple{"max-replans", "simulate: how often the Monitor may replan (default 5).",
                     "N"}})
        p.addOption(
            {QString::fromLatin1(name), QString::fromLatin1(what), QString::fromLatin1(value)});
    for (const auto &[name, what, value] :
         {std::tuple{"rule", "why: the rule expected to apply.", "NAME"},
          std::tuple{"bind", "why --rule: a term per parameter, '_' or '?' for a free one.",
                     "T1,T2"},
          std::tuple{"max-bindings", "why --rule: show at most this many bindings (default 50).",
                     "N"}})
        p.addOption(
            {QString::fromLatin1(name), QString::fromLatin1(what), QString::fromLatin1(value)});
    p.addOption({QStringLiteral("element"),
                 QStringLiteral("history: of one element (term:NAME, rule:NAME, …)."),
                 QStringLiteral("KIND:NAME")});
    p.addOption({QStringLiteral("limit"),
                 QStringLiteral("history: at most this many changes (default 50)."),
                 QStringLiteral("N")});
    p.addOption({QStringLiteral("no-scripts"),
                 QStringLiteral("simulate: always ask the planner, never a stored Script.")});
    p.addOption({QStringLiteral("force"),
                 QStringLiteral("export --robot: export even a model with errors; push, pull: "
                                "replace the model at the target.")});
    for (const auto &[name, what] :
         {std::pair{"reader", "server-init: make this login role a reader (repeatable)."},
          std::pair{"editor", "server-init: make this login role an editor (repeatable)."}})
        p.addOption({QString::fromLatin1(name), QString::fromLatin1(what), QStringLiteral("USER")});
    if (!p.parse(QCoreApplication::arguments()))
        return fail(Usage, p.errorText());
    if (p.isSet(QStringLiteral("help"))) {
        out() << QString::fromUtf8(usageText);
        return Ok;
    }
    if (p.isSet(QStringLiteral("version"))) {
        out() << "sema-cli " << SEMA_VERSION << Qt::endl;
        return Ok;
    }
    QStringList args = p.positionalArguments();
    if (args.isEmpty())
        return fail(Usage,
                    QStringLiteral("no command (expected init, load, dump, check, stats, "
                                   "export, plan, validate, simulate, test, why, push, pull, "
                                   "history, revert or server-init; see --help)"));
    const QString command = args.takeFirst();
    const QString lang = p.value(QStringLiteral("lang"));
    if (p.isSet(QStringLiteral("lang")) && lang != QLatin1String("ru") &&
        lang != QLatin1String("en"))
        return fail(Usage, QStringLiteral("--lang takes ru or en, not '%1'").arg(lang));
    QTranslator translator;
    const bool translated = command == QLatin1String("check") ||
                            command == QLatin1String("simulate") ||
                            command == QLatin1String("test") || command == QLatin1String("why");
    if (translated && lang == QLatin1String("ru") &&
        translator.load(QStringLiteral(":/i18n/sema_ru.qm")))
        QCoreApplication::installTranslator(&translator);
    if (command == QLatin1String("init"))
        return cmdInit(args);
    if (command == QLatin1String("load"))
        return cmdLoad(args);
    if (command == QLatin1String("dump"))
        return cmdDump(args, lang.isEmpty() ? QStringLiteral("ru") : lang);
    if (command == QLatin1String("check"))
        return cmdCheck(args, p.isSet(QStringLiteral("json")));
    if (command == QLatin1String("stats"))
        return cmdStats(args);
    if (command == QLatin1String("export"))
        return cmdExport(args, p);
    if (command == QLatin1String("plan"))
        return cmdPlan(args, p);
    if (command == QLatin1String("validate"))
        return cmdValidate(args, p);
    if (command == QLatin1String("simulate"))
        return cmdSimulate(args, p);
    if (command == QLatin1String("test"))
        return cmdTest(args, p);
    if (command == QLatin1String("why"))
        return cmdWhy(args, p);
    if (command == QLatin1String("push"))
        return cmdPush(args, p);
    if (command == QLatin1String("pull"))
        return cmdPull(args, p);
    if (command == QLatin1String("history"))
        return cmdHistory(args, p);
    if (command == QLatin1String("revert"))
        return cmdRevert(args);
    if (command == QLatin1String("server-init"))
        return cmdServerInit(args, p);
    return fail(Usage,
                QStringLiteral(
                    "unknown command '%1' (expected init, load, dump, check, stats, export, plan, "
                    "validate, simulate, test, why, push, pull, history, revert or server-init; "
                    "see --help)")
                    .arg(command));
}
