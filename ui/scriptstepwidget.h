#pragma once

#include "model/types.h"
#include "namechooser.h"

#include <QGroupBox>
#include <QList>

#include <utility>

class QGridLayout;
class QLabel;
class QLineEdit;
class QToolButton;

namespace sema::ui {

class Document;
class FactList;
class TermPicker;

// One step of a script, as the paper writes it: the action (an Action rule or
// a sub-plan) chosen by name; for a rule, the term bound to each of its
// parameters, each picker offering only what fits the parameter's type (a
// fixed constant parameter is shown, not chosen); and the facts checked after
// the step, with their control flags. It shows; the script form edits.
class ScriptStepWidget final : public QGroupBox
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ScriptStepWidget)

public:
    explicit ScriptStepWidget(QWidget *parent = nullptr);
    ~ScriptStepWidget() override;

    // The chooser's item key of a rule or a script (rules and scripts have separate IDs).
    static QVariant actionKey(bool isScript, Id id);
    static std::pair<bool, Id> action(const QVariant &key);
    // Action rules, then scripts, each sorted by name.
    static QList<NameChooser::Item> actionItems(const Document &document);

    // Shows step number (from 1) of count; keeps the widgets it can, and the focus with them.
    void setStep(const Document *document,
                 int number,
                 int count,
                 const ScriptStep &step,
                 const QList<NameChooser::Item> &actions,
                 bool editable);
    int number() const { return m_number; }

    NameChooser *actionChooser() const { return m_action; }
    int termCount() const { return int(m_terms.size()); }
    // The picker of the parameter (from 0); nullptr for a fixed constant parameter.
    TermPicker *termPicker(int param) const { return m_terms.value(param).picker; }
    QLineEdit *fixedTerm(int param) const { return m_terms.value(param).fixed; }
    FactList *facts() const { return m_facts; }
    QToolButton *openButton() const { return m_open; }
    QToolButton *upButton() const { return m_up; }
    QToolButton *downButton() const { return m_down; }
    QToolButton *removeButton() const { return m_remove; }

Q_SIGNALS:
    void actionChosen(bool isScript, sema::Id id);
    void termChosen(int param, sema::Id term);
    void moveRequested(int delta);
    void removeRequested();
    void openRequested(bool isScript, sema::Id id);
    // Something typed names nothing that fits: the form shows it.
    void problem(const QString &message);

private:
    struct Param
    {
        QLabel *caption = nullptr;
        TermPicker *picker = nullptr;
        QLineEdit *fixed = nullptr;
    };
    void rebuildTerms(const Document *document, const Rule &rule);
    void commitAction();

    int m_number = 0;
    ScriptStep m_step;
    NameChooser *m_action;
    QToolButton *m_open, *m_up, *m_down, *m_remove;
    QGridLayout *m_termGrid;
    QLabel *m_subPlanNote;
    QList<Param> m_terms;
    Id m_termsFor = 0; // the rule whose parameters the pickers are for
    QList<RuleParam> m_termsParams;
    QLabel *m_factsCaption;
    FactList *m_facts;
};

} // namespace sema::ui
