#pragma once

#include "elementform.h"

class QComboBox;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace sema::ui {

class FactList;
class NameChooser;

// A task, the model's own regression test: its name and description, the
// context (groups in order, later ones overriding earlier ones), the goal
// facts, what is expected (a plan, or none) and the limits and thresholds the
// plan and its simulation must meet, each of which may be left unset. Every
// change is one edit; a goal that no prop states yet creates the prop in it.
class TaskForm final : public ElementForm
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(TaskForm)

public:
    explicit TaskForm(QWidget *parent = nullptr);
    ~TaskForm() override;

    void refresh() override;
    bool focusPart(const check::Field &field) override;

    QListWidget *contextList() const { return m_context; }
    NameChooser *groupChooser() const { return m_group; }
    QPushButton *addGroupButton() const { return m_addGroup; }
    QPushButton *moveUpButton() const { return m_up; }
    QPushButton *moveDownButton() const { return m_down; }
    QPushButton *removeGroupButton() const { return m_removeGroup; }
    FactList *goalList() const { return m_goal; }
    QComboBox *expectCombo() const { return m_expect; }
    // Each spin box's lowest value is "none" (unset).
    QSpinBox *maxStepsSpin() const { return m_maxSteps; }
    QSpinBox *minValiditySpin() const { return m_minValidity; }
    QSpinBox *minSuccessSpin() const { return m_minSuccess; }
    QSpinBox *runsSpin() const { return m_runs; }

    // The edits; false when refused (the message is shown).
    bool addGroup(Id group);
    bool moveGroup(int position, int delta); // from 0
    bool removeGroup(int position);
    bool addGoal(Id predicate, const QList<Id> &terms);
    bool removeGoal(int row);

private:
    std::optional<Task> current() const;
    bool change(const std::function<bool(Task &)> &how);
    QSpinBox *limitSpin(const char *name, int none, int max, const QString &toolTip);
    void connectLimit(QSpinBox *spin, std::optional<int> Task::*field);
    void updateButtons();
    void clearInput() override;
    void applyName() override;
    void applyDesc() override;

    QListWidget *m_context;
    NameChooser *m_group;
    QPushButton *m_addGroup, *m_up, *m_down, *m_removeGroup;
    FactList *m_goal;
    QComboBox *m_expect;
    QSpinBox *m_maxSteps, *m_minValidity, *m_minSuccess, *m_runs;
};

} // namespace sema::ui
