// The Problems dock over a real model, offscreen: the full check on a worker
// thread, incremental updates after edits and undos (rows, not resets), the
// filters, activation, cancelling and destroying mid-check, and a screenshot.
#include "check/checker.h"
#include "model/model.h"
#include "notation/loader.h"
#include "problemsdock.h"
#include "problemsmodel.h"
#include "store/database.h"
#include "threads.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QTreeView>

#include <memory>

using namespace sema;
using namespace sema::ui;
using check::Severity;

namespace {

QString L(const char *s)
{
    return QString::fromUtf8(s);
}

constexpr int CheckTimeoutMs = 20000;

QList<check::Diagnostic> rowsOf(const ProblemsModel &m)
{
    QList<check::Diagnostic> out;
    for (int r = 0; r < m.rowCount(); ++r)
        out << m.diagnostic(m.index(r, 0));
    return out;
}

QStringList column(const QAbstractItemModel *m, int col, int role = Qt::DisplayRole)
{
    QStringList out;
    for (int r = 0; r < m->rowCount(); ++r)
        out << m->index(r, col).data(role).toString();
    return out;
}

int checkThreads()
{
    return sematest::threadsNamed("sema-check");
}

} // namespace

class TestProblems final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();
    void cleanup();

    void fullCheckOfSample();
    void editAndUndoUpdateRows();
    void renameShowsNewName();
    void elementColumn();
    void filters();
    void activation();
    void clearAndDestroyWhileChecking();
    void cancel();
    void editDuringFullCheckRestarts();
    void badFileIsAnError();
    void modelTester();
    void screenshot();

private:
    void check(); // a full check, waited for
    QList<check::Diagnostic> fullCheckNow() const;
    Edit removeSuperclass(const char *child, const char *parent);
    void undo(const Edit &edit);

    QTemporaryDir m_dir;
    QString m_path;
    std::unique_ptr<Database> m_db;
    std::unique_ptr<Model> m_model;
    std::unique_ptr<ProblemsWidget> m_widget;
    QList<check::Diagnostic> m_baseline; // the sample's, checked on this thread
};

void TestProblems::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_path = m_dir.filePath(QStringLiteral("apartment.db"));
    {
        Result<std::unique_ptr<Database>> db = Database::create(m_path, QStringLiteral("test"));
        QVERIFY2(db.ok(), qPrintable(db.error()));
        Model model(*db.value(), QStringLiteral("test"));
        const QString data = QStringLiteral(SEMA_PAPER_DATA_DIR);
        for (const char *file :
             {"vocabulary.txt", "classification.txt", "facts.txt", "inheritance_type.txt",
              "action_door_to_position.txt", "event_door_closed.txt", "plan_room_a_to_b.txt"}) {
            Result<notation::LoadReport> r =
                notation::loadFile(model, data + QLatin1Char('/') + QLatin1String(file));
            QVERIFY2(r.ok(), qPrintable(r.error()));
        }
    }
    Result<std::unique_ptr<Database>> db = Database::open(m_path, Database::Mode::ReadWrite);
    QVERIFY2(db.ok(), qPrintable(db.error()));
    m_db = std::move(db).value();
    m_model = std::make_unique<Model>(*m_db, QStringLiteral("test"));
    // The sample has no errors, and warnings the paper's own text causes (the
    // vocabulary's minimal volumes, preconditions no group states, an Event
    // without a probability): tst_check checks what they are; here the dock
    // must show the same as a check run on this thread.
    m_baseline = fullCheckNow();
    QVERIFY(!m_baseline.isEmpty());
    for (const check::Diagnostic &d : std::as_const(m_baseline))
        QCOMPARE(check::info(d.check).severity, Severity::Warning);
}

void TestProblems::init()
{
    m_widget = std::make_unique<ProblemsWidget>();
    m_widget->resize(1000, 320);
    m_widget->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_widget.get()));
}

void TestProblems::cleanup()
{
    m_widget.reset();
    // QThread::wait() returns when the run is over; the native thread is
    // detached and may take a moment more to leave /proc.
    QTRY_COMPARE_WITH_TIMEOUT(checkThreads(), 0, 2000);
}

void TestProblems::check()
{
    QSignalSpy finished(m_widget.get(), &ProblemsWidget::fullCheckFinished);
    m_widget->startFullCheck(m_path);
    QVERIFY(m_widget->isChecking());
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 1, CheckTimeoutMs);
    QCOMPARE(finished.first().first().toBool(), true);
    QVERIFY(!m_widget->isChecking());
    QVERIFY(!m_widget->progressBar()->isVisible());
}

QList<check::Diagnostic> TestProblems::fullCheckNow() const
{
    Result<check::Checker> c = check::Checker::run(*m_db);
    return c.ok() ? c->diagnostics() : QList<check::Diagnostic>{};
}

Edit TestProblems::removeSuperclass(const char *child, const char *parent)
{
    const std::optional<Id> c = m_model->termId(L(child)), p = m_model->termId(L(parent));
    if (!c || !p)
        return {};
    Result<Edit> e = m_model->removeSuperclass(*c, *p);
    if (!e) {
        qWarning("%s", qPrintable(e.error()));
        return {};
    }
    return e.value();
}

void TestProblems::undo(const Edit &edit)
{
    const Status s = m_model->undo(edit);
    QVERIFY2(s.ok(), qPrintable(s.error()));
    m_widget->applyEdit(edit.changes, false);
}

void TestProblems::fullCheckOfSample()
{
    QSignalSpy counts(m_widget.get(), &ProblemsWidget::countsChanged);
    check();
    ProblemsModel *m = m_widget->model();
    QVERIFY(m->checker());
    const int warnings = int(m_baseline.size());
    QCOMPARE(rowsOf(*m), m_baseline);
    QCOMPARE(m->count(Severity::Error), 0);
    QCOMPARE(m->count(Severity::Warning), warnings);
    const int never = int(
        column(m, 0, ProblemsModel::CheckIdRole).indexOf(QStringLiteral("rule.never-applicable")));
    QVERIFY(never >= 0);
    QCOMPARE(m->index(never, 0).data(ProblemsModel::KindRole).toInt(), int(check::Kind::Rule));
    QCOMPARE(m->index(never, 0).data(ProblemsModel::SeverityRole).toInt(), int(Severity::Warning));
    const QString where = m->index(never, ProblemsModel::ElementColumn).data().toString();
    QVERIFY2(where.startsWith(L("Rule «")) && where.contains(QStringLiteral("», precondition ")),
             qPrintable(where));
    QVERIFY(!m->index(never, ProblemsModel::FixColumn).data().toString().isEmpty());
    const QString tip = m->index(never, 0).data(Qt::ToolTipRole).toString();
    QVERIFY2(tip.contains(QStringLiteral("Check: rule.never-applicable")), qPrintable(tip));
    QVERIFY(tip.contains(QStringLiteral("Fix: ")));
    QCOMPARE(m_widget->errorsButton()->text(), QStringLiteral("Errors (0)"));
    QCOMPARE(m_widget->warningsButton()->text(), QStringLiteral("Warnings (%1)").arg(warnings));
    QVERIFY(!counts.isEmpty());
    QCOMPARE(counts.last(), (QVariantList{0, warnings}));
}

void TestProblems::editAndUndoUpdateRows()
{
    check();
    ProblemsModel *m = m_widget->model();
    QTreeView *view = m_widget->view();
    // The warning is selected; an edit that adds rows around it keeps it selected.
    view->setCurrentIndex(m_widget->proxy()->index(0, 0));
    const check::Diagnostic warning =
        m->diagnostic(m_widget->proxy()->mapToSource(view->currentIndex()));
    QSignalSpy resets(m, &QAbstractItemModel::modelReset);
    QSignalSpy inserted(m, &QAbstractItemModel::rowsInserted);
    QSignalSpy removed(m, &QAbstractItemModel::rowsRemoved);
    QSignalSpy counts(m_widget.get(), &ProblemsWidget::countsChanged);

    // Кабинет loses its only superclass: the props that place things in it, or
    // give it a length, no longer fit their slots.
    const Edit edit = removeSuperclass("Кабинет", "Комната");
    QVERIFY(!edit.changes.isEmpty());
    m_widget->applyEdit(edit.changes, true);
    QCOMPARE(resets.size(), 0);
    QVERIFY(!inserted.isEmpty());
    QVERIFY(m->count(Severity::Error) > 0);
    QCOMPARE(rowsOf(*m), fullCheckNow());
    const QStringList messages = column(m, ProblemsModel::ProblemColumn);
    const QStringList ids = column(m, 0, ProblemsModel::CheckIdRole);
    const qsizetype slotType = ids.indexOf(QStringLiteral("prop.slot-type"));
    QVERIFY2(slotType >= 0, qPrintable(ids.join(QLatin1Char(' '))));
    QVERIFY2(messages[slotType].contains(L("«Кабинет»")), qPrintable(messages[slotType]));
    QCOMPARE(m->index(int(slotType), 0).data(ProblemsModel::SeverityRole).toInt(),
             int(Severity::Error));
    QCOMPARE(m_widget->errorsButton()->text(),
             QStringLiteral("Errors (%1)").arg(m->count(Severity::Error)));
    QCOMPARE(counts.last(), (QVariantList{m->count(Severity::Error), m->count(Severity::Warning)}));
    QCOMPARE(m->diagnostic(m_widget->proxy()->mapToSource(view->currentIndex())), warning);

    undo(edit);
    QCOMPARE(resets.size(), 0);
    QVERIFY(!removed.isEmpty());
    QCOMPARE(rowsOf(*m), m_baseline);
    QCOMPARE(m->count(Severity::Error), 0);
    QCOMPARE(m->count(Severity::Warning), int(m_baseline.size()));
    QCOMPARE(m_widget->errorsButton()->text(), QStringLiteral("Errors (0)"));
    QCOMPARE(counts.last(), (QVariantList{0, int(m_baseline.size())}));
    QCOMPARE(m->diagnostic(m_widget->proxy()->mapToSource(view->currentIndex())), warning);
    QCOMPARE(rowsOf(*m), fullCheckNow());
}

void TestProblems::renameShowsNewName()
{
    check();
    ProblemsModel *m = m_widget->model();
    const Edit cut = removeSuperclass("Кабинет", "Комната");
    m_widget->applyEdit(cut.changes, true);
    Result<Edit> rename = m_model->renameTerm(*m_model->termId(L("Кабинет")), L("Кабинет-Б"));
    QVERIFY2(rename.ok(), qPrintable(rename.error()));
    QSignalSpy changed(m, &QAbstractItemModel::dataChanged);
    m_widget->applyEdit(rename->changes, true);
    QVERIFY(!changed.isEmpty());
    const QString all = column(m, ProblemsModel::ProblemColumn).join(QLatin1Char('\n'));
    QVERIFY2(all.contains(L("«Кабинет-Б»")), qPrintable(all));
    QVERIFY(!all.contains(L("«Кабинет»")));
    QVERIFY(
        column(m, ProblemsModel::ElementColumn).join(QLatin1Char('\n')).contains(L("Кабинет-Б")));
    undo(rename.value());
    QVERIFY(
        column(m, ProblemsModel::ProblemColumn).join(QLatin1Char('\n')).contains(L("«Кабинет»")));
    undo(cut);
    QCOMPARE(rowsOf(*m), m_baseline);
}

// The Element column names an element as the editor does: its kind as a word and
// its name, then the part of it; never the table and ID the checker's location has.
void TestProblems::elementColumn()
{
    check();
    const Edit edit = removeSuperclass("Кабинет", "Комната");
    m_widget->applyEdit(edit.changes, true);
    ProblemsModel *m = m_widget->model();
    const check::Checker *c = m->checker();
    QVERIFY(c);
    const QStringList where = column(m, ProblemsModel::ElementColumn);
    const QStringList tips = column(m, ProblemsModel::ProblemColumn, Qt::ToolTipRole);
    const QStringList ids = column(m, 0, ProblemsModel::CheckIdRole);
    const QStringList tables{L("Terms "), L("Predicates "), L("Props "), L("Groups "),
                             L("Rules "), L("Scripts "),    L("Tasks "), L("Model ")};
    bool term = false, ruleField = false, statement = false, prop = false;
    for (int r = 0; r < m->rowCount(); ++r) {
        const check::Diagnostic d = m->at(r);
        const QString &text = where[r];
        QVERIFY2(!text.isEmpty(), qPrintable(ids[r]));
        for (const QString &table : tables) {
            QVERIFY2(!text.contains(table), qPrintable(text));
            QVERIFY2(!tips[r].contains(L("Element: ") + table), qPrintable(tips[r]));
        }
        QVERIFY2(tips[r].contains(L("Element: ") + text), qPrintable(tips[r]));
        const QString name = c->elementName(d.element);
        // An element with a name is shown by it, never by its ID: "Rule «…»", then the part.
        static const QHash<check::Kind, QString> words{
            {check::Kind::Term, L("Term")},     {check::Kind::Predicate, L("Predicate")},
            {check::Kind::Group, L("Group")},   {check::Kind::Rule, L("Rule")},
            {check::Kind::Script, L("Script")}, {check::Kind::Task, L("Task")}};
        if (!name.isEmpty() && words.contains(d.element.kind)) {
            const QString place = words[d.element.kind] + L(" «") + name + L("»");
            QVERIFY2(text == place || text.startsWith(place + L(", ")), qPrintable(text));
        }
        switch (d.element.kind) {
        case check::Kind::Term:
            QVERIFY2(!name.isEmpty(), qPrintable(text));
            if (d.field.part == check::Part::Whole) {
                QCOMPARE(text, L("Term «%1»").arg(name));
                term = true;
            }
            break;
        case check::Kind::Rule:
            QVERIFY2(text.startsWith(L("Rule «%1»").arg(name)), qPrintable(text));
            if (d.field.part == check::Part::Probability) {
                QCOMPARE(text, L("Rule «%1», probability").arg(name));
                ruleField = true;
            } else if (d.field.part == check::Part::Statement && d.field.index == 1) {
                QCOMPARE(text, L("Rule «%1», precondition %2").arg(name).arg(d.field.sub));
                statement = true;
            }
            break;
        case check::Kind::Prop:
            // A prop's text is its name: "Prop НАХОДИТСЯ-В(Стол, Кабинет), slot 2".
            QVERIFY2(text.startsWith(L("Prop %1").arg(name)), qPrintable(text));
            if (d.field.part == check::Part::Slot) {
                QCOMPARE(text, L("Prop %1, slot %2").arg(name).arg(d.field.index));
                prop = true;
            }
            break;
        case check::Kind::Group:
            QVERIFY2(text.startsWith(name.isEmpty() ? L("Group #%1").arg(d.element.id)
                                                    : L("Group «%1»").arg(name)),
                     qPrintable(text));
            break;
        default:
            break;
        }
    }
    QVERIFY2(term && ruleField && statement && prop, qPrintable(where.join(QLatin1Char('\n'))));
    // Filtering by kind keeps the words: every row the Terms filter shows says "Term".
    QComboBox *kind = m_widget->kindCombo();
    QCOMPARE(kind->itemText(kind->findData(int(check::Kind::Term))), L("Terms"));
    kind->setCurrentIndex(kind->findData(int(check::Kind::Term)));
    QSortFilterProxyModel *proxy = m_widget->proxy();
    QVERIFY(proxy->rowCount() > 0);
    for (const QString &text : column(proxy, ProblemsModel::ElementColumn))
        QVERIFY2(text.startsWith(L("Term «")), qPrintable(text));
    kind->setCurrentIndex(0);
    undo(edit);
}

void TestProblems::filters()
{
    check();
    const Edit edit = removeSuperclass("Кабинет", "Комната");
    m_widget->applyEdit(edit.changes, true);
    ProblemsModel *m = m_widget->model();
    QSortFilterProxyModel *proxy = m_widget->proxy();
    const int errors = m->count(Severity::Error), warnings = m->count(Severity::Warning);
    QCOMPARE(proxy->rowCount(), errors + warnings);
    // Sorted by the Problem column: errors first.
    QCOMPARE(proxy->index(0, 0).data(ProblemsModel::SeverityRole).toInt(), int(Severity::Error));

    m_widget->errorsButton()->click();
    QVERIFY(!m_widget->errorsButton()->isChecked());
    QCOMPARE(proxy->rowCount(), warnings);
    m_widget->warningsButton()->click();
    QCOMPARE(proxy->rowCount(), 0);
    m_widget->errorsButton()->click();
    QCOMPARE(proxy->rowCount(), errors);
    m_widget->warningsButton()->click();

    const QStringList kinds = column(m, 0, ProblemsModel::KindRole);
    const QStringList ids = column(m, 0, ProblemsModel::CheckIdRole);
    QComboBox *kind = m_widget->kindCombo();
    kind->setCurrentIndex(kind->findData(int(check::Kind::Rule)));
    QVERIFY(proxy->rowCount() > 0);
    QCOMPARE(proxy->rowCount(), kinds.count(QString::number(int(check::Kind::Rule))));
    for (int r = 0; r < proxy->rowCount(); ++r)
        QVERIFY(proxy->index(r, 0)
                    .data(ProblemsModel::CheckIdRole)
                    .toString()
                    .startsWith(QStringLiteral("rule.")));
    kind->setCurrentIndex(kind->findData(int(check::Kind::Prop)));
    QVERIFY(proxy->rowCount() > 0);
    for (int r = 0; r < proxy->rowCount(); ++r)
        QCOMPARE(proxy->index(r, 0).data(ProblemsModel::KindRole).toInt(), int(check::Kind::Prop));
    kind->setCurrentIndex(kind->findData(int(check::Kind::Script)));
    QCOMPARE(proxy->rowCount(), 0);
    kind->setCurrentIndex(0);
    QCOMPARE(proxy->rowCount(), errors + warnings);

    // Text, in any case, Cyrillic included: message, element, fix or check id.
    int withName = 0;
    for (const QString &text : column(m, 0, ProblemsModel::SearchTextRole))
        withName += text.contains(L("Кабинет"));
    QVERIFY(withName > 0 && withName < errors + warnings);
    m_widget->filterEdit()->setText(L("кабинет"));
    QCOMPARE(proxy->rowCount(), withName);
    m_widget->filterEdit()->setText(L("КАБИНЕТ"));
    QCOMPARE(proxy->rowCount(), withName);
    m_widget->filterEdit()->setText(QStringLiteral("RULE.NEVER"));
    QCOMPARE(proxy->rowCount(), ids.count(QStringLiteral("rule.never-applicable")));
    m_widget->filterEdit()->clear();
    QCOMPARE(proxy->rowCount(), errors + warnings);

    // A filter survives edits: the undo removes rows behind it.
    m_widget->errorsButton()->click();
    undo(edit);
    QCOMPARE(proxy->rowCount(), int(m_baseline.size()));
    m_widget->errorsButton()->click();
    QCOMPARE(proxy->rowCount(), int(m_baseline.size()));
}

void TestProblems::activation()
{
    check();
    QSignalSpy activated(m_widget.get(), &ProblemsWidget::problemActivated);
    QTreeView *view = m_widget->view();
    // The last row: a rule's precondition (sorted by severity and check).
    QSortFilterProxyModel *proxy = m_widget->proxy();
    const QModelIndex row = proxy->index(proxy->rowCount() - 1, ProblemsModel::ElementColumn);
    view->scrollTo(row);
    const check::Diagnostic d = m_widget->model()->diagnostic(proxy->mapToSource(row));
    QCOMPARE(d.element.kind, check::Kind::Rule);
    QVERIFY(d.element.id != 0);
    const QPoint at = view->visualRect(row).center();
    // QTest's double-click on a widget is the DblClick event alone: a real one follows a press.
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at);
    QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, at);
    QTRY_COMPARE(activated.size(), 1);
    QCOMPARE(activated.first().at(0).value<check::ElementRef>(), d.element);
    QCOMPARE(activated.first().at(1).value<check::Field>(), d.field);
    QCOMPARE(m_widget->model()->checker()->elementName(d.element).isEmpty(), false);

    view->setFocus();
    view->setCurrentIndex(row);
    QTest::keyClick(view, Qt::Key_Return);
    QCOMPARE(activated.size(), 2);
    QCOMPARE(activated.last().at(0).value<check::ElementRef>(), d.element);
}

void TestProblems::clearAndDestroyWhileChecking()
{
    check();
    QVERIFY(m_widget->model()->rowCount() > 0);
    QSignalSpy finished(m_widget.get(), &ProblemsWidget::fullCheckFinished);
    m_widget->startFullCheck(m_path);
    QVERIFY(m_widget->isChecking());
    m_widget->clear();
    QVERIFY(!m_widget->isChecking());
    QCOMPARE(m_widget->workerCount(), 0); // joined, not left to stop on its own
    QCOMPARE(m_widget->model()->rowCount(), 0);
    QVERIFY(!m_widget->model()->checker());
    QCOMPARE(m_widget->errorsButton()->text(), QStringLiteral("Errors (0)"));
    QCOMPARE(m_widget->warningsButton()->text(), QStringLiteral("Warnings (0)"));
    // What the cancelled worker posted before it stopped is dropped.
    QTest::qWait(50);
    QCOMPARE(m_widget->model()->rowCount(), 0);
    QCOMPARE(finished.size(), 0);

    // Destroyed at once, again and again, at different points of a check.
    for (int i = 0; i < 20; ++i) {
        auto w = std::make_unique<ProblemsWidget>();
        w->startFullCheck(m_path);
        if (i % 2)
            QTest::qWait(i);
        w.reset();
    }
    // A restart leaves the cancelled run behind until it stops; destroying joins it too.
    auto w = std::make_unique<ProblemsWidget>();
    w->startFullCheck(m_path);
    w->startFullCheck(m_path);
    w->startFullCheck(m_path);
    QVERIFY(w->workerCount() >= 1);
    w.reset();
}

void TestProblems::cancel()
{
    QSignalSpy finished(m_widget.get(), &ProblemsWidget::fullCheckFinished);
    m_widget->startFullCheck(m_path);
    QVERIFY(m_widget->progressBar()->isVisible());
    m_widget->cancelFullCheck();
    QVERIFY(!m_widget->isChecking());
    QVERIFY(!m_widget->progressBar()->isVisible());
    QCOMPARE(finished.size(), 1);
    QCOMPARE(finished.first().first().toBool(), false);
    QVERIFY(m_widget->messageLabel()->isVisible());
    QVERIFY(m_widget->workerCount() > 0);
    QTRY_COMPARE(m_widget->workerCount(), 0); // it stops at its next progress call, is joined
    // (by name: a thread only has it once it runs, so count once it is joined)
    QTRY_COMPARE(checkThreads(), 0);
    QCOMPARE(m_widget->model()->rowCount(), 0);
    check(); // and a check after a cancel works
    QCOMPARE(rowsOf(*m_widget->model()), m_baseline);
    QVERIFY(!m_widget->messageLabel()->isVisible());
}

void TestProblems::editDuringFullCheckRestarts()
{
    QSignalSpy finished(m_widget.get(), &ProblemsWidget::fullCheckFinished);
    m_widget->startFullCheck(m_path);
    QVERIFY(m_widget->isChecking());
    const Edit edit = removeSuperclass("Кабинет", "Комната");
    QVERIFY(!edit.changes.isEmpty());
    m_widget->applyEdit(edit.changes, true);
    QVERIFY(m_widget->isChecking()); // restarted
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 1, CheckTimeoutMs);
    QCOMPARE(finished.first().first().toBool(), true);
    QTest::qWait(20); // the first run's result, if it comes, must not replace this one
    ProblemsModel *m = m_widget->model();
    QVERIFY(m->count(Severity::Error) > 0);
    QVERIFY(column(m, 0, ProblemsModel::CheckIdRole).contains(QStringLiteral("prop.slot-type")));
    QCOMPARE(rowsOf(*m), fullCheckNow());
    QCOMPARE(finished.size(), 1);

    // An undo during a check restarts it again, and then the errors are gone.
    m_widget->startFullCheck(m_path); // same file: the list stays meanwhile
    QVERIFY(m->count(Severity::Error) > 0);
    undo(edit);
    QVERIFY(m_widget->isChecking());
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 2, CheckTimeoutMs);
    QCOMPARE(m->count(Severity::Error), 0);
    QCOMPARE(rowsOf(*m), m_baseline);
    QCOMPARE(m_widget->errorsButton()->text(), QStringLiteral("Errors (0)"));
}

void TestProblems::badFileIsAnError()
{
    const QString bogus = m_dir.filePath(QStringLiteral("missing.db"));
    QSignalSpy finished(m_widget.get(), &ProblemsWidget::fullCheckFinished);
    m_widget->startFullCheck(bogus);
    QTRY_COMPARE_WITH_TIMEOUT(finished.size(), 1, CheckTimeoutMs);
    QCOMPARE(finished.first().first().toBool(), false);
    QVERIFY(m_widget->messageLabel()->isVisible());
    QVERIFY2(m_widget->messageLabel()->text().startsWith(
                 QStringLiteral("The model could not be checked: ")),
             qPrintable(m_widget->messageLabel()->text()));
    QCOMPARE(m_widget->model()->rowCount(), 0);
}

void TestProblems::modelTester()
{
    QAbstractItemModelTester sourceTester(m_widget->model(),
                                          QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester proxyTester(m_widget->proxy(),
                                         QAbstractItemModelTester::FailureReportingMode::QtTest);
    check();
    const Edit cut = removeSuperclass("Кабинет", "Комната");
    m_widget->applyEdit(cut.changes, true);
    m_widget->view()->sortByColumn(ProblemsModel::FixColumn, Qt::DescendingOrder);
    m_widget->filterEdit()->setText(L("слот"));
    m_widget->filterEdit()->setText(QStringLiteral("slot"));
    m_widget->kindCombo()->setCurrentIndex(m_widget->kindCombo()->findData(int(check::Kind::Prop)));
    undo(cut);
    m_widget->kindCombo()->setCurrentIndex(0);
    m_widget->filterEdit()->clear();
    m_widget->view()->sortByColumn(ProblemsModel::ElementColumn, Qt::AscendingOrder);
    m_widget->applyEdit(cut.changes, false); // an empty delta on an unchanged model
    m_widget->clear();
    check();
}

void TestProblems::screenshot()
{
    check();
    const Edit edit = removeSuperclass("Кабинет", "Комната");
    m_widget->applyEdit(edit.changes, true);
    m_widget->resize(1000, 320);
    m_widget->view()->setCurrentIndex(m_widget->proxy()->index(1, 0));
    QApplication::processEvents();
    const QString dir = QStringLiteral(SEMA_SCREENSHOT_DIR);
    const QString file = dir + QStringLiteral("/problems.png");
    QVERIFY2(m_widget->grab().save(file), qPrintable(file));
    qInfo("screenshot: %s", qPrintable(file));

    // While a check runs: the progress bar and Cancel (the list from before stays).
    m_widget->startFullCheck(m_path);
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    const QString checking = dir + QStringLiteral("/problems_checking.png");
    QVERIFY2(m_widget->grab().save(checking), qPrintable(checking));
    undo(edit);
    QTRY_VERIFY_WITH_TIMEOUT(!m_widget->isChecking(), CheckTimeoutMs);
    QCOMPARE(rowsOf(*m_widget->model()), m_baseline);
}

QTEST_MAIN(TestProblems)
#include "tst_problems.moc"
