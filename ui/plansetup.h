#pragma once

#include "model/types.h"
#include "reason/facts.h"

#include <QList>
#include <QWidget>

class QComboBox;
class QLabel;
class QListWidget;
class QToolButton;

namespace sema::ui {

class Document;
class FactPicker;

// What to plan for: a saved Task, or a context and a goal chosen by hand. The
// context is every group of the model, checked to take part and dragged (or
// Alt+Up / Alt+Down) into order, later groups overriding earlier ones; the
// goal is a list of facts, added with a slot-aware fact picker. Nothing here
// is saved: the debugger's Save as Task does that.
class PlanSetup final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(PlanSetup)

public:
    explicit PlanSetup(QWidget *parent = nullptr);
    ~PlanSetup() override;

    // Reads the groups and tasks again, keeping the choice where it still exists.
    void setDocument(const Document *document);
    void refresh();

    QList<Id> context() const;
    void setContext(const QList<Id> &groups);
    QList<reason::Fact> goals() const;
    void setGoals(const QList<reason::Fact> &goals);
    void addGoal(const reason::Fact &goal);
    void removeGoal(int row);
    // Loads a task's context and goal; the name the plan is saved under follows it.
    bool loadTask(Id task);
    Id task() const { return m_task; }
    QString planName() const;

    QComboBox *taskCombo() const { return m_tasks; }
    QListWidget *contextList() const { return m_context; }
    QListWidget *goalList() const { return m_goals; }
    FactPicker *goalPicker() const { return m_picker; }

Q_SIGNALS:
    // The context or the goal changed (by hand or from a task).
    void changed();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    void fillTasks();
    void fillGroups(const QList<Id> &checked, const QList<Id> &order);
    void moveCurrentGroup(int delta);
    void retranslate();

    const Document *m_document = nullptr;
    Id m_task = 0;
    QList<reason::Fact> m_goalFacts;
    QComboBox *m_tasks;
    QListWidget *m_context;
    QListWidget *m_goals;
    QToolButton *m_removeGoal;
    FactPicker *m_picker;
    QLabel *m_taskLabel, *m_contextLabel, *m_goalLabel;
};

} // namespace sema::ui
