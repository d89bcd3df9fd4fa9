#pragma once

#include "check/diagnostic.h"
#include "elementref.h"

#include <QWidget>

class QLabel;
class QScrollArea;
class QSplitter;
class QStackedWidget;

namespace sema::ui {

class Document;
class ElementForm;
class GroupForm;
class NotationPane;
class PredicateForm;
class RuleForm;
class ScriptForm;
class TaskForm;
class TermForm;

// The editor area: the selected element's title, its form (the fields of the
// paper's tables for it) and, under it, the same element in the paper's
// notation, editable. Both edit the model through the document, so either
// shows what the other did.
class ElementEditor final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ElementEditor)

public:
    explicit ElementEditor(QWidget *parent = nullptr);
    ~ElementEditor() override;

    void setDocument(Document *document);
    void showElement(const ElementRef &element);
    // A new predicate, rule, script or task, written in the text pane from a template.
    void showNew(ElementKind kind, int ruleType = int(RuleType::Action));
    // Reads the element again (after an edit, an undo, a change of language).
    void refresh();
    const ElementRef &element() const { return m_element; }
    // Focuses the field a diagnostic names (the form's, else the text).
    void focusField(const check::Field &field);
    // F2: rename in the form.
    void startRename();

    TermForm *termForm() const { return m_termForm; }
    GroupForm *groupForm() const { return m_groupForm; }
    RuleForm *ruleForm() const { return m_ruleForm; }
    PredicateForm *predicateForm() const { return m_predicateForm; }
    ScriptForm *scriptForm() const { return m_scriptForm; }
    TaskForm *taskForm() const { return m_taskForm; }
    NotationPane *notationPane() const { return m_notation; }
    // The form's scroll area (the form scrolls when the window is small).
    QScrollArea *formScrollArea() const { return m_formScroll; }

Q_SIGNALS:
    void openElement(const sema::ui::ElementRef &element);

private:
    ElementForm *currentForm() const;
    QList<ElementForm *> forms() const;
    // The room the form and the text get: a term's text is a line, a rule's is all of it.
    void layoutFor(ElementKind kind, bool hasForm);
    void splitFor(ElementKind kind);
    // Scrolls the form so that the field with the focus shows (once laid out again).
    void revealFocus(QWidget *field);

    Document *m_document = nullptr;
    ElementRef m_element;
    QLabel *m_icon;
    QLabel *m_title;
    QLabel *m_subtitle;
    QSplitter *m_splitter;
    QScrollArea *m_formScroll;
    QStackedWidget *m_forms;
    TermForm *m_termForm;
    GroupForm *m_groupForm;
    RuleForm *m_ruleForm;
    PredicateForm *m_predicateForm;
    ScriptForm *m_scriptForm;
    TaskForm *m_taskForm;
    NotationPane *m_notation;
};

} // namespace sema::ui
