#pragma once

#include "model/types.h"
#include "util/result.h"

#include <QList>
#include <QWidget>

#include <functional>
#include <optional>
#include <utility>

class QHBoxLayout;
class QLabel;
class QPushButton;

namespace sema {
class Model;
}

namespace sema::ui {

class Document;
class NameChooser;
class TermPicker;

// Chooses one fact, PREDICATE(Term1, …, TermN): the predicate by name (with
// completion), then one term picker per slot of that predicate, offering only
// the terms that fit the slot's type-term. Enter moves from the predicate to
// the first slot and from slot to slot; Enter in the last slot, or the Add
// button, sends factChosen when every slot names a fitting term, and otherwise
// says, under the fields, what is wrong.
class FactPicker final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(FactPicker)

public:
    explicit FactPicker(QWidget *parent = nullptr);
    ~FactPicker() override;

    // Offers the document's predicates (those accept takes, when given). Keeps
    // what is typed: call it again after every edit of the model.
    void setDocument(const Document *document,
                     const std::function<bool(const Predicate &)> &accept = {});
    // The predicate and the terms, when the predicate is known and every slot is valid.
    std::optional<std::pair<Id, QList<Id>>> fact() const;
    // Why fact() has none, for a message; empty when it has one.
    QString problem() const;
    void setFact(Id predicateId, const QList<Id> &terms);
    // Empty: no predicate, no slots (another element is shown).
    void clear();
    // After a fact was added: the same predicate, its slots emptied and the first
    // one focused, for the next fact of the kind.
    void nextFact();
    // The predicate the chooser names now (its slots are shown), if any.
    std::optional<Id> predicate() const;

    NameChooser *predicateChooser() const { return m_predicate; }
    QList<TermPicker *> slotPickers() const { return m_slots; }
    QPushButton *addButton() const { return m_add; }
    QLabel *problemLabel() const { return m_problem; }
    void setAddText(const QString &text);

    // The prop that states the fact: the existing one, else a new one. Called
    // inside Model::edit(), the creation joins that edit (one undo step).
    static Result<Id> propFor(Model &model, Id predicateId, const QList<Id> &terms);

Q_SIGNALS:
    void factChosen(sema::Id predicate, const QList<sema::Id> &terms);

private:
    // Shows the slots of the predicate the text names; keeps the slots' texts.
    void updateSlots();
    void dropSlots();
    void submit();
    void showProblem(const QString &problem);

    const Document *m_document = nullptr;
    NameChooser *m_predicate;
    QWidget *m_slotBox;
    QHBoxLayout *m_slotRow;
    QHBoxLayout *m_firstRow, *m_secondRow;
    QList<TermPicker *> m_slots;
    QList<QLabel *> m_punctuation;
    QPushButton *m_add;
    QLabel *m_problem;
    Id m_shown = 0; // the predicate whose slots are shown
    QList<Id> m_shownSlots;
};

} // namespace sema::ui
