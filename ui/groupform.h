#pragma once

#include "elementform.h"
#include "rangespinbox.h"

class QLineEdit;
class QPushButton;
class QSortFilterProxyModel;
class QSpinBox;
class QTableView;

namespace sema::ui {

class FactPicker;
class GroupPropsModel;

// A group of props: its name and description, and its props in a table with
// their validity, edited in place; a filter by predicate or term; a bulk set
// of the validity of the selected props (one undoable step); Del removes the
// selected props from the group; a fact picker adds a fact (the prop is made
// when it is new) with the validity chosen.
class GroupForm final : public ElementForm
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(GroupForm)

public:
    explicit GroupForm(QWidget *parent = nullptr);
    ~GroupForm() override;

    void refresh() override;
    bool focusPart(const check::Field &field) override;

    QTableView *propsTable() const { return m_table; }
    GroupPropsModel *propsModel() const { return m_props; }
    QSortFilterProxyModel *propsProxy() const { return m_sorted; }
    QLineEdit *filterEdit() const { return m_filter; }
    QSpinBox *bulkValidity() const { return m_bulkValidity; }
    FactPicker *factPicker() const { return m_factPicker; }

    // Adds the fact to the group with the validity of the spin box (one step).
    bool addFact(Id predicateId, const QList<Id> &terms);

    // Sets the validity of the selected props (one step); false when refused.
    bool setSelectedValidity(int validity);
    bool removeSelected();
    // Says why what the user typed was not taken (a validity out of 0..100).
    void refuse(const QString &message);

private:
    QList<Id> selectedProps() const;
    void clearInput() override;
    void applyName() override;
    void applyDesc() override;
    void updateButtons();
    void revealProp(Id prop);

    QLineEdit *m_filter;
    QTableView *m_table;
    GroupPropsModel *m_props;
    QSortFilterProxyModel *m_sorted;
    RangeSpinBox *m_bulkValidity;
    QPushButton *m_bulkSet;
    QPushButton *m_remove;
    FactPicker *m_factPicker;
    Id m_added = 0; // shown once the table has read it
};

} // namespace sema::ui
