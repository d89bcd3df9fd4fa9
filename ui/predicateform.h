#pragma once

#include "elementform.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QToolButton;
class QVBoxLayout;

namespace sema::ui {

class TermPicker;

// A predicate, the template of props: its name, description and type (one of
// the paper's five), and its ordered slots, each a type-term (added, removed,
// moved, retyped); and how many props use it. Every change is one edit, which
// the model refuses when the props would no longer fit: the form says why.
class PredicateForm final : public ElementForm
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(PredicateForm)

public:
    explicit PredicateForm(QWidget *parent = nullptr);
    ~PredicateForm() override;

    void refresh() override;
    bool focusPart(const check::Field &field) override;

    QComboBox *typeCombo() const { return m_type; }
    int slotCount() const { return int(m_rows.size()); }
    TermPicker *slotPicker(int slot) const { return m_rows.value(slot).picker; }
    QToolButton *moveUpButton(int slot) const { return m_rows.value(slot).up; }
    QToolButton *moveDownButton(int slot) const { return m_rows.value(slot).down; }
    QToolButton *removeButton(int slot) const { return m_rows.value(slot).remove; }
    TermPicker *newSlotPicker() const { return m_newSlot; }
    QPushButton *addSlotButton() const { return m_addSlot; }
    QLabel *usageLabel() const { return m_usage; }

    // The edits (slots by 0-based position); false when refused (the message is shown).
    bool setSlot(int slot, Id type);
    bool addSlot(Id type);
    bool removeSlot(int slot);
    bool moveSlot(int slot, int delta);

private:
    struct Row
    {
        QWidget *widget = nullptr;
        QLabel *number = nullptr;
        TermPicker *picker = nullptr;
        QToolButton *up = nullptr, *down = nullptr, *remove = nullptr;
    };
    Row makeRow();
    int rowOf(const QObject *widget) const;
    bool change(const std::function<void(Predicate &)> &how);
    std::optional<Predicate> current() const;
    void applyName() override;
    void applyDesc() override;
    void applyType();

    QComboBox *m_type;
    QLabel *m_typeNote;
    QVBoxLayout *m_slotRows;
    QList<Row> m_rows;
    QLabel *m_noSlots;
    TermPicker *m_newSlot;
    QPushButton *m_addSlot;
    QLabel *m_usage;
};

} // namespace sema::ui
