#pragma once

#include "check/diagnostic.h"
#include "model/types.h"

#include <QList>
#include <QWidget>

#include <memory>

class QCheckBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace sema::reason {
class StateStepper;
class World;
} // namespace sema::reason

namespace sema::ui {

class Document;

// The state explorer: the facts that hold in a state, with their validities
// and the derived ones marked, and every Logic, Action and Event binding that
// applies there with the validity it would give; applying one steps the
// state forward (what changed is highlighted), Back steps it back. It starts
// from the plan panel's context and can follow the plan step by step.
class StateExplorer final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(StateExplorer)

public:
    explicit StateExplorer(QWidget *parent = nullptr);
    ~StateExplorer() override;

    void setDocument(const Document *document);
    // Starts again from the context's state (the model read afresh).
    void setContext(const QList<Id> &context);
    // The plan's steps (rule and terms), for Next Plan Step.
    void setPlan(const QList<std::pair<Id, QList<Id>>> &steps);

    // Applies the applicable binding in row (from 0); false when there is none.
    bool applyRow(int row);
    bool back();
    bool nextPlanStep();
    // Whether the bindings applied so far are the plan's first steps, and one is left.
    bool onPlan() const;
    void reset();

    QTreeWidget *stateTree() const { return m_state; }
    QTreeWidget *applicableTree() const { return m_applicable; }
    QListWidget *pathList() const { return m_path; }
    QLineEdit *filterEdit() const { return m_filter; }
    QCheckBox *mapBox() const { return m_showMap; }
    QCheckBox *unchangedBox() const { return m_showUnchanged; }
    int depth() const;
    // The facts that hold, as text, and those the last step made false.
    QStringList stateTexts() const;

Q_SIGNALS:
    void openRequested(const sema::check::ElementRef &element);

protected:
    void changeEvent(QEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    void rebuild();
    void display();
    void retranslate();

    const Document *m_document = nullptr;
    QList<Id> m_context;
    bool m_dirty = false; // the model or the context changed while hidden
    QList<std::pair<Id, QList<Id>>> m_plan;
    std::unique_ptr<reason::World> m_world;
    std::unique_ptr<reason::StateStepper> m_stepper;
    QLabel *m_summary;
    QLineEdit *m_filter;
    QCheckBox *m_showMap;       // the map: certain facts nothing changes
    QCheckBox *m_showUnchanged; // bindings whose effects hold already
    QTreeWidget *m_state;
    QTreeWidget *m_applicable;
    QListWidget *m_path;
    QPushButton *m_apply, *m_back, *m_next, *m_reset;
    QLabel *m_stateLabel, *m_applicableLabel, *m_pathLabel;
};

} // namespace sema::ui
