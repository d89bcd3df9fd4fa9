#include "notationpane.h"

#include "document.h"
#include "notation/apply.h"
#include "notation/printer.h"
#include "notationhighlighter.h"

#include <QAction>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QScrollBar>
#include <QTextBlock>
#include <QTimer>
#include <QToolTip>
#include <QVBoxLayout>

#include <functional>
#include <optional>

namespace sema::ui {

namespace {

constexpr int CheckPauseMs = 300;
// Printing, highlighting and parsing 200 000 lines takes seconds after every edit.
constexpr int MaxGroupFactsAsText = 5000;

std::optional<notation::ElementType> elementType(ElementKind kind)
{
    switch (kind) {
    case ElementKind::Term:
        return notation::ElementType::Term;
    case ElementKind::Predicate:
        return notation::ElementType::Predicate;
    case ElementKind::Group:
        return notation::ElementType::Group;
    case ElementKind::Rule:
        return notation::ElementType::Rule;
    case ElementKind::Script:
        return notation::ElementType::Script;
    case ElementKind::Task:
        return notation::ElementType::Task;
    case ElementKind::None:
        break;
    }
    return std::nullopt;
}

} // namespace

// ---------------------------------------------------------------- NotationEdit

NotationEdit::NotationEdit(QWidget *parent)
    : QPlainTextEdit(parent)
    , m_highlighter(new NotationHighlighter(document()))
{
    QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    mono.setStyleHint(QFont::Monospace);
    mono.setFixedPitch(true);
    setFont(mono);
    setLineWrapMode(QPlainTextEdit::NoWrap);
    setTabChangesFocus(false);
    document()->setDocumentMargin(8);
}

NotationEdit::~NotationEdit() = default;

void NotationEdit::setError(int line, int column, const QString &message)
{
    m_errorLine = line;
    m_errorMessage = message;
    m_highlighter->setError(line, column, message);
}

bool NotationEdit::event(QEvent *event)
{
    if (event->type() == QEvent::ToolTip) {
        auto *help = static_cast<QHelpEvent *>(event);
        const QTextCursor c = cursorForPosition(viewport()->mapFromParent(help->pos()));
        if (m_errorLine > 0 && c.blockNumber() + 1 == m_errorLine)
            QToolTip::showText(help->globalPos(), m_errorMessage, this);
        else
            QToolTip::hideText();
        return true;
    }
    return QPlainTextEdit::event(event);
}

void NotationEdit::keyPressEvent(QKeyEvent *event)
{
    const bool tab = event->key() == Qt::Key_Tab, backtab = event->key() == Qt::Key_Backtab;
    if ((!tab && !backtab) || isReadOnly()) {
        QPlainTextEdit::keyPressEvent(event);
        return;
    }
    if (event->modifiers() & Qt::ControlModifier) {
        // QPlainTextEdit refuses to move the focus while it takes tabs itself.
        QWidget::focusNextPrevChild(tab && !(event->modifiers() & Qt::ShiftModifier));
        return;
    }
    QTextCursor c = textCursor();
    if (tab && !c.hasSelection()) {
        const int column = c.positionInBlock();
        c.insertText(QString(IndentWidth - column % IndentWidth, QLatin1Char(' ')));
        return;
    }
    indentLines(tab);
}

void NotationEdit::indentLines(bool in)
{
    QTextCursor c = textCursor();
    QTextBlock first = document()->findBlock(c.selectionStart());
    QTextBlock last = document()->findBlock(c.selectionEnd());
    // A selection that ends at the start of a line does not take that line.
    if (c.hasSelection() && last != first && c.selectionEnd() == last.position())
        last = last.previous();
    c.beginEditBlock(); // one Ctrl+Z undoes it
    for (QTextBlock b = first; b.isValid(); b = b.next()) {
        QTextCursor at(b);
        if (in) {
            at.insertText(QString(IndentWidth, QLatin1Char(' ')));
        } else {
            int spaces = 0;
            while (spaces < IndentWidth && spaces < b.length() - 1 &&
                   b.text().at(spaces) == QLatin1Char(' '))
                ++spaces;
            at.movePosition(QTextCursor::Right, QTextCursor::KeepAnchor, spaces);
            at.removeSelectedText();
        }
        if (b == last)
            break;
    }
    c.endEditBlock();
}

// ---------------------------------------------------------------- NotationPane

NotationPane::NotationPane(QWidget *parent)
    : QWidget(parent)
    , m_edit(new NotationEdit(this))
    , m_status(new QLabel(this))
    , m_apply(new QPushButton(tr("&Apply"), this))
    , m_revert(new QPushButton(tr("Re&vert"), this))
    , m_checkTimer(new QTimer(this))
{
    m_edit->setObjectName(QStringLiteral("notationText"));
    m_status->setObjectName(QStringLiteral("notationStatus"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_apply->setToolTip(tr("Apply the text to the model as one undoable edit (Ctrl+Enter)"));
    m_revert->setToolTip(tr("Show the element as it is in the model again"));

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_edit, 1);
    auto *row = new QHBoxLayout;
    row->addWidget(m_status, 1);
    row->addWidget(m_revert);
    row->addWidget(m_apply);
    layout->addLayout(row);

    // Ctrl+Enter (and Ctrl+Return on the main keyboard) while the text has the focus.
    auto *applyAction = new QAction(tr("Apply Text"), m_edit);
    applyAction->setShortcuts(
        {QKeySequence(Qt::CTRL | Qt::Key_Return), QKeySequence(Qt::CTRL | Qt::Key_Enter)});
    applyAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    addAction(applyAction);
    connect(applyAction, &QAction::triggered, this, &NotationPane::apply);
    connect(m_apply, &QPushButton::clicked, this, &NotationPane::apply);
    connect(m_revert, &QPushButton::clicked, this, &NotationPane::revert);

    m_checkTimer->setSingleShot(true);
    m_checkTimer->setInterval(CheckPauseMs);
    connect(m_checkTimer, &QTimer::timeout, this, &NotationPane::checkNow);
    connect(m_edit, &QPlainTextEdit::textChanged, this, [this] {
        updateButtons();
        m_checkTimer->start();
    });
    updateButtons();
}

NotationPane::~NotationPane() = default;

void NotationPane::setDocument(Document *document)
{
    m_document = document;
    showElement({});
}

bool NotationPane::tooLargeForText() const
{
    return m_document && m_element.kind == ElementKind::Group &&
           m_document->groupSizes().value(m_element.id) > MaxGroupFactsAsText;
}

QString NotationPane::definition() const
{
    if (!m_document || m_element.isNull())
        return {};
    if (m_element.kind == ElementKind::Group && tooLargeForText()) {
        const int facts = m_document->groupSizes().value(m_element.id);
        return QStringLiteral("# ") +
               tr("%1 has %n fact(s): too many to show as text. Edit them in the table "
                  "above; File ▸ Export ▸ Text Notation writes them all.",
                  nullptr, facts)
                   .arg(m_document->model().groupLabel(m_element.id)) +
               QLatin1Char('\n');
    }
    const QString text = printedBy(m_document->printer());
    return m_element.kind == ElementKind::Term ? text + groupHeldNote() : text;
}

QString NotationPane::printedBy(const notation::Printer &p) const
{
    const Model &m = m_document->model();
    switch (m_element.kind) {
    case ElementKind::Term:
        return p.term(m_element.id);
    case ElementKind::Predicate:
        return p.predicate(m_element.id);
    case ElementKind::Group:
        return p.group(m_element.id);
    case ElementKind::Rule:
        if (std::optional<Rule> r = m.rule(m_element.id))
            return p.rule(*r);
        break;
    case ElementKind::Script:
        if (std::optional<Script> s = m.script(m_element.id))
            return p.script(*s);
        break;
    case ElementKind::Task:
        if (std::optional<Task> t = m.task(m_element.id))
            return p.task(*t);
        break;
    case ElementKind::None:
        break;
    }
    return {};
}

void NotationPane::rebase(bool fresh)
{
    m_basis = {};
    if (!m_document || m_element.isNull() || isNew() || tooLargeForText())
        return;
    m_basis = m_document->model().basisOf(tableOf(m_element.kind), m_element.id);
    m_basisLanguage = m_document->notationLanguage();
    // As shown (the document's printer may not have heard of another client's
    // commit yet: then the Apply is refused, as it should be), or as it reads now.
    if (fresh)
        m_basis.text = printedNow();
    else if (m_element.kind == ElementKind::Term)
        m_basis.text = printedBy(m_document->printer());
    else
        m_basis.text = m_shown;
}

QString NotationPane::printedNow() const
{
    return printedBy(notation::Printer(m_document->model(), m_basisLanguage));
}

QString NotationPane::groupHeldNote() const
{
    // A term's entry lists the superclasses no group holds (as a dump prints it); the
    // others are facts of their groups, edited there or in the form. A comment says so.
    const Model &m = m_document->model();
    QStringList held;
    for (Id parent : m_document->superclasses(m_element.id)) {
        QStringList groups;
        bool printed = false; // an edge no group holds is in the entry itself
        for (Id predicate : m.classificationPredicates()) {
            const std::optional<Id> prop = m.findProp(predicate, {m_element.id, parent});
            if (!prop)
                continue;
            const QList<Membership> in = m_document->membershipsOfProp(*prop);
            printed = printed || in.isEmpty();
            for (const Membership &g : in)
                groups << m_document->names().group(g.groupId);
        }
        if (!printed && !groups.isEmpty())
            held << tr("%1 (in %2)")
                        .arg(m_document->termName(parent), groups.join(QStringLiteral(", ")));
    }
    if (held.isEmpty())
        return {};
    return QStringLiteral("  # ") +
           tr("also a subclass of %1: edit those in the group or the form")
               .arg(held.join(QStringLiteral(", "))) +
           QLatin1Char('\n');
}

QString NotationPane::templateText(ElementKind kind) const
{
    const Model &m = m_document->model();
    const notation::Printer &p = m_document->printer();
    const notation::Language lang = m_document->notationLanguage();
    // A free name: Base, Base-2, Base-3, …
    auto freeName = [](const QString &base, const std::function<bool(const QString &)> &taken) {
        QString name = base;
        for (int n = 2; taken(name); ++n)
            name = QStringLiteral("%1-%2").arg(base).arg(n);
        return name;
    };
    switch (kind) {
    case ElementKind::Predicate: {
        const QString name = freeName(QStringLiteral("НОВЫЙ-ПРЕДИКАТ"), [&](const QString &n) {
            return m.predicateId(n + QLatin1Char('_')).has_value();
        });
        return notation::spelling(notation::Keyword::Predicates, lang) + QStringLiteral(":\n  ") +
               m_document->names().predicateType(int(PredicateType::Property)) + QLatin1Char(' ') +
               name + QStringLiteral("_(") + m_document->termName(RootTermId) +
               QStringLiteral(")\n");
    }
    case ElementKind::Rule: {
        Rule r;
        r.typeId = m_newRuleType;
        r.name = freeName(r.typeId == int(RuleType::Logic) ? QStringLiteral("Новое-правило")
                          : r.typeId == int(RuleType::Event) ? QStringLiteral("Новое-событие")
                                                             : QStringLiteral("Новое-действие"),
                          [&](const QString &n) { return m.ruleId(n).has_value(); });
        r.params << RuleParam{RootTermId, QStringLiteral("?x")};
        return p.rule(r);
    }
    case ElementKind::Script: {
        Script sc;
        sc.name = freeName(QStringLiteral("Новый-план"),
                           [&](const QString &n) { return m.scriptId(n).has_value(); });
        return p.script(sc);
    }
    case ElementKind::Task: {
        Task t;
        t.name = freeName(QStringLiteral("Новая-задача"),
                          [&](const QString &n) { return m.taskId(n).has_value(); });
        return p.task(t);
    }
    default:
        return {};
    }
}

void NotationPane::showNew(ElementKind kind, int ruleType)
{
    showElement({});
    m_newRuleType = ruleType;
    if (!m_document || m_document->isReadOnly())
        return;
    m_element = {kind, 0};
    m_shown.clear(); // a template is new text: Ctrl+Enter creates the element
    m_edit->setReadOnly(false);
    m_edit->setPlainText(templateText(kind));
    setStatus(tr("A new element: edit the text, then Ctrl+Enter creates it."), false);
    m_edit->setFocus();
    updateButtons();
}

void NotationPane::showElement(const ElementRef &element)
{
    m_element = element;
    m_stale = false;
    m_shown = definition();
    rebase(false);
    m_edit->setPlainText(m_shown);
    m_edit->setReadOnly(!m_document || m_document->isReadOnly() || element.isNull() ||
                        tooLargeForText());
    m_edit->setError(0, 0, {});
    m_checkTimer->stop();
    setStatus({}, false);
    updateButtons();
}

void NotationPane::refresh()
{
    if (m_element.isNull() || isNew())
        return;
    if (!isModified()) {
        const int position = m_edit->textCursor().position();
        const int scroll = m_edit->verticalScrollBar()->value();
        showElement(m_element);
        QTextCursor c = m_edit->textCursor();
        c.setPosition(std::min(position, int(m_edit->document()->characterCount() - 1)));
        m_edit->setTextCursor(c);
        m_edit->verticalScrollBar()->setValue(scroll);
        return;
    }
    // Only a change the pane has not yet told of (a refused Apply told of it).
    if (definition() != m_shown && !m_basis.table.isEmpty() && printedNow() != m_basis.text) {
        m_stale = true;
        setStatus(tr("The element was changed elsewhere; your text is kept. Revert to see the "
                     "model's version."),
                  false);
    }
    checkNow();
}

bool NotationPane::isModified() const
{
    return m_edit->toPlainText() != m_shown;
}

QString NotationPane::statusText() const
{
    return m_status->text();
}

void NotationPane::setStatus(const QString &text, bool error)
{
    m_status->setText(text);
    m_status->setToolTip(text); // a long message may be cut to the lines the pane has
    m_status->setStyleSheet(error ? QStringLiteral("QLabel { color: #c62828; }") : QString());
}

void NotationPane::updateButtons()
{
    const bool editable =
        m_document && !m_document->isReadOnly() && !m_element.isNull() && !tooLargeForText();
    m_apply->setEnabled(editable && isModified());
    m_revert->setEnabled(editable && (isModified() || m_stale));
}

void NotationPane::checkNow()
{
    m_checkTimer->stop();
    const std::optional<notation::ElementType> type = elementType(m_element.kind);
    if (!m_document || !type || !isModified()) {
        m_edit->setError(0, 0, {});
        if (!m_stale)
            setStatus({}, false);
        return;
    }
    const Status s =
        notation::checkDefinition(m_document->model(), *type, m_element.id, m_edit->toPlainText());
    if (s) {
        m_edit->setError(0, 0, {});
        setStatus(m_stale ? statusText() : tr("Ctrl+Enter applies the text."), false);
        return;
    }
    const std::optional<notation::TextPosition> at = notation::errorPosition(s.error());
    if (at)
        m_edit->setError(at->line, at->column, at->message);
    else
        m_edit->setError(0, 0, {});
    setStatus(s.error(), true);
}

bool NotationPane::apply()
{
    const std::optional<notation::ElementType> type = elementType(m_element.kind);
    if (!m_document || !type || m_document->isReadOnly() || !isModified())
        return false;
    Model &model = m_document->model();
    if (!isNew() && !m_basis.table.isEmpty()) {
        // Refused, inside the edit's transaction, if another client changed the
        // element since it was shown: the text would silently undo that change.
        Model::Basis basis = m_basis;
        basis.textNow = [this] {
            return printedNow();
        };
        model.expectBasis(std::move(basis));
    }
    const Result<Edit> edit =
        notation::applyDefinition(model, *type, m_element.id, m_edit->toPlainText());
    model.clearBasis();
    if (!edit) {
        const std::optional<notation::TextPosition> at = notation::errorPosition(edit.error());
        if (at)
            m_edit->setError(at->line, at->column, at->message);
        setStatus(m_document->sentence(edit.error()), true);
        // Refused as stale (the text itself is fine, but the element has changed
        // since): the user has now been told, and a second Apply is based on the
        // element as it reads now.
        if (!isNew() && model.refusedAsStale()) {
            rebase(true);
            m_shown = definition();
            m_stale = true; // the message stays, as a "changed elsewhere" one does
            updateButtons();
        }
        return false;
    }
    const ElementRef applied{m_element.kind, edit->id ? edit->id : m_element.id};
    // Shown as printed now (the printer's layout), so the pane is not "modified".
    m_element = applied;
    m_shown = m_edit->toPlainText(); // refresh() from the change notice reprints it
    if (Status s = m_document->perform(edit); !s) {
        setStatus(s.error(), true);
        return false;
    }
    showElement(applied);
    setStatus(tr("Applied: %1").arg(edit->description), false);
    Q_EMIT elementApplied(applied);
    return true;
}

void NotationPane::revert()
{
    if (isNew())
        showNew(m_element.kind, m_newRuleType);
    else
        showElement(m_element);
}

} // namespace sema::ui
