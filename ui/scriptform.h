#pragma once

#include "elementform.h"

class QLineEdit;
class QPushButton;
class QVBoxLayout;

namespace sema::ui {

class FactList;
class NameChooser;
class ScriptStepWidget;

// A script (a stored plan), as the paper writes it: its name and description,
// the precondition (step 0: facts with control flags) and the numbered steps,
// each an Action rule with its bound terms or a sub-plan, and the facts
// checked after it. Steps are added, removed and moved; every change is one
// edit, and a fact that no prop states yet creates the prop in the same edit.
class ScriptForm final : public ElementForm
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ScriptForm)

public:
    explicit ScriptForm(QWidget *parent = nullptr);
    ~ScriptForm() override;

    void refresh() override;
    bool focusPart(const check::Field &field) override;

    FactList *preconditionList() const { return m_precondition; }
    int stepCount() const { return int(m_steps.size()); }
    // Step widgets from 0 (the widget of step N is stepWidget(N - 1)).
    ScriptStepWidget *stepWidget(int step) const { return m_steps.value(step); }
    NameChooser *newStepChooser() const { return m_newStep; }
    QPushButton *addStepButton() const { return m_addStep; }

    // The edits. Steps from 0; stepNo as the paper numbers them (0 the precondition).
    bool setAction(int step, bool isScript, Id id);
    bool setStepTerm(int step, int param, Id term);
    bool addStep(bool isScript, Id id);
    bool moveStep(int step, int delta);
    bool removeStep(int step);
    bool addFact(int stepNo, Id predicate, const QList<Id> &terms);
    bool setControl(int stepNo, int row, bool control);
    bool removeFact(int stepNo, int row);

private:
    std::optional<Script> current() const;
    bool change(const std::function<bool(Script &)> &how);
    QList<ScriptFact> *factsOf(Script &script, int stepNo) const;
    // The terms a rule step starts with: those it had where they fit, else each parameter's type.
    QList<Id> bindTerms(const Rule &rule, const QList<Id> &old) const;
    ScriptStepWidget *makeStep();
    int stepOf(const QObject *widget) const;
    void connectFacts(FactList *list, const std::function<int()> &stepNo);
    void clearInput() override;
    void applyName() override;
    void applyDesc() override;

    FactList *m_precondition;
    QVBoxLayout *m_stepsLayout;
    QList<ScriptStepWidget *> m_steps;
    NameChooser *m_newStep;
    QPushButton *m_addStep;
};

} // namespace sema::ui
