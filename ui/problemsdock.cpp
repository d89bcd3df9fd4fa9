#include "problemsdock.h"

#include "check/checker.h"
#include "formutil.h"
#include "problemsmodel.h"
#include "store/database.h"

#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QStyle>
#include <QToolButton>
#include <QTreeView>
#include <QVBoxLayout>

namespace sema::ui {

using check::Severity;

// Severity, element kind and text; sorting by the Problem column groups by
// severity and check, by the others keeps the checker's order within equals.
class ProblemsFilter final : public QSortFilterProxyModel
{
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;

    void setShown(Severity severity, bool shown)
    {
        m_shown[int(severity)] = shown;
        invalidateFilter();
    }
    void setKind(int kind) // int(check::Kind), or -1 for every kind
    {
        m_kind = kind;
        invalidateFilter();
    }
    void setText(const QString &text)
    {
        m_text = text;
        invalidateFilter();
    }

protected:
    bool filterAcceptsRow(int row, const QModelIndex &parent) const override
    {
        const QModelIndex i = sourceModel()->index(row, 0, parent);
        if (!m_shown[i.data(ProblemsModel::SeverityRole).toInt()])
            return false;
        if (m_kind >= 0 && i.data(ProblemsModel::KindRole).toInt() != m_kind)
            return false;
        // QString's case folding is Unicode's: Cyrillic matches like Latin.
        return m_text.isEmpty() || i.data(ProblemsModel::SearchTextRole)
                                       .toString()
                                       .contains(m_text, Qt::CaseInsensitive);
    }

    bool lessThan(const QModelIndex &left, const QModelIndex &right) const override
    {
        const auto *model = static_cast<const ProblemsModel *>(sourceModel());
        const check::Diagnostic &a = model->at(left.row()), &b = model->at(right.row());
        switch (left.column()) {
        case ProblemsModel::ProblemColumn: {
            const Severity sa = check::info(a.check).severity, sb = check::info(b.check).severity;
            if (sa != sb)
                return sa < sb;
            if (a.check != b.check)
                return a.check < b.check;
            break;
        }
        case ProblemsModel::FixColumn:
            if (const int c =
                    QString::localeAwareCompare(left.data().toString(), right.data().toString());
                c != 0)
                return c < 0;
            break;
        default: // the element: the checker's order already is by element
            break;
        }
        return left.row() < right.row();
    }

private:
    bool m_shown[2] = {true, true};
    int m_kind = -1;
    QString m_text;
};

ProblemsWidget::ProblemsWidget(QWidget *parent)
    : QWidget(parent)
    , m_model(new ProblemsModel(this))
    , m_proxy(new ProblemsFilter(this))
    , m_errors(new QToolButton(this))
    , m_warnings(new QToolButton(this))
    , m_kind(new QComboBox(this))
    , m_filter(new QLineEdit(this))
    , m_progress(new QProgressBar(this))
    , m_cancel(new QPushButton(this))
    , m_message(new QLabel(this))
    , m_view(new QTreeView(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);

    auto *bar = new QHBoxLayout;
    bar->setSpacing(4);
    const QStyle *style = QApplication::style();
    for (auto [button, icon, severity] :
         {std::tuple{m_errors, QStyle::SP_MessageBoxCritical, Severity::Error},
          std::tuple{m_warnings, QStyle::SP_MessageBoxWarning, Severity::Warning}}) {
        button->setCheckable(true);
        button->setChecked(true);
        button->setAutoRaise(true);
        button->setIcon(style->standardIcon(icon));
        button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
        connect(button, &QToolButton::toggled, this,
                [this, shows = severity](bool shown) { m_proxy->setShown(shows, shown); });
        bar->addWidget(button);
    }
    bar->addSpacing(8);
    m_kind->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    bar->addWidget(m_kind);
    m_filter->setClearButtonEnabled(true);
    bar->addWidget(m_filter, 1);
    m_progress->setRange(0, 100);
    m_progress->setFixedWidth(m_progress->fontMetrics().horizontalAdvance(QLatin1Char('x')) * 28);
    bar->addWidget(m_progress);
    bar->addWidget(m_cancel);
    layout->addLayout(bar);

    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_message->hide();
    layout->addWidget(m_message);

    m_proxy->setSourceModel(m_model);
    m_view->setModel(m_proxy);
    m_view->setRootIsDecorated(false);
    m_view->setUniformRowHeights(true);
    m_view->setAlternatingRowColors(true);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setTextElideMode(Qt::ElideRight);
    m_view->setSortingEnabled(true);
    m_view->sortByColumn(ProblemsModel::ProblemColumn, Qt::AscendingOrder);
    // The message takes what the dock's width gives; element and fix keep
    // their width (the user may change it) and the tooltip has all three whole.
    QHeaderView *header = m_view->header();
    header->setStretchLastSection(false);
    header->setSectionResizeMode(ProblemsModel::ProblemColumn, QHeaderView::Stretch);
    const int em = fontMetrics().horizontalAdvance(QLatin1Char('m'));
    header->resizeSection(ProblemsModel::ElementColumn, 24 * em);
    header->resizeSection(ProblemsModel::FixColumn, 18 * em);
    layout->addWidget(m_view, 1);

    // activated: a double-click, or Enter (or a single click where the platform says so).
    connect(m_view, &QTreeView::activated, this, &ProblemsWidget::activate);
    connect(m_kind, &QComboBox::currentIndexChanged, this,
            [this] { m_proxy->setKind(m_kind->currentData().toInt()); });
    connect(m_filter, &QLineEdit::textChanged, this,
            [this](const QString &text) { m_proxy->setText(text.trimmed()); });
    connect(m_cancel, &QPushButton::clicked, this, &ProblemsWidget::cancelFullCheck);

    retranslate();
    setChecking(false);
    updateCounts();
    setFocusProxy(m_view);
}

ProblemsWidget::~ProblemsWidget()
{
    cancelAll(true);
}

QSortFilterProxyModel *ProblemsWidget::proxy() const
{
    return m_proxy;
}

void ProblemsWidget::startFullCheck(const QString &databasePath)
{
    if (databasePath != m_path)
        m_model->clear();
    m_path = databasePath;
    cancelAll(false);
    m_message->hide();
    launch();
    updateCounts();
}

void ProblemsWidget::launch()
{
    const QString path = m_path;
    // The worker posts to this widget; the destructor joins it before the
    // QObject goes (WorkerThreads).
    m_current = m_workers.start(
        QStringLiteral("sema-check"), [this, path](quint64 id, const std::atomic_bool &cancel) {
            auto result = std::make_shared<Result<check::Checker>>(Error{});
            {
                // Made, used and destroyed on this thread, which its connection belongs to.
                Result<std::unique_ptr<Database>> db =
                    Database::open(path, Database::Mode::ReadOnly);
                if (!db) {
                    *result = Error{db.error()};
                } else {
                    int last = -1;
                    *result = check::Checker::run(*db.value(), [&](int percent) {
                        if (cancel.load())
                            return false;
                        if (percent != last) { // one event per percent, not per call
                            last = percent;
                            QMetaObject::invokeMethod(
                                this, [this, id, percent] { onProgress(id, percent); },
                                Qt::QueuedConnection);
                        }
                        return true;
                    });
                }
            }
            const bool cancelled = cancel.load();
            QMetaObject::invokeMethod(
                this, [this, id, result, cancelled] { onFinished(id, *result, cancelled); },
                Qt::QueuedConnection);
        });
    m_progress->setValue(0);
    setChecking(true);
}

void ProblemsWidget::onProgress(quint64 id, int percent)
{
    if (id == m_current)
        m_progress->setValue(percent);
}

void ProblemsWidget::onFinished(quint64 id, Result<check::Checker> &result, bool cancelled)
{
    reap(id);
    if (id != m_current) // cancelled, superseded or cleared meanwhile
        return;
    m_current = 0;
    setChecking(false);
    if (result.ok()) {
        m_model->setChecker(std::move(result).value());
        m_message->hide();
    } else if (cancelled) {
        showMessage(tr("The check was cancelled."), false);
    } else {
        showMessage(tr("The model could not be checked: %1").arg(result.error()), true);
    }
    updateCounts();
    Q_EMIT fullCheckFinished(result.ok());
}

void ProblemsWidget::reap(quint64 id)
{
    m_workers.reap(id);
}

void ProblemsWidget::cancelAll(bool join)
{
    // The cancelled ones that are not joined stop at their next progress call and reap themselves.
    m_workers.cancelAll(join);
    m_current = 0;
    setChecking(false);
}

void ProblemsWidget::cancelFullCheck()
{
    if (m_current == 0)
        return;
    cancelAll(false);
    showMessage(tr("The check was cancelled."), false);
    Q_EMIT fullCheckFinished(false);
}

void ProblemsWidget::applyEdit(const ChangeSet &changes, bool forward)
{
    // The list shown, if any, stays right meanwhile.
    m_model->applyEdit(changes, forward);
    if (m_current != 0) {
        // The running check's reads may predate the edit or straddle it (it
        // reads table by table, each read seeing the file as committed at that
        // moment), so neither its result nor its result with this edit applied
        // is known to be right: start again from the file as it is now.
        cancelAll(false);
        launch();
    }
    updateCounts();
}

void ProblemsWidget::clear()
{
    cancelAll(true);
    m_model->clear();
    m_path.clear();
    m_message->hide();
    updateCounts();
}

void ProblemsWidget::setChecking(bool checking)
{
    m_progress->setVisible(checking);
    m_cancel->setVisible(checking);
}

void ProblemsWidget::showMessage(const QString &text, bool error)
{
    form::showMessage(m_message, text, error);
}

void ProblemsWidget::updateCounts()
{
    const int errors = m_model->count(Severity::Error);
    const int warnings = m_model->count(Severity::Warning);
    m_errors->setText(tr("Errors (%1)").arg(errors));
    m_warnings->setText(tr("Warnings (%1)").arg(warnings));
    if (errors == m_shownCounts[0] && warnings == m_shownCounts[1])
        return;
    m_shownCounts[0] = errors;
    m_shownCounts[1] = warnings;
    Q_EMIT countsChanged(errors, warnings);
}

void ProblemsWidget::retranslate()
{
    m_errors->setToolTip(tr("Show errors"));
    m_warnings->setToolTip(tr("Show warnings"));
    const int kind = m_kind->currentIndex();
    const QSignalBlocker blocker(m_kind);
    m_kind->clear();
    m_kind->addItem(tr("All elements"), -1);
    using check::Kind;
    for (auto [k, text] :
         {std::pair{Kind::Term, tr("Terms")}, std::pair{Kind::Predicate, tr("Predicates")},
          std::pair{Kind::Prop, tr("Props")}, std::pair{Kind::Group, tr("Groups")},
          std::pair{Kind::Rule, tr("Rules")}, std::pair{Kind::Script, tr("Scripts")},
          std::pair{Kind::Task, tr("Tasks")}, std::pair{Kind::Model, tr("Model")}})
        m_kind->addItem(text, int(k));
    m_kind->setCurrentIndex(std::max(kind, 0));
    m_filter->setPlaceholderText(tr("Filter problems"));
    m_progress->setFormat(tr("Checking… %p%"));
    m_cancel->setText(tr("Cancel"));
    updateCounts();
    m_model->refreshTexts();
}

void ProblemsWidget::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void ProblemsWidget::activate(const QModelIndex &index)
{
    const QModelIndex source = m_proxy->mapToSource(index);
    if (!source.isValid())
        return;
    const check::Diagnostic d = m_model->diagnostic(source);
    Q_EMIT problemActivated(d.element, d.field);
}

} // namespace sema::ui
