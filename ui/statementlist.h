#pragma once

#include "model/types.h"

#include <QList>
#include <QString>
#include <QWidget>

class QComboBox;
class QGridLayout;
class QLabel;
class QListWidget;
class QToolButton;

namespace sema::ui {

class Document;
class NameChooser;
class TermPicker;

// A variable a statement's argument may name: a parameter of the rule, or a
// variable its statements use without declaring it (the notation allows
// `Type ?w`; the checker reports it).
struct StatementVariable
{
    QString name; // "?x"
    Id type = 0;
    bool isParam = true;
    friend bool operator==(const StatementVariable &, const StatementVariable &) = default;
};

// One list of statements (a rule's Предусловие, Эффект+ or Эффект-): the
// statements as the notation prints them, and under the list the selected one
// taken apart — its predicate, and per slot either a variable that fits the
// slot or a constant picked among the slot's terms. It edits nothing itself:
// every change is asked for with editRequested (the statements as they should
// be), so the owner makes it one edit of the model. With no variables it edits
// facts of constants only (a script step's facts). + asks for the new
// statement's predicate first: nothing is added until the user names one.
class StatementList final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(StatementList)

public:
    enum class Change { Add, Remove, Move, Edit };
    Q_ENUM(Change)

    explicit StatementList(QWidget *parent = nullptr);
    ~StatementList() override;

    // The predicates offered, in the order shown (the owner reads them once for all its lists).
    void setPredicates(const Document *document, const QList<Predicate> &predicates);
    // What the list shows. Keeps the selected row where it can.
    void setStatements(const Document *document,
                       const QList<Statement> &statements,
                       const QList<StatementVariable> &variables);
    void setReadOnly(bool readOnly);
    const QList<Statement> &statements() const { return m_statements; }

    int currentRow() const { return m_current; }
    void setCurrentRow(int row);

    // The widgets, for the owner's focus and for tests.
    QListWidget *list() const { return m_list; }
    QComboBox *predicateCombo() const { return m_predicate; }
    // The slots of the selected statement (its predicate's slots).
    int slotCount() const { return m_shownSlots; }
    // The variable (or "constant") chosen for a slot; editable: a new ?name may be typed.
    QComboBox *argCombo(int slot) const;
    // The slot's constant, or the type of a variable not declared as a parameter.
    TermPicker *argPicker(int slot) const;
    QToolButton *addButton() const { return m_add; }
    // The predicate of the statement + is adding; shown from + until one is chosen.
    NameChooser *newPredicateChooser() const { return m_newPredicate; }
    QToolButton *removeButton() const { return m_remove; }
    QToolButton *upButton() const { return m_up; }
    QToolButton *downButton() const { return m_down; }

    // The edits the buttons ask for. addStatement() asks for the predicate; the
    // statement is added when one is chosen (Esc, or leaving it empty, gives up).
    void addStatement();
    void cancelNewStatement();
    void removeCurrent();
    void moveCurrent(int delta);

    // How an argument reads in the notation: `Дверь ?z` or `Открыта`.
    static QString argText(const Document &document, const Arg &arg);
    static QString statementText(const Document &document, const Statement &statement);

Q_SIGNALS:
    // The user changed the statements: what they should become.
    void editRequested(const QList<sema::Statement> &statements,
                       sema::ui::StatementList::Change change);
    // What the user typed names nothing that fits: the reason, for the owner's message line.
    void refused(const QString &message);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    struct SlotRow
    {
        QLabel *label;
        QComboBox *var;
        TermPicker *picker;
    };

    void fillList();
    void showCurrent();
    void updateButtons();
    SlotRow &slotRow(int slot);
    // The rows of the statement's slots, shown and filled; the rows past them hidden.
    void showArgs(const Statement &statement);
    void hideSlotRows(int from);
    QList<Id> slotTypes(const Statement &statement) const;
    bool fits(Id term, Id type) const;
    const StatementVariable *variable(const QString &name) const;
    // A default argument for a slot: a variable of its type not used yet in
    // the statement, else the slot's type itself as a constant (to be replaced).
    Arg defaultArg(Id slotType, const QList<Arg> &taken) const;
    bool argFits(const Arg &arg, Id slotType) const;
    // The arguments for these slots, keeping those of old that fit one (another predicate).
    QList<Arg> keptArgs(const QList<Arg> &old, const QList<Id> &slots) const;
    void request(const QList<Statement> &statements, Change change, int current);
    void changeArg(int slot, const Arg &arg);

    void newPredicateChosen(const QVariant &key);
    void predicateActivated(int index);
    void predicateTyped();
    void varActivated(int slot, int index);
    void varTyped(int slot);
    void pickerChosen(int slot, Id term);
    void pickerFinished(int slot);

    const Document *m_document = nullptr;
    QList<Statement> m_statements;
    QList<StatementVariable> m_variables;
    QList<Id> m_predicateIds; // as in m_predicate
    QHash<Id, QList<Id>> m_slots;
    int m_current = -1;
    int m_shownSlots = 0;
    bool m_readOnly = false;
    bool m_updating = false;

    QListWidget *m_list;
    QToolButton *m_add, *m_remove, *m_up, *m_down;
    QWidget *m_newRow;
    NameChooser *m_newPredicate;
    QWidget *m_detail;
    QGridLayout *m_grid;
    QComboBox *m_predicate;
    QLabel *m_empty;
    QList<SlotRow> m_slotRows;
};

} // namespace sema::ui
