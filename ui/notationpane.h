#pragma once

#include "elementref.h"
#include "model/model.h"
#include "notation/keywords.h"

#include <QPlainTextEdit>

class QLabel;
class QPushButton;
class QTimer;

namespace sema::notation {
class Printer;
}

namespace sema::ui {

class Document;
class NotationHighlighter;

// The notation editor: shows the tooltip of the error under the mouse.
class NotationEdit final : public QPlainTextEdit
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(NotationEdit)

public:
    explicit NotationEdit(QWidget *parent = nullptr);
    ~NotationEdit() override;
    void setError(int line, int column, const QString &message);
    NotationHighlighter *highlighter() const { return m_highlighter; }
    const QString &errorMessage() const { return m_errorMessage; }

    // The notation indents by two spaces.
    static constexpr int IndentWidth = 2;

protected:
    bool event(QEvent *event) override;
    // Tab and Shift+Tab indent and unindent the line or the selected lines with
    // spaces (a tab character is not notation); Ctrl+Tab and Ctrl+Shift+Tab move
    // the focus on, as Tab does elsewhere.
    void keyPressEvent(QKeyEvent *event) override;

private:
    void indentLines(bool in);

    NotationHighlighter *m_highlighter;
    int m_errorLine = 0;
    QString m_errorMessage;
};

// One element in the paper's notation, editable: highlighted as you type,
// checked against the model a moment after you stop (the error underlined,
// its message in the tooltip and under the text), and applied with
// Ctrl+Enter as one undoable edit. An edit made elsewhere while the text has
// unapplied changes does not overwrite them: the pane says so and offers Revert.
class NotationPane final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(NotationPane)

public:
    explicit NotationPane(QWidget *parent = nullptr);
    ~NotationPane() override;

    void setDocument(Document *document);
    // Shows the element's definition; a null element empties the pane.
    void showElement(const ElementRef &element);
    // A new element of the kind, from a template: applying the text creates it.
    void showNew(ElementKind kind, int ruleType = int(RuleType::Action));
    bool isNew() const { return !m_element.isNull() && m_element.id == 0; }
    // After the model changed: the new definition, unless the user's text has
    // unapplied changes.
    void refresh();
    // Applies the text; false (and the message shown) when the model refused it.
    bool apply();
    void revert();
    bool isModified() const;
    // Checks the text now, without waiting for the typing pause.
    void checkNow();

    NotationEdit *editor() const { return m_edit; }
    QString statusText() const;

Q_SIGNALS:
    // Applying created or renamed an element: the editor should show it.
    void elementApplied(const sema::ui::ElementRef &element);

private:
    QString definition() const;
    // The element's text as the printer gives it, without the pane's notes: what
    // an apply is held to (Model::Basis) when another client edits the element.
    QString printedBy(const notation::Printer &printer) const;
    // The basis of an Apply: the element as shown, or (fresh) as it reads now.
    void rebase(bool fresh);
    // The element's text now, from a printer of its own, in the basis's language.
    QString printedNow() const;
    QString templateText(ElementKind kind) const;
    // For a term: the superclass edges its groups hold, which its entry does not list.
    QString groupHeldNote() const;
    // A group with more facts than a text pane serves well: shown in its table only.
    bool tooLargeForText() const;
    void setStatus(const QString &text, bool error);
    void updateButtons();

    Document *m_document = nullptr;
    ElementRef m_element;
    QString m_shown; // the definition as printed when shown: what "modified" compares to
    bool m_stale = false;
    Model::Basis m_basis; // what the shown text was printed from
    notation::Language m_basisLanguage = notation::Language::Russian;
    int m_newRuleType = int(RuleType::Action);
    NotationEdit *m_edit;
    QLabel *m_status;
    QPushButton *m_apply;
    QPushButton *m_revert;
    QTimer *m_checkTimer;
};

} // namespace sema::ui
