#pragma once

#include "elementform.h"
#include "rangespinbox.h"
#include "statementlist.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;
class QTableWidget;
class QTabWidget;
class QToolButton;

namespace sema::ui {

class TermPicker;

// A rule (the paper's Rules, RuleVariables, RuleStatements): its type, name and
// description, threshold and probability, its parameters (a type and a
// variable, or a fixed constant) and its three sections of statements, each
// on a tab. Every change the user commits is one edit of the rule, undoable
// and described for the history.
class RuleForm final : public ElementForm
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(RuleForm)

public:
    // The parameters table's columns.
    enum ParamColumn { VariableColumn, TermColumn, UsesColumn, ParamColumnCount };
    // The tabs: the parameters, then the sections in the order of Section.
    enum Tab { ParamsTab, PreconditionTab, EffectAddTab, EffectDelTab };

    explicit RuleForm(QWidget *parent = nullptr);
    ~RuleForm() override;

    void refresh() override;
    bool focusPart(const check::Field &field) override;

    QComboBox *typeCombo() const { return m_type; }
    // Its minimum, shown as "default (50)", is no threshold of its own.
    QSpinBox *thresholdSpin() const { return m_threshold; }
    // Its minimum, shown as "none", is no probability.
    QSpinBox *probabilitySpin() const { return m_probability; }
    QLabel *probabilityHint() const { return m_probabilityHint; }
    QTabWidget *tabs() const { return m_tabs; }
    QTableWidget *paramTable() const { return m_params; }
    // Row r of the parameters: its variable ("" for a fixed constant) and its term.
    QLineEdit *paramVariable(int row) const;
    TermPicker *paramTerm(int row) const;
    QToolButton *addParamButton() const { return m_addParam; }
    QToolButton *removeParamButton() const { return m_removeParam; }
    QToolButton *paramUpButton() const { return m_paramUp; }
    QToolButton *paramDownButton() const { return m_paramDown; }
    StatementList *statementList(Section section) const
    {
        return m_sections[sectionIndex(section)];
    }

    // The edits the parameter buttons make.
    void addParam();
    void removeCurrentParam();
    void moveCurrentParam(int delta);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    struct ParamRow
    {
        QLineEdit *var;
        TermPicker *term;
    };

    QWidget *createParamsPage();
    std::optional<Rule> currentRule() const;
    // Makes the rule what `changed` is, as one edit described for the history.
    bool apply(const Rule &changed, const QString &what);
    void clearInput() override;
    void applyName() override;
    void applyDesc() override;
    void applyType(int index);
    void applyThreshold();
    void applyProbability();
    void applyVariable(int row);
    void applyParamTerm(int row, std::optional<Id> chosen = {});
    void applyStatements(Section section,
                         const QList<Statement> &statements,
                         StatementList::Change change);
    void fillParams(const Rule &rule);
    void updateParamButtons();
    void updateTabTitles(const Rule &rule);
    int paramRowOf(const QObject *widget) const;
    QString sectionName(Section section) const;
    QString freshVariable(const Rule &rule) const;

    QComboBox *m_type;
    RangeSpinBox *m_threshold;
    RangeSpinBox *m_probability;
    QLabel *m_probabilityHint;
    QTabWidget *m_tabs;
    QTableWidget *m_params;
    QToolButton *m_addParam, *m_removeParam, *m_paramUp, *m_paramDown;
    StatementList *m_sections[SectionCount];
    QList<ParamRow> m_paramRows;
    int m_focusParam = -1; // the row whose term to focus when the form shows the model again
    bool m_updating = false;
};

} // namespace sema::ui
