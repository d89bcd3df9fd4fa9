// sema-bench-check: the consistency checker on a large model (docs/performance.md).
//   sema-bench-check --db MODEL.db [--repeat 3] [--edits 100] [--seed 1]
// Times the full check (read + all checks), then edits of a copy of the model,
// each followed by the incremental re-check, by kind of edit.
#include "bench_util.h"
#include "check/checker.h"
#include "model/model.h"
#include "rng.h"
#include "stats.h"
#include "store/database.h"
#include "util/text.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTextStream>

#include <functional>

using namespace sema;
using sema::bench::ms;
using sema::bench::Rng;

namespace {

QList<Id> ids(const Database &db, const QString &sql)
{
    QList<Id> out;
    QSqlQuery q(db.sql());
    q.exec(sql);
    while (q.next())
        out << q.value(0).toLongLong();
    return out;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Times the full and the incremental check."));
    p.addHelpOption();
    p.addOption({QStringLiteral("db"), QStringLiteral("The model."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("repeat"), QStringLiteral("Full checks."), QStringLiteral("N"),
                 QStringLiteral("3")});
    p.addOption({QStringLiteral("edits"), QStringLiteral("Edits of each kind."),
                 QStringLiteral("N"), QStringLiteral("100")});
    p.addOption({QStringLiteral("only"), QStringLiteral("Only the edits whose kind contains TEXT."),
                 QStringLiteral("TEXT")});
    p.addOption({QStringLiteral("seed"), QStringLiteral("Seed of the edits."), QStringLiteral("N"),
                 QStringLiteral("1")});
    p.process(app);
    QTextStream out(stdout);
    if (!p.isSet(QStringLiteral("db"))) {
        QTextStream(stderr) << "sema-bench-check: --db MODEL.db is required\n";
        return 2;
    }

    // The copy is edited; the given file never is.
    QTemporaryDir dir;
    const QString copy = dir.filePath(QStringLiteral("bench.db"));
    {
        auto source = Database::open(p.value(QStringLiteral("db")), Database::Mode::ReadOnly);
        if (!source || !source.value()->backupTo(copy)) {
            QTextStream(stderr) << "sema-bench-check: cannot copy the model\n";
            return 2;
        }
    }
    auto opened = Database::open(copy, Database::Mode::ReadWrite);
    if (!opened) {
        QTextStream(stderr) << "sema-bench-check: " << opened.error() << '\n';
        return 2;
    }
    Database &db = *opened.value();

    QList<double> full;
    std::optional<check::Checker> checker;
    for (int i = 0; i < std::max(1, p.value(QStringLiteral("repeat")).toInt()); ++i) {
        QElapsedTimer t;
        t.start();
        auto c = check::Checker::run(db);
        full << ms(t);
        if (!c) {
            QTextStream(stderr) << "sema-bench-check: " << c.error() << '\n';
            return 1;
        }
        checker.emplace(std::move(c).value());
    }
    const bench::Summary f = bench::summarize(full);
    out << "| what | n | median ms | p95 ms | max ms |\n|---|---|---|---|---|\n";
    out << "| full check (" << checker->count(check::Severity::Error) << " errors, "
        << checker->count(check::Severity::Warning) << " warnings) | " << f.n << " | " << f.median
        << " | " << f.p95 << " | " << f.max << " |\n";

    Model model(db, QStringLiteral("bench"));
    Rng rng(p.value(QStringLiteral("seed")).toULongLong());
    const QList<Id> leaves =
        ids(db, L("SELECT ID FROM Terms t WHERE Deleted = 0 AND ID > 1 AND NOT "
                  "EXISTS (SELECT 1 FROM TermTypes WHERE TermTypeID = t.ID) "
                  "ORDER BY ID"));
    const QList<Id> types = ids(db, L("SELECT DISTINCT TermTypeID FROM TermTypes ORDER BY 1"));
    const QList<Id> groups = ids(db, L("SELECT ID FROM Groups WHERE Deleted = 0 ORDER BY ID"));
    const QList<Id> memberProps = ids(
        db,
        L("SELECT PropID FROM PropGroups WHERE GroupID = %1 ORDER BY PropID").arg(groups.value(0)));
    if (leaves.isEmpty() || types.isEmpty() || memberProps.isEmpty()) {
        QTextStream(stderr) << "sema-bench-check: the model needs leaf terms, type-terms and a "
                               "group with props to edit\n";
        return 2;
    }
    auto any = [&](const QList<Id> &list) {
        return list[rng.below(list.size())];
    };

    const int edits = p.value(QStringLiteral("edits")).toInt();
    struct Kind
    {
        const char *name;
        std::function<Result<Edit>(int)> edit;
    };
    const QList<Kind> kinds{
        {"rename a leaf term",
         [&](int i) {
             return model.renameTerm(any(leaves), L("Переименован-%1").arg(i));
         }},
        {"add a superclass to a leaf",
         [&](int) {
             return model.addSuperclass(any(leaves), any(types), groups.value(0));
         }},
        {"set a validity",
         [&](int) {
             return model.setValidity(groups.value(0), any(memberProps), int(rng.below(101)));
         }},
        {"create a term",
         [&](int i) {
             return model.createTerm(L("Новый-терм-%1").arg(i));
         }},
    };
    for (const Kind &k : kinds) {
        if (!QString::fromUtf8(k.name).contains(p.value(QStringLiteral("only"))))
            continue;
        QList<double> times, undos;
        for (int i = 0; i < edits; ++i) {
            Result<Edit> e = k.edit(i);
            if (!e)
                continue; // e.g. a superclass the leaf already has
            QElapsedTimer t;
            t.start();
            checker->update(e->changes);
            times << ms(t);
            if (!model.undo(*e))
                return 1;
            t.restart();
            checker->update(e->changes, false);
            undos << ms(t);
        }
        for (const auto &[what, list] :
             {std::pair{QString::fromUtf8(k.name), times},
              std::pair{QString(QString::fromUtf8(k.name) + QStringLiteral(", undone")), undos}}) {
            const bench::Summary s = bench::summarize(list);
            out << "| incremental: " << what << " | " << s.n << " | " << s.median << " | " << s.p95
                << " | " << s.max << " |\n";
        }
    }
    return 0;
}
