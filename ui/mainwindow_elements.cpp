// The main window's model and elements: the document it shows, the views it
// refreshes after each edit, the element shown and the way back to it, and the
// edits it makes itself (create, delete, a superclass dropped in the tree).
#include "changehistory.h"
#include "classgraph.h"
#include "document.h"
#include "elementeditor.h"
#include "fieldundo.h"
#include "mainwindow.h"
#include "navigator.h"
#include "navigatorpage.h"
#include "plandebugger.h"
#include "problemsdock.h"
#include "store/changeset.h"
#include "store/database.h"
#include "summaryview.h"
#include "tableinspector.h"
#include "tasksdock.h"

#include <QAction>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSqlDriver>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTimer>
#include <QUndoGroup>
#include <QUndoStack>

#include <utility>

namespace sema::ui {

namespace {
constexpr int MaxHistory = 100; // elements to go back to
} // namespace

// ---------------------------------------------------------------- document

void MainWindow::setDocument(std::unique_ptr<Document> document)
{
    m_problems->clear();
    m_tasks->setDocument(nullptr);
    m_navigator->setDocument(nullptr);
    m_editor->setDocument(nullptr);
    m_summary->setDocument(nullptr);
    m_graph->setModel(nullptr);
    m_tables->setDatabase(nullptr);
    m_planDebugger->setDocument(nullptr);
    m_changeHistory->setDocument(nullptr);
    if (m_document)
        m_undoGroup->removeStack(m_document->undoStack());
    m_document = std::move(document);
    m_history.clear();
    m_historyPos = -1;
    m_central->setCurrentWidget(m_summary);
    if (m_document) {
        m_document->setNotationLanguage(m_englishNotationAction->isChecked()
                                            ? notation::Language::English
                                            : notation::Language::Russian);
        applyPreferences();
        m_undoGroup->addStack(m_document->undoStack());
        m_undoGroup->setActiveStack(m_document->undoStack());
        connect(m_document.get(), &Document::changed, this, &MainWindow::onDocumentChanged);
        connect(m_document.get(), &Document::externallyChanged, this,
                &MainWindow::onExternalChange);
        connect(m_document.get(), &Document::editFailed, this, [this](const QString &message) {
            showError(tr("Cannot Undo or Redo"), tr("The model file refused the change."), message);
        });
        m_summary->setDocument(m_document.get());
        m_editor->setDocument(m_document.get());
        m_navigator->setDocument(m_document.get());
        m_graph->setModel(&m_document->model());
        m_tables->setDatabase(&m_document->database());
        m_problems->startFullCheck(m_document->path());
        m_tasks->setDocument(m_document.get());
        m_planDebugger->setDocument(m_document.get());
        m_changeHistory->setDocument(m_document.get());
    }
    const bool showBanner = m_document && m_document->isReadOnly();
    m_banner->setVisible(showBanner);
    if (showBanner) {
        m_bannerText->setText(m_document->readOnlyReason());
        m_bannerButton->setVisible(m_document->isPaperSchema());
    }
    m_problemCounts->clear();
    m_taskCounts->clear();
    m_recheckWhenDone = false;
    if (m_document) {
        m_externalCheck->start();
        // On a server another client's commit is announced at once (PostgreSQL's
        // NOTIFY); the timer stays, for files and as the fallback.
        if (m_document->database().listenForCommits())
            connect(
                m_document->database().sql().driver(), &QSqlDriver::notification, m_document.get(),
                [this](const QString &, QSqlDriver::NotificationSource source, const QVariant &) {
                    if (source == QSqlDriver::OtherSource)
                        lookForExternalChanges();
                });
    } else {
        m_externalCheck->stop();
    }
    updateTitle();
    updateActions();
}

void MainWindow::showInGraph(const ElementRef &element)
{
    // The terms the element is about: a term itself, a predicate's slot types, a
    // rule's parameter types (and fixed constants); other elements show the hint.
    QList<Id> terms;
    QString title;
    const Model &m = m_document->model();
    if (element.kind == ElementKind::Term) {
        terms << element.id;
    } else if (element.kind == ElementKind::Predicate) {
        if (const std::optional<Predicate> p = m.predicate(element.id)) {
            terms = p->slots;
            title = p->name;
        }
    } else if (element.kind == ElementKind::Rule) {
        if (const std::optional<Rule> r = m.rule(element.id)) {
            for (const RuleParam &param : r->params)
                terms << param.typeTermId;
            title = r->name;
        }
    }
    terms.removeAll(0);
    m_graph->showTerms(terms, title);
}

void MainWindow::onDocumentChanged(const ChangeSet &changes, bool forward)
{
    // Every edit, in order: the checker's incremental update must see each one.
    m_problems->applyEdit(changes, forward);
    m_fieldUndo->typingRecorded();
    m_changedParts |= m_document->partsOf(changes);
    scheduleRefresh();
}

void MainWindow::onExternalChange()
{
    // The incremental check follows this window's own edits only: check it all
    // again; after the one running, if any (it may have read the file before the
    // change), rather than restarting it at each of a busy program's commits.
    if (m_problems->isChecking())
        m_recheckWhenDone = true;
    else
        m_problems->startFullCheck(m_document->path());
    m_changedParts |= Document::Part::Everything;
    scheduleRefresh();
    statusBar()->showMessage(tr("Another program changed the model; the views show it as it "
                                "is now. Text you had not applied is kept."),
                             StatusMessageMs);
}

void MainWindow::scheduleRefresh()
{
    // The views read the model again once the edit (and any others queued) is done:
    // never from inside the widget that made the edit.
    if (m_refreshPending)
        return;
    m_refreshPending = true;
    QTimer::singleShot(0, this, &MainWindow::refreshViews);
}

void MainWindow::refreshViews()
{
    m_refreshPending = false;
    const Document::Parts changed = std::exchange(m_changedParts, {});
    if (!m_document)
        return;
    m_navigator->refresh(changed);
    ElementRef shown = currentElement();
    if (!shown.isNull() && m_document->presence(shown) == Document::Presence::Missing) {
        // Its creation was undone: nothing is left to edit.
        showElement({});
        shown = {};
    }
    followInNavigator();
    if (!shown.isNull())
        m_editor->refresh();
    m_summary->refresh();
    if (!shown.isNull())
        showInGraph(shown); // a rule's parameter types may have changed
    else
        m_graph->refresh();
    m_tables->refresh();
    m_changeHistory->refresh();
    m_planDebugger->modelChanged(
        bool(changed & ~Document::Parts(Document::Part::Scripts | Document::Part::Tasks)));
    updateTitle();
}

void MainWindow::showPlanDebugger(Id task)
{
    m_planDebugger->show();
    m_planDebugger->raise();
    m_planDebugger->activateWindow();
    if (task)
        m_planDebugger->planTask(task);
}

void MainWindow::updateTitle()
{
    const bool open = m_document != nullptr;
    m_readOnlyLabel->setVisible(open && m_document->isReadOnly());
    if (!open) {
        setWindowFilePath({});
        setWindowTitle(QStringLiteral("Sema"));
        setWindowModified(false);
        return;
    }
    setWindowFilePath(m_document->path());
    setWindowTitle(tr("%1[*] — Sema").arg(m_document->fileName()));
    // Every edit is already in the file: "modified" means changed since it was opened.
    setWindowModified(!m_document->undoStack()->isClean());
}

// ---------------------------------------------------------------- elements

ElementRef MainWindow::currentElement() const
{
    return m_central->currentWidget() == m_editor ? m_editor->element() : ElementRef{};
}

void MainWindow::showElement(const ElementRef &element)
{
    // Switching the central page moves the keyboard focus, and a list that gets the
    // focus selects its first row: that selection arrives here while the switch is
    // still under way. It is kept and shown once the switch is done.
    m_pendingElement = element;
    if (m_showingElement)
        return;
    m_showingElement = true;
    ElementRef shown;
    do {
        shown = m_pendingElement;
        if (!m_document || shown.isNull()) {
            m_central->setCurrentWidget(m_summary);
        } else {
            m_editor->showElement(shown);
            m_central->setCurrentWidget(m_editor);
            showInGraph(shown);
        }
    } while (!(shown == m_pendingElement));
    m_showingElement = false;
    m_changeHistory->setElement(shown);
    if (!shown.isNull() && !m_walkingHistory) {
        if (m_historyPos < 0 || !(m_history.value(m_historyPos) == shown)) {
            m_history.resize(m_historyPos + 1);
            m_history << shown;
            if (m_history.size() > MaxHistory)
                m_history.removeFirst();
            m_historyPos = m_history.size() - 1;
        }
    }
    updateActions();
}

void MainWindow::openElement(const ElementRef &element)
{
    if (!m_document || element.isNull())
        return;
    // A new element is in the lists only once they have been read again.
    if (m_refreshPending)
        refreshViews();
    // The navigator's selection shows it; when no row can (a deleted element), show it anyway.
    if (m_document->presence(element) == Document::Presence::Missing)
        return; // undone since it was listed (the history, a problem of the last check)
    if (!m_navigator->selectElement(element) || !(currentElement() == element))
        showElement(element);
    followInNavigator();
}

void MainWindow::followInNavigator()
{
    // The navigator's current row is the element in the editor, or none: a row left on
    // another element (when the filter hides the one shown) would ignore a click.
    const ElementRef shown = currentElement();
    if (shown.isNull() || m_navigator->currentElement() == shown)
        return;
    if (!m_navigator->selectElement(shown, true))
        m_navigator->page(Navigator::pageOf(shown.kind))->clearSelection(true);
}

void MainWindow::goBack()
{
    if (m_historyPos <= 0)
        return;
    m_walkingHistory = true;
    openElement(m_history[--m_historyPos]);
    m_walkingHistory = false;
    updateActions();
}

void MainWindow::goForward()
{
    if (m_historyPos < 0 || m_historyPos + 1 >= m_history.size())
        return;
    m_walkingHistory = true;
    openElement(m_history[++m_historyPos]);
    m_walkingHistory = false;
    updateActions();
}

void MainWindow::openProblem(const check::ElementRef &element, const check::Field &field)
{
    if (!m_document)
        return;
    ElementRef target;
    check::Field focus = field;
    switch (element.kind) {
    case check::Kind::Model:
        m_central->setCurrentWidget(m_summary);
        return;
    case check::Kind::Term:
        target = {ElementKind::Term, element.id};
        break;
    case check::Kind::Predicate:
        target = {ElementKind::Predicate, element.id};
        break;
    case check::Kind::Group:
        target = {ElementKind::Group, element.id};
        if (element.member != 0)
            focus = {check::Part::Member, element.member, 0};
        break;
    case check::Kind::Prop: {
        // A prop has no editor of its own: the first group it is in, else its first term.
        const QList<Membership> in = m_document->membershipsOfProp(element.id);
        if (!in.isEmpty()) {
            target = {ElementKind::Group, in.first().groupId};
            focus = {check::Part::Member, element.id, 0};
        } else if (std::optional<Prop> p = m_document->model().prop(element.id);
                   p && !p->terms.isEmpty()) {
            target = {ElementKind::Term, p->terms.first()};
            focus = {};
        }
        break;
    }
    case check::Kind::Rule:
        target = {ElementKind::Rule, element.id};
        break;
    case check::Kind::Script:
        target = {ElementKind::Script, element.id};
        break;
    case check::Kind::Task:
        target = {ElementKind::Task, element.id};
        break;
    }
    if (target.isNull())
        return;
    openElement(target);
    m_editor->focusField(focus);
}

bool MainWindow::deleteCurrentElement()
{
    const ElementRef e = currentElement();
    if (!m_document || m_document->isReadOnly() || e.isNull())
        return false;
    Model &m = m_document->model();
    Result<Edit> edit = Error{QString()};
    switch (e.kind) {
    case ElementKind::Term:
        edit = m.deleteTerm(e.id);
        break;
    case ElementKind::Predicate:
        edit = m.deletePredicate(e.id);
        break;
    case ElementKind::Group:
        edit = m.deleteGroup(e.id);
        break;
    case ElementKind::Rule:
        edit = m.deleteRule(e.id);
        break;
    case ElementKind::Script:
        edit = m.deleteScript(e.id);
        break;
    case ElementKind::Task:
        edit = m.deleteTask(e.id);
        break;
    case ElementKind::None:
        return false;
    }
    if (Status s = m_document->perform(edit); !s) {
        showError(tr("Cannot Delete"), tr("The element was not deleted."), s.error());
        return false;
    }
    statusBar()->showMessage(
        tr("%1. Undo (%2) brings it back.")
            .arg(edit->description, m_undoAction->shortcut().toString(QKeySequence::NativeText)),
        StatusMessageMs);
    return true;
}

void MainWindow::revertChange(qint64 entry)
{
    if (!m_document)
        return;
    const Result<Edit> edit = m_document->model().revertChange(entry);
    if (Status s = m_document->perform(edit); !s) {
        showError(tr("Cannot Revert"), tr("Change #%1 was not reverted.").arg(entry), s.error());
        return;
    }
    statusBar()->showMessage(
        tr("%1. Undo (%2) brings it back.")
            .arg(edit->description, m_undoAction->shortcut().toString(QKeySequence::NativeText)),
        StatusMessageMs);
}

void MainWindow::onSuperclassDropped(Id child, Id oldParent, Id parent, bool move)
{
    if (!m_document || child == parent)
        return;
    Model &m = m_document->model();
    Result<Edit> edit = Error{QString()};
    if (move && oldParent != 0 && oldParent != parent) {
        edit = m.edit(tr("Move %1 from %2 to %3")
                          .arg(m_document->termName(child), m_document->termName(oldParent),
                               m_document->termName(parent)),
                      [&](Writer &) -> Result<Id> {
                          if (Result<Edit> add = m.addSuperclass(child, parent); !add)
                              return Error{add.error()};
                          if (Result<Edit> remove = m.removeSuperclass(child, oldParent); !remove)
                              return Error{remove.error()};
                          return child;
                      });
    } else {
        edit = m.addSuperclass(child, parent);
    }
    if (Status s = m_document->perform(edit); !s)
        showError(tr("Cannot Classify"),
                  tr("%1 was not made a subclass of %2.")
                      .arg(m_document->termName(child), m_document->termName(parent)),
                  s.error());
    else
        statusBar()->showMessage(edit->description, StatusMessageMs);
}

void MainWindow::createElement(ElementKind kind)
{
    if (!m_document || m_document->isReadOnly())
        return;
    Model &m = m_document->model();
    // A new element gets a free name and opens with its name selected, ready to type over.
    const QString base = kind == ElementKind::Term ? tr("New-term") : tr("New-group");
    QString name = base;
    for (int n = 2;
         kind == ElementKind::Term ? m.termId(name).has_value() : m.groupId(name).has_value(); ++n)
        name = QStringLiteral("%1-%2").arg(base).arg(n);
    Result<Edit> edit = Error{QString()};
    if (kind == ElementKind::Term) {
        // Under the term shown, when one is: that is where a new term usually goes.
        const ElementRef shown = currentElement();
        const Id parent = shown.kind == ElementKind::Term ? shown.id : RootTermId;
        edit = m.edit(tr("Create term %1").arg(name), [&](Writer &) -> Result<Id> {
            Result<Edit> created = m.createTerm(name);
            if (!created)
                return Error{created.error()};
            if (Result<Edit> e = m.addSuperclass(created->id, parent); !e)
                return Error{e.error()};
            return created->id;
        });
    } else {
        edit = m.createGroup(name);
    }
    if (Status s = m_document->perform(edit); !s) {
        showError(tr("Cannot Create"), tr("The element was not created."), s.error());
        return;
    }
    refreshViews();
    openElement({kind, edit->id});
    m_editor->startRename();
}

void MainWindow::writeNewElement(ElementKind kind, int ruleType)
{
    if (!m_document || m_document->isReadOnly())
        return;
    m_navigator->page(Navigator::pageOf(kind))->clearSelection();
    m_central->setCurrentWidget(m_editor);
    m_editor->showNew(kind, ruleType);
}

void MainWindow::setEnglishNotation(bool english)
{
    if (!m_document)
        return;
    m_document->setNotationLanguage(english ? notation::Language::English
                                            : notation::Language::Russian);
    m_editor->refresh();
}

} // namespace sema::ui
