#include "tasksdock.h"

#include "document.h"
#include "monitor/tasks.h"
#include "reason/world.h"
#include "store/database.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QProgressBar>
#include <QSettings>
#include <QStandardItemModel>
#include <QStyle>
#include <QToolButton>
#include <QTreeView>
#include <QVBoxLayout>

#include <algorithm>
#include <numeric>
#include <optional>

namespace sema::ui {

namespace {

const QString AutoRunKey = QStringLiteral("tasks/runAutomatically");

const QColor FailedText(0xb0, 0x20, 0x20);

enum class Mark { Passed, Failed, Running, NotRun };

// Drawn rather than taken from the style: the style's icons differ from one
// platform to the next, and a stale result needs the same mark in grey.
QIcon markIcon(Mark mark, bool grey)
{
    static const QColor colors[] = {QColor(0x2e, 0x9d, 0x4f), QColor(0xc6, 0x28, 0x28),
                                    QColor(0x1e, 0x6f, 0xd9), QColor(0x9e, 0x9e, 0x9e)};
    const QColor color = grey ? QColor(0xb0, 0xb0, 0xb0) : colors[int(mark)];
    QIcon icon;
    for (const int size : {16, 32}) {
        QPixmap pixmap(size, size);
        pixmap.fill(Qt::transparent);
        QPainter p(&pixmap);
        p.setRenderHint(QPainter::Antialiasing);
        p.scale(size / 16.0, size / 16.0);
        const QRectF disc(1.5, 1.5, 13, 13);
        QPen white(Qt::white, 2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
        switch (mark) {
        case Mark::Passed: {
            p.setPen(Qt::NoPen);
            p.setBrush(color);
            p.drawEllipse(disc);
            p.setPen(white);
            QPainterPath tick;
            tick.moveTo(4.8, 8.2);
            tick.lineTo(7.0, 10.4);
            tick.lineTo(11.2, 5.8);
            p.setBrush(Qt::NoBrush);
            p.drawPath(tick);
            break;
        }
        case Mark::Failed:
            p.setPen(Qt::NoPen);
            p.setBrush(color);
            p.drawEllipse(disc);
            p.setPen(white);
            p.drawLine(QPointF(5.5, 5.5), QPointF(10.5, 10.5));
            p.drawLine(QPointF(10.5, 5.5), QPointF(5.5, 10.5));
            break;
        case Mark::Running: // three quarters of a ring: the usual "busy"
            p.setPen(QPen(color, 2.2, Qt::SolidLine, Qt::RoundCap));
            p.drawArc(QRectF(2.5, 2.5, 11, 11), 90 * 16, 270 * 16);
            break;
        case Mark::NotRun:
            p.setPen(QPen(color, 1.5));
            p.drawEllipse(QRectF(2.5, 2.5, 11, 11));
            break;
        }
        icon.addPixmap(pixmap);
    }
    return icon;
}

} // namespace

TasksWidget::TasksWidget(QWidget *parent)
    : QWidget(parent)
    , m_runAction(new QAction(this))
    , m_runButton(new QToolButton(this))
    , m_autoRun(new QCheckBox(this))
    , m_summary(new QLabel(this))
    , m_progress(new QProgressBar(this))
    , m_view(new QTreeView(this))
    , m_model(new QStandardItemModel(0, ColumnCount, this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);

    m_runAction->setObjectName(QStringLiteral("runTasksAction"));
    m_runAction->setIcon(QApplication::style()->standardIcon(QStyle::SP_MediaPlay));
    m_runAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
    m_runAction->setEnabled(false);
    connect(m_runAction, &QAction::triggered, this, &TasksWidget::runNow);

    auto *bar = new QHBoxLayout;
    bar->setSpacing(8);
    m_runButton->setDefaultAction(m_runAction);
    m_runButton->setAutoRaise(true);
    m_runButton->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    bar->addWidget(m_runButton);
    m_autoRun->setChecked(QSettings().value(AutoRunKey, true).toBool());
    connect(m_autoRun, &QCheckBox::toggled, this, [this](bool on) {
        QSettings().setValue(AutoRunKey, on);
        // Turned on with results out of date: bring them up to date, as an edit would.
        if (on && m_document && m_current == 0 && !m_debounce.isActive() && isOutOfDate())
            m_debounce.start();
    });
    bar->addWidget(m_autoRun);
    bar->addStretch(1);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    bar->addWidget(m_summary);
    m_progress->setFixedWidth(m_progress->fontMetrics().horizontalAdvance(QLatin1Char('x')) * 28);
    m_progress->hide();
    bar->addWidget(m_progress);
    layout->addLayout(bar);

    m_view->setModel(m_model);
    m_view->setRootIsDecorated(false);
    m_view->setUniformRowHeights(true);
    m_view->setAlternatingRowColors(true);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setTextElideMode(Qt::ElideRight);
    // The result takes what the dock's width gives; the tooltip has it whole.
    QHeaderView *header = m_view->header();
    header->setStretchLastSection(false);
    header->setSectionResizeMode(ResultColumn, QHeaderView::Stretch);
    const int em = fontMetrics().horizontalAdvance(QLatin1Char('m'));
    header->resizeSection(TaskColumn, 22 * em);
    header->resizeSection(TimeColumn, 6 * em);
    layout->addWidget(m_view, 1);
    // activated: a double-click, or Enter (or a single click where the platform says so).
    connect(m_view, &QTreeView::activated, this, &TasksWidget::activate);

    // Edits come in bursts (typing, a drag): run once they pause.
    m_debounce.setSingleShot(true);
    m_debounce.setInterval(DebounceMs);
    connect(&m_debounce, &QTimer::timeout, this, &TasksWidget::launch);

    retranslate();
    setFocusProxy(m_view);
}

TasksWidget::~TasksWidget()
{
    m_workers.cancelAll(true);
}

void TasksWidget::setDocument(Document *document)
{
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_debounce.stop();
    m_workers.cancelAll(true);
    m_current = 0;
    m_model->removeRows(0, m_model->rowCount());
    m_milliseconds.clear();
    m_error.clear();
    m_document = document;
    m_path = document ? document->path() : QString();
    m_runAction->setEnabled(document != nullptr);
    m_progress->hide();
    if (document) {
        connect(document, &Document::changed, this, &TasksWidget::onEdited);
        connect(document, &Document::externallyChanged, this, &TasksWidget::onEdited);
        connect(document, &QObject::destroyed, this, [this] { setDocument(nullptr); });
        // The list at once, from the GUI thread's connection; the results follow.
        QList<Listed> tasks;
        for (const Task &t : document->model().tasks())
            tasks.append({t.id, t.name});
        syncRows(tasks);
        if (runsAutomatically())
            launch();
    }
    updateSummary();
}

bool TasksWidget::runsAutomatically() const
{
    return m_autoRun->isChecked();
}

void TasksWidget::setRunsAutomatically(bool on)
{
    m_autoRun->setChecked(on);
}

void TasksWidget::runNow()
{
    m_debounce.stop();
    if (!m_document)
        return;
    cancelRun();
    launch();
}

void TasksWidget::onEdited()
{
    // Whatever the edit, the results may have changed: a task reads rules,
    // groups, props and terms, and the planner follows them all.
    markStale();
    cancelRun();
    if (runsAutomatically())
        m_debounce.start();
    updateSummary();
}

void TasksWidget::launch()
{
    if (m_path.isEmpty())
        return;
    m_error.clear();
    const QString path = m_path;
    const QHash<Id, qint64> times = m_milliseconds;
    m_current = m_workers.start(QStringLiteral("sema-tasks"), [this, path, times](
                                                                  quint64 id,
                                                                  const std::atomic_bool &cancel) {
        auto post = [this](auto &&call) {
            QMetaObject::invokeMethod(this, std::forward<decltype(call)>(call),
                                      Qt::QueuedConnection);
        };
        QString error;
        {
            // Made, used and destroyed on this thread, which its connection belongs to.
            Result<std::unique_ptr<Database>> db = Database::open(path, Database::Mode::ReadOnly);
            if (!db) {
                error = db.error();
            } else {
                const Model model(*db.value());
                const QList<Task> tasks = model.tasks();
                QList<Listed> listed;
                for (const Task &t : tasks)
                    listed.append({t.id, t.name});
                post([this, id, listed] { onListed(id, listed); });
                // The quick ones first, by their last time (a new one counts as
                // quick), so that a slow Monte Carlo task holds none back.
                std::vector<int> order(tasks.size());
                std::iota(order.begin(), order.end(), 0);
                std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
                    return times.value(tasks[a].id) < times.value(tasks[b].id);
                });
                std::optional<reason::World> world;
                if (!tasks.isEmpty() && !cancel.load())
                    world.emplace(model);
                for (int done = 0; done < int(order.size()) && !cancel.load(); ++done) {
                    const Task &task = tasks[order[done]];
                    const int total = int(order.size());
                    post([this, id, t = task.id, done, total] { onStarted(id, t, done, total); });
                    const monitor::TaskResult r = monitor::runTask(*world, task, &cancel);
                    if (cancel.load()) // its result says "cancelled", not what it is
                        break;
                    post([this, id,
                          o = Outcome{task.id, r.passed, monitor::describe(task, r), r.problems,
                                      r.milliseconds}] { onResult(id, o); });
                }
            }
        }
        post([this, id, error] { onFinished(id, error); });
    });
    m_progress->setRange(0, 0); // busy until the list comes
    m_progress->setFormat(QString());
    m_progress->show();
    updateSummary();
    Q_EMIT runStarted();
}

void TasksWidget::onListed(quint64 id, const QList<Listed> &tasks)
{
    if (id != m_current)
        return;
    syncRows(tasks);
    updateSummary();
}

void TasksWidget::syncRows(const QList<Listed> &tasks)
{
    // Row by row, moving rather than recreating the rows that stay: the
    // selection and the old results survive.
    for (int i = 0; i < tasks.size(); ++i) {
        const int at = rowOf(tasks[i].id);
        if (at < 0) {
            QList<QStandardItem *> items;
            for (int c = 0; c < ColumnCount; ++c)
                items << new QStandardItem;
            items[TaskColumn]->setData(tasks[i].id, TaskIdRole);
            items[TaskColumn]->setData(int(State::NotRun), StateRole);
            m_model->insertRow(i, items);
        } else if (at != i) {
            m_model->insertRow(i, m_model->takeRow(at));
        }
        setRow(i, tasks[i]);
    }
    if (m_model->rowCount() > tasks.size())
        m_model->removeRows(int(tasks.size()), m_model->rowCount() - int(tasks.size()));
}

void TasksWidget::setRow(int row, const Listed &task)
{
    m_model->item(row, TaskColumn)->setText(task.name);
    showState(row);
}

void TasksWidget::onStarted(quint64 id, Id task, int done, int total)
{
    if (id != m_current)
        return;
    for (int r = 0; r < m_model->rowCount(); ++r) {
        QStandardItem *item = m_model->item(r);
        const bool running = item->data(TaskIdRole).toLongLong() == task;
        if (item->data(RunningRole).toBool() != running) {
            item->setData(running, RunningRole);
            showState(r);
        }
    }
    m_progress->setRange(0, total);
    m_progress->setValue(done);
    m_progress->setFormat(tr("running %1 of %2").arg(done + 1).arg(total));
}

void TasksWidget::onResult(quint64 id, const Outcome &outcome)
{
    if (id != m_current)
        return;
    m_milliseconds.insert(outcome.task, outcome.milliseconds);
    const int row = rowOf(outcome.task);
    if (row < 0)
        return;
    QStandardItem *item = m_model->item(row);
    item->setData(int(outcome.passed ? State::Passed : State::Failed), StateRole);
    item->setData(false, RunningRole);
    item->setData(false, StaleRole);
    QStandardItem *result = m_model->item(row, ResultColumn);
    result->setText(outcome.line);
    result->setToolTip(outcome.line); // the column may cut it
    m_model->item(row, TimeColumn)->setText(timeText(outcome.milliseconds));
    showState(row);
    updateSummary();
}

void TasksWidget::onFinished(quint64 id, const QString &error)
{
    m_workers.reap(id);
    if (id != m_current) // cancelled, superseded or cleared meanwhile
        return;
    m_current = 0;
    m_error = error;
    m_progress->hide();
    updateSummary();
    Q_EMIT runFinished(error.isEmpty());
}

void TasksWidget::cancelRun()
{
    if (m_current == 0)
        return;
    // Not joined: the run stops at its next check of the flag (runTask checks
    // it too) and is reaped when it says so.
    m_cancelledRuns += m_workers.cancelAll(false);
    m_current = 0;
    m_progress->hide();
    for (int r = 0; r < m_model->rowCount(); ++r) {
        if (m_model->item(r)->data(RunningRole).toBool()) {
            m_model->item(r)->setData(false, RunningRole);
            showState(r);
        }
    }
}

void TasksWidget::markStale()
{
    for (int r = 0; r < m_model->rowCount(); ++r) {
        QStandardItem *item = m_model->item(r);
        if (item->data(StateRole).toInt() != int(State::NotRun) &&
            !item->data(StaleRole).toBool()) {
            item->setData(true, StaleRole);
            showState(r);
        }
    }
}

void TasksWidget::showState(int row)
{
    QStandardItem *item = m_model->item(row);
    const auto state = State(item->data(StateRole).toInt());
    const bool stale = item->data(StaleRole).toBool();
    const Mark mark = item->data(RunningRole).toBool() ? Mark::Running
                      : state == State::Passed         ? Mark::Passed
                      : state == State::Failed         ? Mark::Failed
                                                       : Mark::NotRun;
    item->setIcon(markIcon(mark, stale && mark != Mark::Running));
    const QColor text = stale || state == State::NotRun ? palette().color(QPalette::PlaceholderText)
                                                        : palette().color(QPalette::Text);
    for (int c = 0; c < ColumnCount; ++c)
        m_model->item(row, c)->setForeground(
            c == ResultColumn && state == State::Failed && !stale ? FailedText : text);
    if (state == State::NotRun)
        m_model->item(row, ResultColumn)->setText(tr("not run yet"));
}

bool TasksWidget::isOutOfDate() const
{
    for (int r = 0; r < m_model->rowCount(); ++r) {
        const QStandardItem *item = m_model->item(r);
        if (item->data(StaleRole).toBool() || item->data(StateRole).toInt() == int(State::NotRun))
            return true;
    }
    return false;
}

QString TasksWidget::timeText(qint64 ms)
{
    return ms < 1000 ? tr("%1 ms").arg(ms) : tr("%1 s").arg(ms / 1000.0, 0, 'f', 1);
}

int TasksWidget::rowOf(Id task) const
{
    for (int r = 0; r < m_model->rowCount(); ++r)
        if (m_model->item(r)->data(TaskIdRole).toLongLong() == task)
            return r;
    return -1;
}

void TasksWidget::updateSummary()
{
    int counts[2] = {0, 0};
    for (int r = 0; r < m_model->rowCount(); ++r) {
        const auto state = State(m_model->item(r)->data(StateRole).toInt());
        if (state != State::NotRun)
            ++counts[state == State::Failed ? 1 : 0];
    }
    QString text;
    if (!m_document)
        text.clear();
    else if (!m_error.isEmpty())
        text = tr("The tasks could not be run: %1").arg(m_error);
    else if (m_model->rowCount() == 0)
        text = tr("The model has no tasks.");
    else if (counts[0] + counts[1] == 0)
        text = m_current ? QString() : tr("Not run yet");
    else
        text = monitor::tally(counts[0], counts[1]);
    // Out of date and nothing on the way to replace it: say so.
    if (m_error.isEmpty() && counts[0] + counts[1] > 0 && m_current == 0 &&
        !m_debounce.isActive() && isOutOfDate())
        text += QStringLiteral(" · ") +
                tr("out of date: Run Tasks (%1)")
                    .arg(m_runAction->shortcut().toString(QKeySequence::NativeText));
    m_summary->setText(text);
    QPalette palette = this->palette();
    if (!m_error.isEmpty())
        palette.setColor(QPalette::WindowText, FailedText);
    m_summary->setPalette(palette);
    if (counts[0] == m_counts[0] && counts[1] == m_counts[1])
        return;
    m_counts[0] = counts[0];
    m_counts[1] = counts[1];
    Q_EMIT countsChanged(counts[0], counts[1]);
}

void TasksWidget::retranslate()
{
    m_runAction->setText(tr("&Run Tasks"));
    m_runAction->setIconText(tr("Run Tasks"));
    m_runAction->setToolTip(tr("Run the model's tasks again, in the background (%1)")
                                .arg(m_runAction->shortcut().toString(QKeySequence::NativeText)));
    m_runAction->setStatusTip(tr("Run every task of the model again, in the background"));
    m_autoRun->setText(tr("Run automatically after every edit"));
    m_model->setHorizontalHeaderLabels({tr("Task"), tr("Result"), tr("Time")});
    for (int r = 0; r < m_model->rowCount(); ++r)
        showState(r);
    updateSummary();
}

void TasksWidget::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        // The results' texts are made by the run, in the language of that moment.
        if (m_document && runsAutomatically() && m_current == 0)
            m_debounce.start();
    } else if (event->type() == QEvent::PaletteChange) {
        for (int r = 0; r < m_model->rowCount(); ++r)
            showState(r);
    }
    QWidget::changeEvent(event);
}

void TasksWidget::activate(const QModelIndex &index)
{
    if (!index.isValid())
        return;
    Q_EMIT taskActivated(index.siblingAtColumn(TaskColumn).data(TaskIdRole).toLongLong());
}

} // namespace sema::ui
