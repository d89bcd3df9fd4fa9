#include "statementlist.h"

#include "document.h"
#include "icons.h"
#include "namechooser.h"
#include "notation/lexer.h"
#include "notation/printer.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QCompleter>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace sema::ui {

namespace {

// A list as tall as its statements, between a few rows and a handful: the
// selected statement's editor stays in view under it.
class CompactList final : public QListWidget
{
public:
    using QListWidget::QListWidget;
    QSize sizeHint() const override
    {
        const int rows = std::clamp(count(), 3, 7);
        const int row = count() > 0 ? sizeHintForRow(0) : fontMetrics().height() + 4;
        return {QListWidget::sizeHint().width(), rows * row + 2 * frameWidth() + 4};
    }
    QSize minimumSizeHint() const override
    {
        return {80, 3 * (fontMetrics().height() + 4) + 2 * frameWidth() + 4};
    }
};

QToolButton *toolButton(QWidget *parent, const QString &tip)
{
    auto *b = new QToolButton(parent);
    b->setToolTip(tip);
    b->setAutoRaise(false);
    b->setFixedSize(26, 24);
    return b;
}

} // namespace

StatementList::StatementList(QWidget *parent)
    : QWidget(parent)
    , m_list(new CompactList(this))
    , m_add(toolButton(this, tr("Add a statement after the selected one: choose its predicate")))
    , m_remove(toolButton(this, tr("Remove the selected statement (Del)")))
    , m_up(toolButton(this, tr("Move the statement up")))
    , m_down(toolButton(this, tr("Move the statement down")))
    , m_newRow(new QWidget(this))
    , m_newPredicate(new NameChooser(m_newRow))
    , m_detail(new QWidget(this))
    , m_grid(new QGridLayout(m_detail))
    , m_predicate(new QComboBox(m_detail))
    , m_empty(new QLabel(this))
{
    m_list->setObjectName(QStringLiteral("statementList"));
    m_list->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    m_list->setAlternatingRowColors(true);
    m_list->setUniformItemSizes(true);
    m_list->setTextElideMode(Qt::ElideMiddle);
    m_add->setObjectName(QStringLiteral("addStatement"));
    m_remove->setObjectName(QStringLiteral("removeStatement"));
    m_up->setObjectName(QStringLiteral("statementUp"));
    m_down->setObjectName(QStringLiteral("statementDown"));
    m_add->setText(QStringLiteral("+"));
    m_remove->setText(QString(QChar(0x2212)));
    m_up->setArrowType(Qt::UpArrow);
    m_down->setArrowType(Qt::DownArrow);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(6);
    auto *top = new QHBoxLayout;
    top->setSpacing(4);
    top->addWidget(m_list, 1);
    auto *buttons = new QVBoxLayout;
    buttons->setSpacing(2);
    for (QToolButton *b : {m_add, m_remove, m_up, m_down})
        buttons->addWidget(b);
    buttons->addStretch(1);
    top->addLayout(buttons);
    layout->addLayout(top, 1);

    m_newPredicate->setObjectName(QStringLiteral("newStatementPredicate"));
    m_newPredicate->setPlaceholderText(tr("Predicate: type its name"));
    m_newPredicate->setToolTip(
        tr("The new statement's predicate: Enter adds the statement, Esc gives up"));
    m_newPredicate->installEventFilter(this);
    m_newPredicate->lineEdit()->installEventFilter(this);
    auto *newRow = new QHBoxLayout(m_newRow);
    newRow->setContentsMargins(0, 0, 0, 0);
    auto *newLabel = new QLabel(tr("&New statement:"), m_newRow);
    newLabel->setBuddy(m_newPredicate);
    newRow->addWidget(newLabel);
    newRow->addWidget(m_newPredicate, 1);
    m_newRow->hide();
    layout->addWidget(m_newRow);

    m_predicate->setObjectName(QStringLiteral("statementPredicate"));
    m_predicate->setEditable(true);
    m_predicate->setInsertPolicy(QComboBox::NoInsert);
    m_predicate->setMaxVisibleItems(16);
    m_predicate->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_predicate->setMinimumContentsLength(16);
    // Completion by any part of the name: predicate names often start with `_`.
    m_predicate->completer()->setFilterMode(Qt::MatchContains);
    m_predicate->completer()->setCaseSensitivity(Qt::CaseInsensitive);
    m_predicate->completer()->setCompletionMode(QCompleter::PopupCompletion);
    m_predicate->setFocusPolicy(Qt::StrongFocus);
    m_predicate->installEventFilter(this);
    m_grid->setContentsMargins(0, 0, 0, 0);
    m_grid->setHorizontalSpacing(6);
    m_grid->setVerticalSpacing(4);
    auto *predicateLabel = new QLabel(tr("&Predicate:"), m_detail);
    predicateLabel->setBuddy(m_predicate);
    m_grid->addWidget(predicateLabel, 0, 0);
    m_grid->addWidget(m_predicate, 0, 1, 1, 2);
    m_grid->setColumnStretch(2, 1);
    layout->addWidget(m_detail);

    m_empty->setForegroundRole(QPalette::PlaceholderText);
    m_empty->setWordWrap(true);
    layout->addWidget(m_empty);

    auto *del = new QAction(m_list);
    del->setShortcut(QKeySequence::Delete);
    del->setShortcutContext(Qt::WidgetShortcut);
    m_list->addAction(del);
    connect(del, &QAction::triggered, this, &StatementList::removeCurrent);
    connect(m_add, &QToolButton::clicked, this, &StatementList::addStatement);
    connect(m_remove, &QToolButton::clicked, this, &StatementList::removeCurrent);
    connect(m_up, &QToolButton::clicked, this, [this] { moveCurrent(-1); });
    connect(m_down, &QToolButton::clicked, this, [this] { moveCurrent(1); });
    connect(m_list, &QListWidget::currentRowChanged, this, [this](int row) {
        if (m_updating)
            return;
        m_current = row;
        showCurrent();
        updateButtons();
    });
    connect(m_newPredicate, &NameChooser::keyChosen, this, &StatementList::newPredicateChosen);
    connect(m_newPredicate->lineEdit(), &QLineEdit::editingFinished, this, [this] {
        // Leaving it empty gives up; a name typed but not entered stays, to be entered.
        if (!m_newPredicate->hasFocus() && m_newPredicate->text().trimmed().isEmpty())
            cancelNewStatement();
    });
    connect(m_predicate, &QComboBox::activated, this, &StatementList::predicateActivated);
    connect(m_predicate->lineEdit(), &QLineEdit::editingFinished, this,
            &StatementList::predicateTyped);
    showCurrent();
    updateButtons();
}

StatementList::~StatementList()
{
    // Closing the window while a field has the focus sends editingFinished:
    // nothing of this class may answer it once it is being destroyed.
    for (QObject *child : findChildren<QObject *>())
        child->disconnect(this);
}

bool StatementList::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() == QEvent::KeyPress &&
        (watched == m_newPredicate || watched == m_newPredicate->lineEdit()) &&
        static_cast<QKeyEvent *>(event)->key() == Qt::Key_Escape) {
        cancelNewStatement();
        return true;
    }
    // The form scrolls: a wheel turned over a combo the user has not clicked
    // into scrolls it instead of changing the statement.
    if (event->type() == QEvent::Wheel && watched->isWidgetType() &&
        !static_cast<QWidget *>(watched)->hasFocus()) {
        event->ignore();
        return true;
    }
    return QWidget::eventFilter(watched, event);
}

void StatementList::setPredicates(const Document *document, const QList<Predicate> &predicates)
{
    m_document = document;
    QList<Id> ids;
    for (const Predicate &p : predicates)
        ids << p.id;
    m_slots.clear();
    for (const Predicate &p : predicates)
        m_slots.insert(p.id, p.slots);
    QList<NameChooser::Item> items;
    for (const Predicate &p : predicates)
        items.append({p.name, p.id, Icons::predicate(), {}});
    m_newPredicate->setItems(items);
    if (ids == m_predicateIds && m_predicate->count() == ids.size()) {
        // Same predicates: only names and slots may have changed.
        for (qsizetype i = 0; i < predicates.size(); ++i)
            m_predicate->setItemText(int(i), predicates[i].name);
    } else {
        const QSignalBlocker block(m_predicate);
        m_predicate->clear();
        for (const Predicate &p : predicates)
            m_predicate->addItem(Icons::predicate(), p.name, p.id);
        m_predicateIds = ids;
    }
    for (qsizetype i = 0; i < predicates.size(); ++i) {
        const Predicate &p = predicates[i];
        QStringList slots;
        for (Id s : p.slots)
            slots << (m_document ? m_document->termName(s) : QString::number(s));
        const QString signature =
            p.name + QLatin1Char('(') + slots.join(QStringLiteral(", ")) + QLatin1Char(')');
        m_predicate->setItemData(int(i), p.desc.isEmpty() ? signature : signature + u'\n' + p.desc,
                                 Qt::ToolTipRole);
    }
}

void StatementList::setStatements(const Document *document,
                                  const QList<Statement> &statements,
                                  const QList<StatementVariable> &variables)
{
    m_document = document;
    m_statements = statements;
    m_variables = variables;
    if (m_statements.isEmpty())
        m_current = -1;
    else
        m_current = std::clamp(m_current, 0, int(m_statements.size()) - 1);
    fillList();
    showCurrent();
    updateButtons();
}

void StatementList::setReadOnly(bool readOnly)
{
    m_readOnly = readOnly;
    if (readOnly)
        cancelNewStatement();
    showCurrent();
    updateButtons();
}

void StatementList::setCurrentRow(int row)
{
    if (row < 0 || row >= m_statements.size())
        return;
    m_current = row;
    {
        const QSignalBlocker block(m_list);
        m_list->setCurrentRow(row);
    }
    showCurrent();
    updateButtons();
}

QString StatementList::argText(const Document &document, const Arg &arg)
{
    QString term = document.termName(arg.termId);
    if (term.isEmpty())
        term = document.names().term(arg.termId);
    term = notation::Lexer::quoteIfNeeded(term);
    return arg.isVar ? term + QLatin1Char(' ') + arg.varName : term;
}

QString StatementList::statementText(const Document &document, const Statement &statement)
{
    QStringList args;
    for (const Arg &a : statement.args)
        args << argText(document, a);
    return notation::Lexer::quoteIfNeeded(document.names().predicate(statement.predicateId)) +
           QLatin1Char('(') + args.join(QStringLiteral(", ")) + QLatin1Char(')');
}

void StatementList::fillList()
{
    m_updating = true;
    m_list->clear();
    if (m_document)
        for (const Statement &st : std::as_const(m_statements)) {
            auto *item = new QListWidgetItem(statementText(*m_document, st), m_list);
            item->setToolTip(item->text());
            item->setSizeHint({0, m_list->fontMetrics().height() + 6}); // room to breathe
        }
    m_list->setCurrentRow(m_current);
    m_updating = false;
    m_list->updateGeometry();
}

void StatementList::showCurrent()
{
    m_updating = true;
    const bool has = m_document && m_current >= 0 && m_current < m_statements.size();
    m_detail->setVisible(has);
    m_empty->setVisible(!has);
    m_empty->setText(m_statements.isEmpty() ? tr("No statements. Add one with +.")
                                            : tr("Select a statement to edit it."));
    if (!has) {
        hideSlotRows(0);
        m_shownSlots = 0;
        m_updating = false;
        return;
    }
    const Statement &st = m_statements[m_current];
    const int index = int(m_predicateIds.indexOf(st.predicateId));
    m_predicate->setCurrentIndex(index);
    if (index < 0)
        m_predicate->setEditText(m_document->names().predicate(st.predicateId));
    m_predicate->setEnabled(!m_readOnly);
    showArgs(st);
    m_updating = false;
}

void StatementList::updateButtons()
{
    const bool editable = m_document && !m_readOnly;
    const bool has = m_current >= 0 && m_current < m_statements.size();
    m_add->setEnabled(editable);
    m_remove->setEnabled(editable && has);
    m_up->setEnabled(editable && has && m_current > 0);
    m_down->setEnabled(editable && has && m_current + 1 < m_statements.size());
}

void StatementList::request(const QList<Statement> &statements, Change change, int current)
{
    if (statements == m_statements)
        return;
    // Kept until the owner shows the model again: a second signal for the same
    // change (Enter, then the focus leaving) then asks for nothing.
    m_statements = statements;
    m_current = current;
    Q_EMIT editRequested(statements, change);
}

void StatementList::addStatement()
{
    if (!m_document || m_readOnly)
        return;
    if (m_predicateIds.isEmpty()) {
        Q_EMIT refused(tr("The model has no predicates yet."));
        return;
    }
    // No statement the user did not choose: the predicate first.
    m_newPredicate->setText({});
    m_newRow->show();
    m_newPredicate->setFocus();
}

void StatementList::cancelNewStatement()
{
    if (m_newRow->isHidden())
        return;
    const bool hadFocus = m_newRow->isAncestorOf(QApplication::focusWidget());
    m_newPredicate->setText({});
    m_newRow->hide();
    if (hadFocus)
        m_add->setFocus();
}

void StatementList::newPredicateChosen(const QVariant &key)
{
    if (m_newRow->isHidden() || !m_document || m_readOnly)
        return;
    const QString text = m_newPredicate->text().trimmed();
    if (!key.isValid()) {
        if (text.isEmpty())
            cancelNewStatement();
        else
            Q_EMIT refused(tr("There is no predicate “%1”.").arg(text));
        return;
    }
    const Id id = key.toLongLong();
    // Each slot gets a parameter that fits it, else its type as a constant, to be replaced.
    const Statement st{id, keptArgs({}, m_slots.value(id))};
    const bool has = m_current >= 0 && m_current < m_statements.size();
    QList<Statement> statements = m_statements;
    const int at = has ? m_current + 1 : int(statements.size());
    statements.insert(at, st);
    m_list->setFocus();
    m_newPredicate->setText({});
    m_newRow->hide();
    request(statements, Change::Add, at);
}

void StatementList::removeCurrent()
{
    if (!m_document || m_readOnly || m_current < 0 || m_current >= m_statements.size())
        return;
    QList<Statement> statements = m_statements;
    statements.removeAt(m_current);
    request(statements, Change::Remove, std::min(m_current, int(statements.size()) - 1));
}

void StatementList::moveCurrent(int delta)
{
    const int to = m_current + delta;
    if (!m_document || m_readOnly || m_current < 0 || m_current >= m_statements.size() || to < 0 ||
        to >= m_statements.size())
        return;
    QList<Statement> statements = m_statements;
    statements.move(m_current, to);
    request(statements, Change::Move, to);
}

void StatementList::predicateActivated(int index)
{
    if (m_updating || index < 0 || index >= m_predicateIds.size() || m_current < 0 ||
        m_current >= m_statements.size())
        return;
    const Id id = m_predicateIds[index];
    const Statement &old = m_statements[m_current];
    if (old.predicateId == id)
        return;
    QList<Statement> statements = m_statements;
    statements[m_current] = {id, keptArgs(old.args, m_slots.value(id))};
    request(statements, Change::Edit, m_current);
}

void StatementList::predicateTyped()
{
    if (m_updating || m_current < 0 || m_current >= m_statements.size())
        return;
    const QString text = m_predicate->currentText().trimmed();
    const Id current = m_statements[m_current].predicateId;
    const int at = int(m_predicateIds.indexOf(current));
    if (at >= 0 && m_predicate->itemText(at) == text)
        return;
    const int index = m_predicate->findText(text, Qt::MatchExactly | Qt::MatchCaseSensitive);
    if (index >= 0) {
        predicateActivated(index);
        return;
    }
    Q_EMIT refused(text.isEmpty() ? tr("Type the name of a predicate.")
                                  : tr("There is no predicate “%1”.").arg(text));
    showCurrent();
}

} // namespace sema::ui
