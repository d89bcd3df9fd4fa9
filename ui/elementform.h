#pragma once

#include "check/diagnostic.h"
#include "document.h"
#include "elementref.h"
#include "model/model.h"

#include <QWidget>

class QLabel;
class QLineEdit;
class QVBoxLayout;

namespace sema::ui {

// The form of one kind of element: the fields of the paper's tables for it,
// each edit made through the model and recorded by the document (undoable).
// A refused edit keeps the form as it was and says why in a line at the top.
class ElementForm : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ElementForm)

public:
    // Every element has a name and a description: the base makes both fields
    // (named kind + "Name" and kind + "Desc"); the form lays them out.
    ElementForm(const QString &kind, const QString &descPlaceholder, QWidget *parent = nullptr);
    ~ElementForm() override;

    void setDocument(Document *document);
    Document *document() const { return m_document; }
    // Shows the element (of this form's kind) with the given ID.
    void showElement(Id id);
    Id elementId() const { return m_id; }
    // Reads the element again (after an edit, an undo, a change of language).
    virtual void refresh() = 0;
    // Moves the keyboard focus to the field a diagnostic names; false when the
    // form has no such field. The name and the description are handled here.
    bool focusField(const check::Field &field);
    // F2: the name field, selected.
    void startRename();
    QLineEdit *nameEdit() const { return m_name; }
    QLineEdit *descEdit() const { return m_desc; }

Q_SIGNALS:
    // The user asked to go to another element (a double-click on a superclass, …).
    void openElement(const sema::ui::ElementRef &element);

protected:
    // Editing a field finished (Enter, or the focus left it): record the change.
    virtual void applyName() = 0;
    virtual void applyDesc() = 0;
    // focusField for the form's own parts (not the name or the description).
    virtual bool focusPart(const check::Field &field) = 0;
    // Shows the element's name and description, read-only when the document is.
    // A field already showing its text is left alone: a refresh after an edit keeps
    // its cursor and selection (the name selected for a rename stays selected).
    void showNameAndDesc(const QString &name, const QString &desc);
    // Another element is shown: forget what was typed or set for the last one and
    // not recorded (a filter, a picker's text, a value for the next edit), which
    // would otherwise act on this one unseen.
    virtual void clearInput() {}
    // The form's fields go in here, under the message line.
    QVBoxLayout *body() const { return m_body; }
    // Records the edit; on failure shows the message and refreshes the form.
    bool perform(const Result<Edit> &edit);
    // One edit per item, recorded as one undoable step (a single item keeps its
    // own description).
    template<class T, class EditOne>
    bool performEach(const QString &description, const QList<T> &items, EditOne editOne)
    {
        if (items.size() == 1)
            return perform(editOne(items.first()));
        return perform(model().edit(description, [&](Writer &) -> Result<Id> {
            for (const T &item : items)
                if (Result<Edit> e = editOne(item); !e)
                    return Error{e.error()};
            return elementId();
        }));
    }
    Model &model() const;
    // Lets how change a copy of the element and records update(copy) when it did;
    // how returns false to give up. True when there was nothing to do or the edit was made.
    template<class T, class How, class Update>
    bool changeElement(const std::optional<T> &current, How how, Update update)
    {
        if (!current || !m_document || m_document->isReadOnly())
            return false;
        T changed = *current;
        if (!how(changed))
            return false;
        if (changed == *current)
            return true;
        return perform(update(changed));
    }
    void showMessage(const QString &message);
    void clearMessage();
    // Scrolls the editor so that the message line is in view, and the field the
    // user acted in (near) too as far as both fit: a refusal read at the top of a
    // long form while the user looks at its bottom would go unseen.
    void revealMessage(QWidget *near);

private:
    // Applies a typed name or description, held to the row the user saw when
    // they began typing (Model::expectBasis): another client's edit of the
    // element meanwhile refuses it instead of being overwritten unseen.
    void applyField(QLineEdit *field);

    Document *m_document = nullptr;
    Id m_id = 0;
    QString m_table; // the element's own table: Terms, Rules, …
    Model::Basis m_basis;
    QLabel *m_message;
    QVBoxLayout *m_body;
    QLineEdit *m_name;
    QLineEdit *m_desc;
};

} // namespace sema::ui
