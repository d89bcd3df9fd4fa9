#pragma once

#include "model/types.h"

#include <QList>
#include <QWidget>

class QCheckBox;
class QLabel;
class QToolButton;
class QVBoxLayout;

namespace sema::ui {

class Document;
class FactPicker;

// A list of facts as the notation prints them, each with its control flag
// (shown when the list has one: a script's facts, not a task's goal) and a
// button that removes it, and a fact picker under them to add one. It shows;
// the form that owns it makes the edits its signals ask for.
class FactList final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(FactList)

public:
    explicit FactList(QWidget *parent = nullptr);
    ~FactList() override;

    void setDocument(const Document *document);
    // Reuses the rows it has, so the focus stays where it was after an edit.
    void setFacts(const QList<ScriptFact> &facts);
    void setControlShown(bool shown);
    void setEditable(bool editable);
    void setEmptyText(const QString &text);

    int count() const { return int(m_facts.size()); }
    Id propAt(int row) const { return m_facts.value(row).propId; }
    QLabel *factLabel(int row) const { return m_rows.value(row).text; }
    QCheckBox *controlBox(int row) const { return m_rows.value(row).control; }
    QToolButton *removeButton(int row) const { return m_rows.value(row).remove; }
    FactPicker *picker() const { return m_picker; }
    // Focuses the row of the fact (its control box, else its remove button).
    bool focusRow(int row);
    bool focusProp(Id prop);

Q_SIGNALS:
    void controlToggled(int row, bool control);
    void removeRequested(int row);
    void factChosen(sema::Id predicate, const QList<sema::Id> &terms);

private:
    struct Row
    {
        QWidget *widget = nullptr;
        QLabel *text = nullptr;
        QCheckBox *control = nullptr;
        QToolButton *remove = nullptr;
    };
    Row makeRow();

    const Document *m_document = nullptr;
    QList<ScriptFact> m_facts;
    QList<Row> m_rows;
    QVBoxLayout *m_rowsLayout;
    QLabel *m_empty;
    FactPicker *m_picker;
    bool m_controlShown = true;
    bool m_editable = true;
};

} // namespace sema::ui
