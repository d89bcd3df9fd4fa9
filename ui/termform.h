#pragma once

#include "elementform.h"

class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QToolButton;

namespace sema::ui {

class TermPicker;

// A term: its name and description, its superclasses and subclasses (each
// added with a picker that offers only what would not make a cycle, removed
// with Del), and where it is used — its volume: the props it takes part in.
class TermForm final : public ElementForm
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(TermForm)

public:
    explicit TermForm(QWidget *parent = nullptr);
    ~TermForm() override;

    void refresh() override;
    bool focusPart(const check::Field &field) override;

    QListWidget *superclassList() const { return m_supers; }
    QListWidget *subclassList() const { return m_subs; }
    TermPicker *superclassPicker() const { return m_superPicker; }
    TermPicker *subclassPicker() const { return m_subPicker; }
    QListWidget *volumeList() const { return m_volume; }

    // The edits the form makes, also used by the navigator's drag and drop.
    void addSuperclass(Id parent);
    void removeSelectedSuperclasses();
    void addSubclass(Id child);
    void removeSelectedSubclasses();

private:
    void applyName() override;
    void applyDesc() override;
    void removeLinks(QListWidget *list, bool superclasses);
    void fillTerms(QListWidget *list, const QList<Id> &terms) const;
    QWidget *
    termListBox(QListWidget *list, TermPicker *picker, QToolButton *add, QToolButton *remove);

    QListWidget *m_supers;
    QListWidget *m_subs;
    TermPicker *m_superPicker;
    TermPicker *m_subPicker;
    QToolButton *m_addSuper, *m_removeSuper, *m_addSub, *m_removeSub;
    QListWidget *m_volume;
};

} // namespace sema::ui
