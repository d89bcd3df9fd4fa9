// sema-bench-gui: the editor's window on a large model (docs/performance.md).
//   sema-bench-gui --db MODEL.db [--repeat 5] [--edits 5] [--filter TEXT ...] [--seed 1]
//                  [--only filter,select,edit,validity,picker,parts,pieces]
// Drives a MainWindow on the offscreen platform (unless QT_QPA_PLATFORM says otherwise)
// the way a user would, each step timed until the window has repainted:
//   open    MainWindow::loadFile, then until the navigator's tree has painted; the full
//           check then runs on its worker thread, and a 5 ms heartbeat on the GUI thread
//           says how long the GUI thread was blocked meanwhile;
//   filter  a term filter typed and applied (NavigatorPage::applyFilter), then cleared;
//   select  a term chosen in the navigator, until its form in the editor has painted;
//   edit    a rename through Document::perform, until the deferred refresh of the views
//           (MainWindow::refreshViews, a QTimer::singleShot(0)) has run and repainted;
//           then its undo the same way;
//   validity a validity set in the largest group's table, until the table has repainted
//           (the term tree is not read again), then its undo;
//   picker  the first focus of a TermPicker (every name, sorted), and an edit made while
//           it has the focus;
//   parts   the same edit, with each part of the refresh called in refreshViews' order and
//           timed alone (the deferred refresh then runs untimed);
//   pieces  what the refresh after a rename reads again (Document::invalidate drops those
//           caches), each on a fresh Document: the cost of one cache miss.
// Every step gives its wall time and the GUI thread's CPU time: on a busy machine the
// CPU time is the one to compare. The model is copied first: the given file is never edited.
#include "bench_util.h"
#include "classgraph.h"
#include "document.h"
#include "elementeditor.h"
#include "groupform.h"
#include "grouppropsmodel.h"
#include "machine.h"
#include "mainwindow.h"
#include "navigator.h"
#include "navigatorpage.h"
#include "notation/printer.h"
#include "notationpane.h"
#include "problemsdock.h"
#include "problemsmodel.h"
#include "rng.h"
#include "stats.h"
#include "store/database.h"
#include "summaryview.h"
#include "tableinspector.h"
#include "termform.h"
#include "termpicker.h"
#include "termtreemodel.h"
#include "util/text.h"

#include <QAbstractItemModel>
#include <QApplication>
#include <QCollator>
#include <QCommandLineParser>
#include <QCompleter>
#include <QElapsedTimer>
#include <QFile>
#include <QLineEdit>
#include <QLocale>
#include <QSet>
#include <QSettings>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeView>
#include <QUndoStack>
#include <QWindow>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <memory>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

using namespace sema;
using namespace sema::ui;
using sema::bench::ms;
using sema::bench::out;

namespace {

// Longer than any step takes at 100k terms: a step that takes longer ends the run.
constexpr double TimeoutMs = 600000;
constexpr double OpenTargetMs = 1000;
constexpr double FilterTargetMs = 100;

[[noreturn]] void fail(const QString &message)
{
    sema::bench::err() << "sema-bench-gui: " << message << Qt::endl;
    std::exit(1);
}

double peakRssMb()
{
    struct rusage ru = {};
    getrusage(RUSAGE_SELF, &ru);
    return double(ru.ru_maxrss) / 1024.0;
}

// CPU time of the calling thread: the GUI thread's own work, not the check's.
double threadCpuMs()
{
    timespec ts = {};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) / 1e6;
}

// Wall and GUI-thread CPU time since start().
class Clock
{
public:
    Clock() { start(); }
    void start()
    {
        m_wall.start();
        m_cpu = threadCpuMs();
    }
    double wall() const { return ms(m_wall); }
    double cpu() const { return threadCpuMs() - m_cpu; }

private:
    QElapsedTimer m_wall;
    double m_cpu = 0;
};

// The times of one step, run several times.
struct Series
{
    QList<double> wall, cpu;
    void add(const Clock &c)
    {
        wall << c.wall();
        cpu << c.cpu();
    }
    void add(double w, double c)
    {
        wall << w;
        cpu << c;
    }
};

QString fmt(double v)
{
    return QString::number(v, 'f', v < 10 ? 2 : v < 1000 ? 1 : 0);
}

// Runs the event loop until done() holds; false after timeoutMs. The loop blocks
// between events (it does not spin beside the check's thread), and a 1 ms tick wakes
// it, so a step is timed to within about a millisecond.
bool waitUntil(const std::function<bool()> &done, double timeoutMs = TimeoutMs)
{
    QElapsedTimer t;
    t.start();
    QTimer tick;
    tick.setTimerType(Qt::PreciseTimer);
    tick.start(1);
    while (!done()) {
        if (ms(t) > timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents);
    }
    return true;
}

// Remembers which of the widgets it watches received a paint event since reset().
class PaintProbe final : public QObject
{
public:
    void watch(QWidget *w) { w->installEventFilter(this); }
    void reset() { m_painted.clear(); }
    bool painted(const QObject *w) const { return m_painted.contains(w); }

protected:
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        if (event->type() == QEvent::Paint)
            m_painted.insert(watched);
        return false;
    }

private:
    QSet<const QObject *> m_painted;
};

// Posts a marker behind every event queued so far: when it has run, so has a
// QTimer::singleShot(0) queued before it (MainWindow's deferred refresh).
bool drainQueued()
{
    bool ran = false;
    QTimer::singleShot(0, qApp, [&ran] { ran = true; });
    return waitUntil([&] { return ran; });
}

// A 5 ms timer on the GUI thread: the gaps between its ticks are the times the
// thread was busy (an event loop that is free ticks every 5 ms).
class Heartbeat final : public QObject
{
public:
    Heartbeat()
    {
        m_timer.setTimerType(Qt::PreciseTimer);
        m_timer.setInterval(5);
        connect(&m_timer, &QTimer::timeout, this, [this] {
            const double now = ms(m_clock);
            m_ticks << now;
        });
    }
    void start()
    {
        m_ticks.clear();
        m_clock.start();
        m_ticks << 0.0;
        m_timer.start();
    }
    void stop() { m_timer.stop(); }
    double now() const { return ms(m_clock); }
    // The longest gap between two ticks; over100 counts the gaps over 100 ms.
    double longest(int *over100) const
    {
        double worst = 0;
        *over100 = 0;
        for (qsizetype i = 1; i < m_ticks.size(); ++i) {
            const double gap = m_ticks[i] - m_ticks[i - 1];
            worst = std::max(worst, gap);
            *over100 += gap > 100;
        }
        return worst;
    }
    // The gap around a moment (when the check's result was shown).
    double gapAround(double at) const
    {
        for (qsizetype i = 1; i < m_ticks.size(); ++i)
            if (m_ticks[i] >= at)
                return m_ticks[i] - m_ticks[i - 1];
        return 0;
    }

private:
    QTimer m_timer;
    QElapsedTimer m_clock;
    QList<double> m_ticks;
};

struct Row
{
    QString what;
    Series times;
    QString detail;
    double target = 0; // ms; 0: none
};

class Bench
{
public:
    Bench(QString model, int repeat, int edits, quint64 seed, QStringList filters, QStringList only)
        : m_model(std::move(model))
        , m_repeat(std::max(1, repeat))
        , m_edits(std::max(1, edits))
        , m_rng(seed)
        , m_filters(std::move(filters))
        , m_only(std::move(only))
    {}
    int run();

private:
    void readModel();
    void openWindow();
    void stageOpen();
    void stageFilter();
    void stageSelect();
    void stageEdit(const QString &what, bool pickerFocused);
    void stageValidity();
    void stagePicker();
    void stageParts();
    void stagePieces();
    void print() const;

    bool select(Id term);
    QWidget *treeViewport() const
    {
        return m_window->navigator()->page(Navigator::Terms)->view()->viewport();
    }
    TermForm *form() const { return m_window->editor()->termForm(); }
    // The rows the term tree lays out (those under expanded rows), and the expanded rows.
    QString treeExtent() const;
    // Waits until every widget given has painted since the probe's reset.
    bool painted(const QList<const QWidget *> &widgets)
    {
        return waitUntil([&] {
            return std::all_of(widgets.begin(), widgets.end(),
                               [&](const QWidget *w) { return m_probe.painted(w); });
        });
    }
    void
    add(const QString &what, const Series &times, const QString &detail = {}, double target = 0)
    {
        m_rows.push_back({what, times, detail, target});
    }

    const QString m_model;
    const int m_repeat;
    const int m_edits;
    bench::Rng m_rng;
    QStringList m_filters;
    const QStringList m_only; // the steps to run after open; empty: all
    QTemporaryDir m_dir;
    QString m_copy;
    QString m_machine, m_source;
    Stats m_stats;
    QList<std::pair<Id, QString>> m_leaves; // id, name
    QList<Id> m_types;
    std::unique_ptr<MainWindow> m_window;
    PaintProbe m_probe;
    QList<Row> m_rows;
    double m_rssAfterOpen = 0, m_rssBeforePieces = 0;
    int m_renames = 0;
};

int Bench::run()
{
    m_machine = bench::machine();
    m_source = bench::sourceState({QStringLiteral("core"), QStringLiteral("ui")});
    auto wanted = [&](const char *step) {
        return m_only.isEmpty() || m_only.contains(QLatin1String(step));
    };
    readModel();
    stageOpen();
    if (wanted("filter"))
        stageFilter();
    if (wanted("select"))
        stageSelect();
    if (wanted("edit"))
        stageEdit(QStringLiteral("edit: rename the term shown"), false);
    if (wanted("validity"))
        stageValidity();
    if (wanted("picker"))
        stagePicker();
    if (wanted("parts"))
        stageParts();
    m_rssBeforePieces = peakRssMb();
    if (wanted("pieces"))
        stagePieces();
    print();
    m_window.reset();
    return 0;
}

void Bench::readModel()
{
    m_copy = m_dir.filePath(QStringLiteral("bench-gui.db"));
    {
        auto source = Database::open(m_model, Database::Mode::ReadOnly);
        if (!source)
            fail(source.error());
        if (const Status s = source.value()->backupTo(m_copy); !s)
            fail(QStringLiteral("cannot copy the model: ") + s.error());
    }
    auto db = Database::open(m_copy, Database::Mode::ReadOnly);
    if (!db)
        fail(db.error());
    Model model(*db.value());
    m_stats = model.stats();
    QSqlQuery q(db.value()->sql());
    q.exec(L("SELECT ID, Name FROM Terms t WHERE Deleted = 0 AND ID > 1 AND NOT EXISTS "
             "(SELECT 1 FROM TermTypes WHERE TermTypeID = t.ID) ORDER BY ID"));
    while (q.next())
        m_leaves.push_back({q.value(0).toLongLong(), q.value(1).toString()});
    q.exec(L("SELECT DISTINCT TermTypeID FROM TermTypes WHERE TermTypeID > 1 ORDER BY 1"));
    while (q.next())
        m_types << q.value(0).toLongLong();
    if (m_leaves.isEmpty() || m_types.isEmpty())
        fail(QStringLiteral("the model needs leaf terms and type-terms"));
}

void Bench::openWindow()
{
    m_window.reset(); // joins the previous window's check thread
    m_window = std::make_unique<MainWindow>();
    m_window->resize(1280, 800);
    m_window->show();
    m_window->activateWindow();
    if (!waitUntil(
            [&] { return m_window->windowHandle() && m_window->windowHandle()->isExposed(); },
            10000))
        fail(QStringLiteral("the window was never exposed"));
    waitUntil([&] { return QApplication::activeWindow() == m_window.get(); }, 2000);
    drainQueued(); // the empty window's first paint
    m_probe.watch(treeViewport());
    m_probe.watch(form()->nameEdit());
}

// (1) Open: loadFile, the first paint of the navigator, then the background check.
void Bench::stageOpen()
{
    Series load, paint, total, check, stall, stallResult;
    int over100 = 0;
    for (int i = 0; i < m_repeat; ++i) {
        openWindow();
        m_probe.reset();
        Clock t;
        if (const Status s = m_window->loadFile(m_copy); !s)
            fail(QStringLiteral("loadFile: ") + s.error());
        load.add(t);
        if (!painted({treeViewport()}))
            fail(QStringLiteral("the navigator never painted after loadFile"));
        total.add(t);
        paint.add(total.wall.last() - load.wall.last(), total.cpu.last() - load.cpu.last());
        if (i == 0)
            m_rssAfterOpen = peakRssMb();

        // The full check, on its worker thread: the GUI thread should stay free.
        ProblemsWidget *problems = m_window->problems();
        Heartbeat beat;
        double shownAt = -1;
        QObject context;
        QObject::connect(problems, &ProblemsWidget::fullCheckFinished, &context,
                         [&](bool) { shownAt = beat.now(); });
        beat.start();
        // A small model's check can finish before the connection above: then it is shown.
        if (!problems->isChecking() && problems->model()->checker())
            shownAt = beat.now();
        const bool checked = waitUntil([&] {
            return !problems->isChecking() && problems->model()->checker() && shownAt >= 0;
        });
        // A few more ticks: the stall that showing the result caused ends with one.
        const double end = beat.now() + 30;
        waitUntil([&] { return beat.now() >= end; });
        beat.stop();
        if (!checked)
            fail(QStringLiteral("the full check never finished"));
        check.add(total.wall.last() + shownAt, 0);
        int o100 = 0;
        stall.add(beat.longest(&o100), 0);
        over100 = std::max(over100, o100);
        stallResult.add(beat.gapAround(shownAt), 0);
    }
    ProblemsModel *pm = m_window->problems()->model();
    add(QStringLiteral("open: MainWindow::loadFile()"), load);
    add(QStringLiteral("open: … then until the navigator has painted"), paint);
    add(QStringLiteral("**open: loadFile → navigator painted (total)**"), total,
        QStringLiteral("the full check starts on its thread meanwhile"), OpenTargetMs);
    add(QStringLiteral("open: … until the Problems dock shows the full check"), check,
        QStringLiteral("%1 errors, %2 warnings; from the start of loadFile")
            .arg(pm->count(check::Severity::Error))
            .arg(pm->count(check::Severity::Warning)));
    add(QStringLiteral("GUI thread while the check runs: longest stall"), stall,
        QStringLiteral("5 ms heartbeat; at most %1 stall(s) over 100 ms in one run").arg(over100));
    add(QStringLiteral("GUI thread: the stall when the check's result is shown"), stallResult,
        QStringLiteral("ProblemsModel::setChecker and the dock's first paint of it"));
}

// (2) Filter the terms: a rare name, a common fragment, Cyrillic lower case. Each run
// types a new text of its kind (a filter the tree has not loaded the paths of yet),
// unless --filter gives the texts.
void Bench::stageFilter()
{
    NavigatorPage *page = m_window->navigator()->page(Navigator::Terms);
    struct Kind
    {
        QString what;
        std::function<QString(int)> text;
    };
    // Generated names are Stem-N: a stem matches thousands of terms.
    auto stem = [&] {
        return m_leaves[m_rng.below(m_leaves.size())].second.section(QLatin1Char('-'), 0, 0);
    };
    QList<Kind> kinds;
    if (m_filters.isEmpty()) {
        kinds = {
            {QStringLiteral("a rare name (a whole name)"),
             [&](int) {
                 return m_leaves[m_rng.below(m_leaves.size())].second;
             }},
            {QStringLiteral("a common fragment (a stem)"),
             [&](int) {
                 return stem();
             }},
            {QStringLiteral("Cyrillic lower case (a stem's first 3 letters)"),
             [&](int) {
                 return stem().toLower().left(3);
             }},
        };
    } else {
        for (const QString &f : std::as_const(m_filters))
            kinds.push_back({QStringLiteral("“%1”").arg(f), [f](int) {
                                 return f;
                             }});
    }
    Series clears;
    for (const Kind &k : std::as_const(kinds)) {
        Series times;
        QStringList texts;
        QList<qsizetype> matches;
        for (int i = 0; i < m_repeat; ++i) {
            const QString text = k.text(i);
            m_probe.reset();
            Clock t;
            page->filterEdit()->setText(text);
            page->applyFilter();
            if (!painted({page->view()->viewport()}))
                fail(QStringLiteral("the tree never painted after the filter"));
            times.add(t);
            texts << text;
            matches << m_window->document()->termsMatching(text).size();

            m_probe.reset();
            t.start();
            page->filterEdit()->clear();
            page->applyFilter();
            if (!painted({page->view()->viewport()}))
                fail(QStringLiteral("the tree never painted after clearing the filter"));
            clears.add(t);
        }
        QStringList shown;
        for (qsizetype i = 0; i < texts.size(); ++i)
            shown << QStringLiteral("“%1” %2").arg(texts[i]).arg(matches[i]);
        add(QStringLiteral("**filter: ") + k.what + QStringLiteral("**"), times,
            QStringLiteral("setText + applyFilter + paint; text and matches: ") +
                shown.join(QStringLiteral(", ")),
            FilterTargetMs);
    }
    add(QStringLiteral("filter cleared"), clears, QStringLiteral("after each of the above"));
}

bool Bench::select(Id term)
{
    m_probe.reset();
    m_window->openElement({ElementKind::Term, term});
    const QString name = m_window->document()->termName(term);
    return waitUntil([&] { return form()->nameEdit()->text() == name; }) &&
           painted({form()->nameEdit(), treeViewport()});
}

// (3) A term chosen in the navigator, shown in the editor (TermForm filled and painted).
void Bench::stageSelect()
{
    for (const bool types : {false, true}) {
        Series first, times;
        for (int i = 0; i < m_repeat + 1; ++i) {
            const Id term = types ? m_types[m_rng.below(m_types.size())]
                                  : m_leaves[m_rng.below(m_leaves.size())].first;
            Clock t;
            if (!select(term))
                fail(QStringLiteral("the term form never showed term %1").arg(term));
            (i == 0 && !types ? first : times).add(t);
        }
        if (!types)
            add(QStringLiteral("select the first term after opening"), first,
                QStringLiteral("openElement → TermForm filled and painted; reads the props "
                               "index, two name tables, the printer's layout"));
        add(types ? QStringLiteral("select a type-term") : QStringLiteral("select a leaf term"),
            times, QStringLiteral("the form, the text pane, the graph; caches warm"));
    }
}

// (4) One edit through the GUI path and its undo, each until the deferred refresh
// has run and the views have repainted.
void Bench::stageEdit(const QString &what, bool pickerFocused)
{
    Document *doc = m_window->document();
    Series edit, perform, refresh, total, undo, undoRefresh, undoTotal;
    for (int i = 0; i < m_edits; ++i) {
        const std::pair<Id, QString> leaf = m_leaves[m_rng.below(m_leaves.size())];
        const Id term = leaf.first;
        const QString name = leaf.second;
        if (!select(term))
            fail(QStringLiteral("the term form never showed term %1").arg(term));
        if (pickerFocused) {
            form()->superclassPicker()->setFocus();
            drainQueued();
        }
        const TermTreeModel *before = m_window->navigator()->termModel();
        m_probe.reset();
        Clock t;
        const Result<Edit> e =
            doc->model().renameTerm(term, name + QStringLiteral("-bench-%1").arg(++m_renames));
        edit.add(t);
        if (const Status s = doc->perform(e); !s)
            fail(QStringLiteral("rename: ") + s.error());
        perform.add(t);
        if (!drainQueued() || m_window->navigator()->termModel() == before)
            fail(QStringLiteral("the deferred refresh did not run"));
        refresh.add(t);
        if (!painted({treeViewport(), form()->nameEdit()}))
            fail(QStringLiteral("the views never repainted after the edit"));
        total.add(t);

        m_probe.reset();
        t.start();
        doc->undoStack()->undo();
        undo.add(t);
        if (!drainQueued())
            fail(QStringLiteral("the deferred refresh did not run"));
        undoRefresh.add(t);
        if (!painted({treeViewport(), form()->nameEdit()}) || form()->nameEdit()->text() != name)
            fail(QStringLiteral("the views never showed the undo"));
        undoTotal.add(t);
    }
    add(what + QStringLiteral(": Model::renameTerm()"), edit);
    add(what + QStringLiteral(": … + Document::perform()"), perform,
        QStringLiteral("the undo stack, the caches dropped, the incremental check"));
    add(what + QStringLiteral(": … + the deferred refresh"), refresh,
        QStringLiteral("MainWindow::refreshViews: navigator, editor, summary, graph, tables"));
    add(QStringLiteral("**") + what + QStringLiteral(": … + repainted (total)**"), total);
    add(what + QStringLiteral(", undone: QUndoStack::undo()"), undo,
        QStringLiteral("Model::undo + the incremental check"));
    add(what + QStringLiteral(", undone: … + the deferred refresh"), undoRefresh);
    add(QStringLiteral("**") + what + QStringLiteral(", undone: … + repainted (total)**"),
        undoTotal);
}

// (4b) A validity set in the largest group, as the table's spin box does, until the
// table has repainted; then its undo. The edit touches PropGroups only: the navigator's
// term tree must stay as it is.
void Bench::stageValidity()
{
    Document *doc = m_window->document();
    Id group = 0;
    int most = -1;
    for (auto it = doc->groupSizes().cbegin(); it != doc->groupSizes().cend(); ++it)
        if (it.value() > most)
            std::tie(group, most) = std::pair{it.key(), it.value()};
    if (!group)
        fail(QStringLiteral("the model has no group"));
    m_window->openElement({ElementKind::Group, group});
    GroupForm *groupForm = m_window->editor()->groupForm();
    QTableView *table = groupForm->propsTable();
    if (!waitUntil([&] { return table->isVisible() && table->model()->rowCount() > 0; }))
        fail(QStringLiteral("the group form never showed its props"));
    drainQueued();
    m_probe.watch(table->viewport());
    const TermTreeModel *tree = m_window->navigator()->termModel();
    Series set, refresh, total, undoTotal;
    for (int i = 0; i < m_edits; ++i) {
        QAbstractItemModel *shown = table->model();
        const QModelIndex v = shown->index(i % shown->rowCount(), GroupPropsModel::ValidityColumn);
        const int value = v.data().toInt() == 37 ? 38 : 37;
        m_probe.reset();
        Clock t;
        if (!shown->setData(v, value))
            fail(QStringLiteral("the validity was refused"));
        set.add(t);
        if (!drainQueued())
            fail(QStringLiteral("the deferred refresh did not run"));
        refresh.add(t);
        if (!painted({table->viewport()}))
            fail(QStringLiteral("the table never repainted after the edit"));
        total.add(t);
        m_probe.reset();
        t.start();
        doc->undoStack()->undo();
        if (!drainQueued() || !painted({table->viewport()}))
            fail(QStringLiteral("the table never showed the undo"));
        undoTotal.add(t);
    }
    if (m_window->navigator()->termModel() != tree)
        fail(QStringLiteral("a validity edit read the term tree again"));
    // The refresh's two big parts, each alone.
    Series formPart, textPart;
    for (int i = 0; i < m_repeat; ++i) {
        Clock t;
        groupForm->refresh();
        formPart.add(t);
        t.start();
        m_window->editor()->notationPane()->refresh();
        textPart.add(t);
    }
    const QString what = QStringLiteral("edit: a validity in the largest group (%1 props)")
                             .arg(QLocale().toString(most));
    add(what + QStringLiteral(": setData → Document::perform()"), set,
        QStringLiteral("the spin box's edit, the undo stack, the incremental check"));
    add(what + QStringLiteral(": … + the deferred refresh"), refresh,
        QStringLiteral("the group table and the groups' list read again; not the term tree"));
    add(QStringLiteral("**") + what + QStringLiteral(": … + repainted (total)**"), total);
    add(QStringLiteral("**") + what + QStringLiteral(", undone: … + repainted (total)**"),
        undoTotal);
    add(what + QStringLiteral(": part: GroupForm::refresh"), formPart,
        QStringLiteral("the props table read again and sorted"));
    add(what + QStringLiteral(": part: NotationPane::refresh"), textPart,
        QStringLiteral("the group printed in the notation, and highlighted"));
}

// (5) The TermPicker's candidates: every term's name, sorted, on its first focus.
void Bench::stagePicker()
{
    Series first, again;
    qsizetype names = 0;
    for (int i = 0; i < m_repeat; ++i) {
        if (!select(m_leaves[m_rng.below(m_leaves.size())].first))
            fail(QStringLiteral("the term form never showed a term"));
        TermPicker *picker = form()->superclassPicker();
        form()->nameEdit()->setFocus();
        drainQueued();
        Clock t;
        picker->setFocus();
        drainQueued();
        first.add(t);
        if (!picker->hasFocus())
            fail(QStringLiteral("the picker did not get the focus (is the window active?)"));
        names = picker->completer()->model()->rowCount();
        form()->nameEdit()->setFocus();
        drainQueued();
        t.start();
        picker->setFocus();
        drainQueued();
        again.add(t);
        form()->nameEdit()->setFocus();
        drainQueued();
    }
    add(QStringLiteral("superclass picker: first focus after a term is shown"), first,
        QStringLiteral("TermPicker::populate: %1 names, sorted with QCollator").arg(names));
    add(QStringLiteral("superclass picker: focus again"), again);
    stageEdit(QStringLiteral("edit with the picker focused"), true);
    form()->nameEdit()->setFocus();
    drainQueued();
}

QString Bench::treeExtent() const
{
    const QTreeView *view = m_window->navigator()->page(Navigator::Terms)->view();
    const QAbstractItemModel *m = view->model();
    int rows = 0, expanded = 0;
    const std::function<void(const QModelIndex &)> walk = [&](const QModelIndex &parent) {
        for (int r = 0; r < m->rowCount(parent); ++r) {
            ++rows;
            const QModelIndex i = m->index(r, 0, parent);
            if (view->isExpanded(i)) {
                ++expanded;
                walk(i);
            }
        }
    };
    walk({});
    return QStringLiteral("%1 rows laid out under %2 expanded rows").arg(rows).arg(expanded);
}

// (6) The parts of the refresh after an edit, each called alone in refreshViews' order
// right after Document::perform (the deferred refresh then runs untimed).
void Bench::stageParts()
{
    Document *doc = m_window->document();
    struct Part
    {
        const char *what;
        std::function<void()> run;
    };
    const QList<Part> parts{
        {"Navigator::refresh after a rename (the counts, the term tree and predicates, "
         "the view state)",
         [&] {
             m_window->navigator()->refresh(Document::Part::TermNames |
                                            Document::Part::Classification);
         }},
        {"TermForm::refresh (props index, name table)",
         [&] {
             form()->refresh();
         }},
        {"NotationPane::refresh (printer: its name table, the model's layout)",
         [&] {
             m_window->editor()->notationPane()->refresh();
         }},
        {"ElementEditor::refresh, the rest (caches now warm)",
         [&] {
             m_window->editor()->refresh();
         }},
        {"SummaryView::refresh, hidden (counts once shown)",
         [&] {
             m_window->summaryView()->refresh();
         }},
        {"ClassGraphWidget::refresh (Graphviz)",
         [&] {
             m_window->graph()->refresh();
         }},
        {"TableInspector::refresh",
         [&] {
             m_window->tables()->refresh();
         }},
    };
    QList<Series> times(parts.size());
    QString extent;
    for (int i = 0; i < m_edits; ++i) {
        const std::pair<Id, QString> leaf = m_leaves[m_rng.below(m_leaves.size())];
        if (!select(leaf.first))
            fail(QStringLiteral("the term form never showed term %1").arg(leaf.first));
        const Status s = doc->perform(doc->model().renameTerm(
            leaf.first, leaf.second + QStringLiteral("-bench-%1").arg(++m_renames)));
        if (!s)
            fail(QStringLiteral("rename: ") + s.error());
        extent = treeExtent();
        for (qsizetype p = 0; p < parts.size(); ++p) {
            Clock t;
            parts[p].run();
            times[p].add(t);
        }
        drainQueued();
        doc->undoStack()->undo();
        drainQueued();
    }
    for (qsizetype p = 0; p < parts.size(); ++p)
        add(QStringLiteral("refresh part: ") + QString::fromUtf8(parts[p].what), times[p],
            p == 0
                ? QStringLiteral("after a rename, each part called alone; the term tree: ") + extent
                : QString());
}

// (6) What one cache miss costs: each read on a fresh Document, as after an edit.
void Bench::stagePieces()
{
    struct Piece
    {
        const char *what;
        std::function<void(Document &)> run;
    };
    const QList<Piece> pieces{
        {"Document::open",
         [](Document &) {
         }},
        {"Model::stats() (navigator titles, summary)",
         [](Document &d) {
             d.model().stats();
         }},
        {"Document::termNames()",
         [](Document &d) {
             d.termNames();
         }},
        {"Document::topLevelTerms() (with termNames)",
         [](Document &d) {
             d.topLevelTerms();
         }},
        {"new TermTreeModel (the navigator's refresh, per page)",
         [](Document &d) {
             TermTreeModel m(d);
         }},
        {"Document::propsOfTerm() (indexProps: all props, memberships)",
         [](Document &d) {
             d.propsOfTerm(RootTermId);
         }},
        {"Document::names() (NameTable: all names and props)",
         [](Document &d) {
             d.names();
         }},
        {"Document::printer() (its own NameTable)",
         [](Document &d) {
             d.printer();
         }},
        {"every name sorted with Document::nameCollator (TermPicker)",
         [](Document &d) {
             QStringList names = d.termNames().values();
             const QCollator c = Document::nameCollator();
             std::sort(names.begin(), names.end(),
                       [&](const QString &a, const QString &b) { return c.compare(a, b) < 0; });
         }},
    };
    for (const Piece &p : pieces) {
        Series times;
        for (int i = 0; i < m_repeat; ++i) {
            Clock t;
            auto doc = Document::open(m_copy);
            if (!doc)
                fail(doc.error());
            if (QByteArray(p.what) != "Document::open")
                t.start();
            p.run(*doc.value());
            times.add(t);
        }
        add(QStringLiteral("piece: ") + QString::fromUtf8(p.what), times,
            QStringLiteral("a fresh Document each time"));
    }
}

void Bench::print() const
{
    double load[3] = {0, 0, 0};
    getloadavg(load, 3);
    out() << "Machine: " << m_machine << "; after " << QString::number(load[0], 'f', 2) << "\n\n";
    out() << "Source: " << m_source << "\n\n";
    out() << "Model: " << m_model << ": " << m_stats.terms << " terms (" << m_stats.typeTerms
          << " type-terms), " << m_stats.props << " props = " << m_stats.propRows << " Props rows, "
          << m_stats.memberships << " memberships. Platform " << QGuiApplication::platformName()
          << ", window 1280×800, " << m_repeat << " run(s) per step, " << m_edits
          << " edit(s).\n\n";
    out() << "| what | n | first ms | median ms | p95 ms | max ms | CPU median ms | target | "
             "detail |\n";
    out() << "|---|---:|---:|---:|---:|---:|---:|---|---|\n";
    for (const Row &r : m_rows) {
        const bench::Summary s = bench::summarize(r.times.wall);
        const bench::Summary c = bench::summarize(r.times.cpu);
        QString target;
        if (r.target > 0)
            target = QStringLiteral("≤ %1 ms: %2")
                         .arg(r.target)
                         .arg(s.median <= r.target
                                  ? (s.max <= r.target ? QStringLiteral("met")
                                                       : QStringLiteral("met at the median"))
                                  : QStringLiteral("**missed ×%1**")
                                        .arg(QString::number(s.median / r.target, 'f', 1)));
        out() << "| " << r.what << " | " << s.n << " | " << fmt(r.times.wall.value(0)) << " | "
              << fmt(s.median) << " | " << fmt(s.p95) << " | " << fmt(s.max) << " | "
              << (c.max > 0 ? fmt(c.median) : QStringLiteral("–")) << " | " << target << " | "
              << r.detail << " |\n";
    }
    out() << "\nPeak RSS: " << fmt(m_rssAfterOpen) << " MB after the first open, "
          << fmt(m_rssBeforePieces) << " MB after every step in the window, " << fmt(peakRssMb())
          << " MB at the end (with the pieces' Documents).\n";
    out().flush();
}

// The offscreen platform warns on every window shown; the rest is kept.
QtMessageHandler g_previousHandler = nullptr;

void quietMessages(QtMsgType type, const QMessageLogContext &context, const QString &message)
{
    if (message.contains(QLatin1String("does not support propagateSizeHints")))
        return;
    if (g_previousHandler)
        g_previousHandler(type, context, message);
}

} // namespace

int main(int argc, char **argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    g_previousHandler = qInstallMessageHandler(quietMessages);
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("SemaBench"));
    QCoreApplication::setApplicationName(QStringLiteral("sema-bench-gui"));
    QSettings().clear(); // the same window layout every run

    QCommandLineParser p;
    p.setApplicationDescription(
        QStringLiteral("Times the editor's window on a model: open, filter, select, edit."));
    p.addHelpOption();
    p.addOption({QStringLiteral("db"), QStringLiteral("The model (copied; never edited)."),
                 QStringLiteral("FILE")});
    p.addOption({QStringLiteral("repeat"), QStringLiteral("Runs of each step."),
                 QStringLiteral("N"), QStringLiteral("5")});
    p.addOption({QStringLiteral("edits"), QStringLiteral("Renames (each undone)."),
                 QStringLiteral("N"), QStringLiteral("5")});
    p.addOption({QStringLiteral("filter"),
                 QStringLiteral("A term filter to time (repeatable); default: a rare name, its "
                                "stem, and the stem in lower case."),
                 QStringLiteral("TEXT")});
    p.addOption({QStringLiteral("seed"), QStringLiteral("Seed of the terms chosen."),
                 QStringLiteral("N"), QStringLiteral("1")});
    p.addOption({QStringLiteral("only"),
                 QStringLiteral("The steps after open to run, of filter, select, edit, validity, "
                                "picker, parts, pieces (comma-separated; for a profile)."),
                 QStringLiteral("STEPS")});
    p.process(app);
    if (!p.isSet(QStringLiteral("db"))) {
        sema::bench::err() << "sema-bench-gui: --db MODEL.db is required" << Qt::endl;
        return 2;
    }
    Bench bench(p.value(QStringLiteral("db")), p.value(QStringLiteral("repeat")).toInt(),
                p.value(QStringLiteral("edits")).toInt(),
                p.value(QStringLiteral("seed")).toULongLong(), p.values(QStringLiteral("filter")),
                p.value(QStringLiteral("only")).split(QLatin1Char(','), Qt::SkipEmptyParts));
    return bench.run();
}
