// Two programs on one model file, and a program killed while it writes
// (issue 8, items 2 and 3). SQLite serialises the writers; what Sema adds is
// that an undo or redo never throws away another program's change, that a
// writer which has to wait says so, and that a load or a bulk edit killed with
// SIGKILL at any moment leaves the file consistent with all of it or none.
#include "model/model.h"
#include "store/database.h"
#include "testutil.h"

#include <QElapsedTimer>
#include <QProcess>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

#include <cstdio>
#include <memory>
#include <optional>

using namespace sema;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

constexpr int ThingCount = 20000;

// A model big enough that loading it, or renaming all of it in one edit, takes
// long enough to be killed in the middle: ThingCount terms below one type.
QString thingsText()
{
    QString text = L("Термы:\n  Вещь это Терм\n");
    for (int i = 1; i <= ThingCount; ++i)
        text += L("  Вещь-%1 это Вещь \"вещь номер %1\"\n").arg(i);
    return text;
}

int countNames(const QString &path, const QString &like)
{
    auto db = Database::open(path, Database::Mode::ReadOnly);
    if (!db)
        qFatal("%s", qPrintable(db.error()));
    QSqlQuery q((*db)->sql());
    q.prepare(QStringLiteral("SELECT COUNT(*) FROM Terms WHERE Name LIKE ?"));
    q.addBindValue(like);
    if (!q.exec() || !q.next())
        qFatal("cannot count terms");
    return q.value(0).toInt();
}

QString integrity(const QString &path)
{
    auto db = Database::open(path, Database::Mode::ReadOnly);
    if (!db)
        return db.error();
    QSqlQuery q((*db)->sql());
    if (!q.exec(QStringLiteral("PRAGMA integrity_check")) || !q.next())
        return QStringLiteral("integrity_check did not run");
    return q.value(0).toString();
}

// A second program with the same file open for editing, as user.
struct OtherProgram
{
    std::unique_ptr<Database> db;
    std::unique_ptr<Model> model;
    OtherProgram(const QString &path, const QString &user)
    {
        auto opened = Database::open(path, Database::Mode::ReadWrite);
        if (!opened)
            qFatal("%s", qPrintable(opened.error()));
        db = std::move(opened).value();
        model = std::make_unique<Model>(*db, user);
    }
};

// A model with one term, Шкаф, renamed once by this program: the edit to undo.
struct RenamedOnce
{
    test::Fixture f;
    Id shkaf = 0;
    std::optional<Edit> edit;
    RenamedOnce()
    {
        if (!f.load(L("Термы:\n  Шкаф это Терм\n")))
            qFatal("cannot load");
        shkaf = *f.model->termId(L("Шкаф"));
        Result<Edit> e = f.model->renameTerm(shkaf, L("Шкаф-Платяной"));
        if (!e)
            qFatal("%s", qPrintable(e.error()));
        edit = std::move(e).value();
    }
};

// The child's side of killedBulkEdit: one edit renaming every Вещь-N. It says
// "half" when half of them are renamed, inside the transaction.
int renameEverythingInOneEdit(const QString &path)
{
    auto db = Database::open(path, Database::Mode::ReadWrite);
    if (!db)
        return 2;
    Model model(**db, QStringLiteral("child"));
    int renamed = 0;
    const Result<Edit> e = model.edit(L("Переименовать все вещи"), [&](Writer &) -> Result<Id> {
        for (const Term &t : model.terms()) {
            if (!t.name.startsWith(L("Вещь-")))
                continue;
            if (Result<Edit> r = model.renameTerm(t.id, L("Предмет-") + t.name.mid(5)); !r)
                return Error{r.error()};
            if (++renamed == ThingCount / 2) {
                std::printf("half\n");
                std::fflush(stdout);
            }
        }
        return Id(0);
    });
    return e ? 0 : 1;
}

} // namespace

class TestConcurrency final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void undoRefusedWhenAnotherProgramChangedTheRow();
    void redoRefusedWhenAnotherProgramChangedTheRow();
    void undoOfUntouchedRowsStillWorks();
    void waitingWriterSaysSo();
    void killedLoadIsAllOrNothing();
    void killedBulkEditIsAllOrNothing();

private:
    // Runs a child until killed after the delay (or until it ends): true when killed.
    static bool runAndKill(QProcess &child, int delayMs, const QByteArray &startedLine = {});
    void checkConsistent(const QString &path, int expectedThings, const QString &like);
};

void TestConcurrency::undoRefusedWhenAnotherProgramChangedTheRow()
{
    RenamedOnce r;
    test::Fixture &f = r.f;
    const Id shkaf = r.shkaf;
    const std::optional<Edit> &mine = r.edit;
    // A second program renames the same term after this one did.
    OtherProgram other(f.path, L("Иван"));
    QVERIFY(other.model->renameTerm(shkaf, L("Шкаф-Книжный")));

    const QString before = test::snapshot(*f.db);
    const Status undone = f.model->undo(*mine);
    QVERIFY(!undone);
    // What was refused, which row, who changed it, and that nothing was done.
    QVERIFY2(undone.error().contains(L("cannot undo")), qPrintable(undone.error()));
    QVERIFY2(undone.error().contains(L("Terms")), qPrintable(undone.error()));
    QVERIFY2(undone.error().contains(L("Иван")), qPrintable(undone.error()));
    QVERIFY2(undone.error().contains(L("nothing was changed")), qPrintable(undone.error()));
    QCOMPARE(test::snapshot(*f.db), before);
    QCOMPARE(f.model->term(shkaf)->name, L("Шкаф-Книжный"));
    QVERIFY(!f.db->inTransaction());
}

void TestConcurrency::redoRefusedWhenAnotherProgramChangedTheRow()
{
    RenamedOnce r;
    test::Fixture &f = r.f;
    const std::optional<Edit> &mine = r.edit;
    QVERIFY(f.model->undo(*mine));
    OtherProgram other(f.path, L("Иван"));
    QVERIFY(other.model->deleteTerm(r.shkaf));

    const QString before = test::snapshot(*f.db);
    const Status redone = f.model->redo(*mine);
    QVERIFY(!redone);
    QVERIFY2(redone.error().contains(L("cannot redo")), qPrintable(redone.error()));
    QCOMPARE(test::snapshot(*f.db), before);
}

void TestConcurrency::undoOfUntouchedRowsStillWorks()
{
    // The check compares values as SQLite hands them back: an edit of this
    // program's own, with nobody else in between, always undoes and redoes.
    test::Fixture f;
    QVERIFY(f.load(L("Термы:\n  Шкаф это Терм\n  Стол это Терм\n")));
    const Id shkaf = f.model->termId(L("Шкаф")).value();
    const Id stol = f.model->termId(L("Стол")).value();
    const Result<Edit> mine = f.model->renameTerm(shkaf, L("Шкаф-Платяной"));
    QVERIFY(mine);

    OtherProgram other(f.path, L("Иван"));
    QVERIFY(other.model->describeTerm(stol, L("рабочий")));

    QVERIFY(f.model->undo(*mine));
    QCOMPARE(f.model->term(shkaf)->name, L("Шкаф"));
    QCOMPARE(f.model->term(stol)->desc, L("рабочий"));
    QVERIFY(f.model->redo(*mine));
    QCOMPARE(f.model->term(shkaf)->name, L("Шкаф-Платяной"));
}

void TestConcurrency::waitingWriterSaysSo()
{
    test::Fixture f;
    QTemporaryDir dir;
    const QString text = dir.filePath(QStringLiteral("more.txt"));
    QFile file(text);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(L("Термы:\n  Шкаф это Терм\n").toUtf8());
    file.close();

    // This connection holds the write lock while sema-cli wants to load.
    QVERIFY(f.db->begin());
    QProcess cli;
    cli.start(QStringLiteral(SEMA_CLI), {QStringLiteral("load"), f.path, text});
    QVERIFY(cli.waitForStarted());
    QString said;
    // The notice comes as the wait begins; sema-cli may be slow to start (ASan).
    QTRY_VERIFY_WITH_TIMEOUT(
        (said += QString::fromUtf8(cli.readAllStandardError())).contains(L("waiting")), 30000);
    QCOMPARE(cli.state(), QProcess::Running);
    QVERIFY(f.db->commit());
    QVERIFY(cli.waitForFinished(30000));
    QCOMPARE(cli.exitCode(), 0);
    QVERIFY(f.model->termId(L("Шкаф")));
}

bool TestConcurrency::runAndKill(QProcess &child, int delayMs, const QByteArray &startedLine)
{
    if (!child.waitForStarted())
        qFatal("cannot start %s", qPrintable(child.program()));
    if (!startedLine.isEmpty()) {
        while (!child.canReadLine() && child.state() == QProcess::Running)
            child.waitForReadyRead(100);
        if (child.readLine().trimmed() != startedLine)
            qFatal("the child did not start its edit");
    }
    if (child.waitForFinished(delayMs))
        return false;
    child.kill(); // SIGKILL: no handler, no cleanup, as a crash or a power cut would
    child.waitForFinished();
    return true;
}

void TestConcurrency::checkConsistent(const QString &path, int expectedThings, const QString &like)
{
    QCOMPARE(integrity(path), QStringLiteral("ok"));
    QString out, err;
    QCOMPARE(test::runCli({QStringLiteral("check"), path}, &out, &err), 0);
    const int things = countNames(path, like);
    QVERIFY2(
        things == 0 || things == expectedThings,
        qPrintable(
            QStringLiteral("%1 of %2 rows: a half-done write").arg(things).arg(expectedThings)));
}

void TestConcurrency::killedLoadIsAllOrNothing()
{
    QTemporaryDir dir;
    const QString text = dir.filePath(QStringLiteral("things.txt"));
    QFile file(text);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(thingsText().toUtf8());
    file.close();
    const QString empty = dir.filePath(QStringLiteral("empty.db"));
    QCOMPARE(test::runCli({QStringLiteral("init"), empty}), 0);

    // How long a whole load takes here, to kill it at points all through it,
    // the final commit included.
    const QString whole = dir.filePath(QStringLiteral("whole.db"));
    QVERIFY(QFile::copy(empty, whole));
    QElapsedTimer clock;
    clock.start();
    QCOMPARE(test::runCli({QStringLiteral("load"), whole, text}), 0);
    const int fullMs = int(clock.elapsed());
    QCOMPARE(countNames(whole, L("Вещь-%")), ThingCount);

    int killed = 0;
    for (const double at : {0.2, 0.5, 0.8, 0.9, 0.95, 0.99}) {
        const QString path = dir.filePath(QStringLiteral("load-%1.db").arg(at));
        QVERIFY(QFile::copy(empty, path));
        QProcess cli;
        cli.start(QStringLiteral(SEMA_CLI), {QStringLiteral("load"), path, text});
        killed += runAndKill(cli, int(fullMs * at));
        checkConsistent(path, ThingCount, L("Вещь-%"));
    }
    QVERIFY2(killed > 0, "every load finished before it could be killed");
}

void TestConcurrency::killedBulkEditIsAllOrNothing()
{
    QTemporaryDir dir;
    const QString base = dir.filePath(QStringLiteral("base.db"));
    {
        test::Fixture f;
        QVERIFY(f.load(thingsText()));
        QVERIFY(f.db->backupTo(base));
    }
    const auto child = [&](const QString &path) {
        auto *p = new QProcess;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("SEMA_TEST_RENAME_ALL"), path);
        p->setProcessEnvironment(env);
        p->start(QCoreApplication::applicationFilePath(), {});
        return std::unique_ptr<QProcess>(p);
    };

    const QString whole = dir.filePath(QStringLiteral("whole.db"));
    QVERIFY(QFile::copy(base, whole));
    QElapsedTimer clock;
    clock.start();
    auto first = child(whole);
    QVERIFY(first->waitForFinished(120000));
    QCOMPARE(first->exitCode(), 0);
    const int fullMs = int(clock.elapsed());
    QCOMPARE(countNames(whole, L("Предмет-%")), ThingCount);

    // Killed from half-way through the renames (so surely inside the
    // transaction, with rows already written) to about its commit.
    for (const double at : {0.5, 0.7, 0.85, 0.95, 0.99}) {
        const QString path = dir.filePath(QStringLiteral("edit-%1.db").arg(at));
        QVERIFY(QFile::copy(base, path));
        auto p = child(path);
        const bool killed = runAndKill(*p, int(fullMs * (at - 0.5)), "half");
        checkConsistent(path, ThingCount, L("Предмет-%"));
        // The names not renamed are all still there when the edit is not.
        const int renamed = countNames(path, L("Предмет-%"));
        QCOMPARE(countNames(path, L("Вещь-%")), ThingCount - renamed);
        if (at == 0.5)
            QVERIFY2(killed && renamed == 0, "killed half-way, the edit must be all undone");
    }
}

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    if (const QString path = qEnvironmentVariable("SEMA_TEST_RENAME_ALL"); !path.isEmpty())
        return renameEverythingInOneEdit(path);
    TestConcurrency test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_concurrency.moc"
