// Models at the edges of the schema (issue 8, item 1): a classification 2,000
// levels deep (two million TermTypes rows), one term with 100,000 children, rules
// with 20 parameters, and a model file the user may not write. Each is loaded,
// checked, printed and exported as a user would, and nothing may crash, hang
// or fill the memory; where Sema gives up it says so.
#include "check/checker.h"
#include "export/robotexport.h"
#include "model/model.h"
#include "notation/printer.h"
#include "reason/planner.h"
#include "reason/world.h"
#include "store/database.h"
#include "testutil.h"

#include <QCryptographicHash>
#include <QFile>
#include <QProcess>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

#include <unistd.h>

using namespace sema;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

qint64 count(const Database &db, const QString &sql)
{
    QSqlQuery q(db.sql());
    if (!q.exec(sql) || !q.next())
        qFatal("%s", qPrintable(sql));
    return q.value(0).toLongLong();
}

int errorCount(const Database &db)
{
    auto c = check::Checker::run(db);
    if (!c)
        qFatal("check failed: %s", qPrintable(c.error()));
    int errors = 0;
    for (const check::Diagnostic &d : c->diagnostics())
        errors += check::info(d.check).severity == check::Severity::Error;
    return errors;
}

// The robot export of the fixture's model: its TermTypes rows.
qint64 exportedTermTypes(test::Fixture &f)
{
    const QString out = f.dir.filePath(QStringLiteral("robot.db"));
    if (auto r = exportRobotDatabase(*f.model, out, QStringLiteral("tester")); !r)
        qFatal("export: %s", qPrintable(r.error()));
    auto robot = Database::open(out, Database::Mode::ReadOnly);
    if (!robot)
        qFatal("%s", qPrintable(robot.error()));
    return count(**robot, QStringLiteral("SELECT COUNT(*) FROM TermTypes"));
}

// Twenty parameters, one per slot type. Tied: each precondition binds its
// parameter to the one fact about it, one binding in all. Loose: nothing binds
// them, and each ranges over three terms: 3^20 bindings.
QString twentyParameterModel(bool tied)
{
    QString terms = L("Термы:\n  Деталь это Терм\n  Собрано это Терм\n");
    QString params, pre, facts;
    for (int i = 1; i <= 20; ++i) {
        terms += L("  Слот-%1 это Деталь\n").arg(i);
        for (int k = 1; k <= (tied ? 1 : 3); ++k)
            terms += L("  Деталь-%1-%2 это Слот-%1\n").arg(i).arg(k);
        params += (i > 1 ? L(", ") : QString()) + L("Слот-%1 ?п%1").arg(i);
        if (tied) {
            pre += L("  ЕСТЬ_(Слот-%1 ?п%1)\n").arg(i);
            facts += L("  ЕСТЬ_(Деталь-%1-1) : 100\n").arg(i);
        }
    }
    QString text = terms + L("Предикаты:\n  Свойство ЕСТЬ_(Деталь)\n"
                             "  Состояние РБ-НАХОДИТСЯ-В-СОСТОЯНИИ_(Терм)\n");
    text += L("Группа: Склад\n") + facts + L("  РБ-НАХОДИТСЯ-В-СОСТОЯНИИ_(Деталь) : 100\n");
    text += L("Действие: Собрать\n(Параметры: ") + params + L(")\n");
    if (!pre.isEmpty())
        text += L("(Предусловие:\n") + pre.chopped(1) + L(")\n");
    text += L("(Эффект+: РБ-НАХОДИТСЯ-В-СОСТОЯНИИ_(Собрано))\n");
    return text;
}

reason::PlanResult planAssembly(test::Fixture &f)
{
    reason::World world(*f.model);
    reason::Planner planner(world);
    const reason::FactId goal =
        test::fact(world, *f.model, L("РБ-НАХОДИТСЯ-В-СОСТОЯНИИ_(Собрано)"));
    return planner.plan(test::groups(*f.model, {L("Склад")}), {goal});
}

} // namespace

class TestExtremes final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void classificationTwoThousandLevelsDeep();
    void termWithHundredThousandChildren();
    void ruleWithTwentyTiedParameters();
    void ruleWithTwentyLooseParametersGivesUp();
    void logicRuleWithTwentyLooseParametersGivesUp();
    void fileTheUserMayNotWrite();
};

void TestExtremes::classificationTwoThousandLevelsDeep()
{
    constexpr int Depth = 2000;
    test::Fixture f;
    QString text = L("Термы:\n  Уровень-1 это Терм\n");
    for (int i = 2; i <= Depth; ++i)
        text += L("  Уровень-%1 это Уровень-%2\n").arg(i).arg(i - 1);
    QVERIFY(f.load(text));
    // Уровень-k has k ancestors (Терм included): 2,001,000 rows.
    const qint64 rows = qint64(Depth) * (Depth + 1) / 2;
    QCOMPARE(count(*f.db, QStringLiteral("SELECT COUNT(*) FROM TermTypes WHERE TermID IN "
                                         "(SELECT ID FROM Terms WHERE Name LIKE 'Уровень-%')")),
             rows);
    QCOMPARE(errorCount(*f.db), 0);
    QCOMPARE(f.model->ancestors(*f.model->termId(L("Уровень-2000"))).size(), qsizetype(Depth));
    const QString dump = notation::Printer(*f.model).model();
    QVERIFY(dump.contains(L("Уровень-2000 это Уровень-1999")));
    QCOMPARE(exportedTermTypes(f), rows);
}

void TestExtremes::termWithHundredThousandChildren()
{
    constexpr int Children = 100000;
    test::Fixture f;
    QString text = L("Термы:\n  Предмет это Терм\n");
    text.reserve(Children * 28);
    for (int i = 1; i <= Children; ++i)
        text += L("  Предмет-%1 это Предмет\n").arg(i);
    QVERIFY(f.load(text));
    QCOMPARE(f.model->subclasses(*f.model->termId(L("Предмет"))).size(), qsizetype(Children));
    // Every child looks like every other one: warnings, not errors, quickly.
    QCOMPARE(errorCount(*f.db), 0);
    QCOMPARE(exportedTermTypes(f), 2 * qint64(Children) + 1);
}

void TestExtremes::ruleWithTwentyTiedParameters()
{
    test::Fixture f;
    QVERIFY(f.load(twentyParameterModel(true)));
    QCOMPARE(f.model->rule(*f.model->ruleId(L("Собрать")))->params.size(), qsizetype(20));
    QCOMPARE(errorCount(*f.db), 0);
    const reason::PlanResult r = planAssembly(f);
    QVERIFY2(r.outcome == reason::PlanResult::Outcome::Found,
             qPrintable(r.warnings.join(QLatin1Char('\n'))));
    QCOMPARE(r.plan.steps.size(), std::size_t(1));
}

void TestExtremes::ruleWithTwentyLooseParametersGivesUp()
{
    test::Fixture f;
    QVERIFY(f.load(twentyParameterModel(false)));
    const reason::PlanResult r = planAssembly(f);
    // 3^20 = 3.5 billion bindings: the grounding stops at its limit and says
    // which rule, instead of filling the memory, and no search is made over it.
    QCOMPARE(r.outcome, reason::PlanResult::Outcome::NoPlan);
    QVERIFY2(r.warnings.join(QLatin1Char('\n')).contains(L("grounding stopped")),
             qPrintable(r.warnings.join(QLatin1Char('\n'))));
    QVERIFY(r.warnings.join(QLatin1Char('\n')).contains(L("Собрать")));
}

void TestExtremes::logicRuleWithTwentyLooseParametersGivesUp()
{
    // The same as a static Logic rule: evaluated before planning, over the
    // context's facts, under the same limit.
    test::Fixture f;
    QString text = twentyParameterModel(false);
    text.replace(L("Действие: Собрать"), L("Логика: Собрать"));
    text.replace(L("(Эффект+: РБ-НАХОДИТСЯ-В-СОСТОЯНИИ_(Собрано))"),
                 L("(Предусловие: РБ-НАХОДИТСЯ-В-СОСТОЯНИИ_(Деталь))\n"
                   "(Эффект+: ЕСТЬ_(Деталь-1-1))"));
    QVERIFY(f.load(text));
    const reason::PlanResult r = planAssembly(f);
    QCOMPARE(r.outcome, reason::PlanResult::Outcome::NoPlan);
    QVERIFY2(r.groundingStopped && r.warnings.join(QLatin1Char('\n')).contains(L("Собрать")),
             qPrintable(r.warnings.join(QLatin1Char('\n'))));
}

void TestExtremes::fileTheUserMayNotWrite()
{
    // Root may write any file, so as root the commands run as nobody. The folder
    // is the user's own, open to read: SQLite cannot put a -shm file in it.
    QTemporaryDir dir;
    QVERIFY(QFile::setPermissions(
        dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner | QFile::ReadOther |
                        QFile::ExeOther | QFile::ReadGroup | QFile::ExeGroup));
    const QString cli = dir.filePath(QStringLiteral("sema-cli"));
    QVERIFY(QFile::copy(QStringLiteral(SEMA_CLI), cli));
    const QString model = dir.filePath(L("чужая-модель.db"));
    QVERIFY(QFile::copy(QStringLiteral(SEMA_SAMPLE_DB), model));
    QVERIFY(QFile::setPermissions(model, QFile::ReadOwner | QFile::ReadOther | QFile::ReadGroup));
    const QString text = dir.filePath(QStringLiteral("more.txt"));
    {
        QFile t(text);
        QVERIFY(t.open(QIODevice::WriteOnly));
        t.write(L("Термы:\n  Шкаф-новый это Терм\n").toUtf8());
    }
    QVERIFY(QFile::setPermissions(text, QFile::ReadOwner | QFile::ReadOther | QFile::ReadGroup));
    if (geteuid() != 0)
        QVERIFY(QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner));
    const QByteArray before = test::readBytes(model);

    const auto run = [&](const QStringList &args, QString *out, QString *err) {
        QProcess p;
        if (geteuid() == 0)
            p.start(QStringLiteral("runuser"),
                    QStringList{QStringLiteral("-u"), QStringLiteral("nobody"),
                                QStringLiteral("--"), cli} +
                        args);
        else
            p.start(cli, args);
        if (!p.waitForFinished(60000))
            return -1;
        *out = QString::fromUtf8(p.readAllStandardOutput());
        *err = QString::fromUtf8(p.readAllStandardError());
        return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    };
    QString out, err;
    // Reading works: the check, the counts, the notation.
    QCOMPARE(run({QStringLiteral("check"), model}, &out, &err), 0);
    QVERIFY2(out.contains(L("0 error(s)")), qPrintable(out + err));
    QCOMPARE(run({QStringLiteral("stats"), model}, &out, &err), 0);
    QCOMPARE(run({QStringLiteral("dump"), model}, &out, &err), 0);
    QVERIFY(out.contains(L("Стационарная-модель")));
    // An edit is refused with one message naming the file; nothing is written.
    QCOMPARE(run({QStringLiteral("load"), model, text}, &out, &err), 2);
    QVERIFY2(err.contains(model) && err.contains(L("read-only")), qPrintable(err));
    QCOMPARE(test::readBytes(model), before);
    QVERIFY(!QFile::exists(model + QStringLiteral("-wal")));
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
}

QTEST_GUILESS_MAIN(TestExtremes)
#include "tst_extremes.moc"
