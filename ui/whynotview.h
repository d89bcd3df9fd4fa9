#pragma once

#include "check/diagnostic.h"
#include "model/types.h"
#include "reason/facts.h"

#include <QList>
#include <QWidget>

class QFormLayout;
class QLabel;
class QPushButton;
class QTreeWidget;

namespace sema::ui {

class Document;
class NameChooser;

// "Why not?": for a rule the user expected to apply in the context (with
// some or all of its parameters pinned to terms), each binding's
// preconditions judged — missing, below the threshold (both numbers), or a
// term that does not fit the parameter's type; and for the goal, which
// facts can never hold and why, and the earliest level of the others.
class WhyNotView final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(WhyNotView)

public:
    explicit WhyNotView(QWidget *parent = nullptr);
    ~WhyNotView() override;

    void setDocument(const Document *document);
    void setContext(const QList<Id> &context, const QList<reason::Fact> &goals);
    // The rules (and terms) may have changed: the choosers are filled again.
    void refresh();

    // Chooses the rule and pins its parameters (0: free), then explains.
    bool explainRule(Id rule, const QList<Id> &pins = {});
    // Explains why the goal has (or has no) plan: the setup's, or the one given.
    void explainGoals();
    void explainGoals(const QList<Id> &context, const QList<reason::Fact> &goals);

    NameChooser *ruleChooser() const { return m_rule; }
    QList<NameChooser *> pinChoosers() const { return m_pins; }
    QTreeWidget *resultTree() const { return m_result; }
    QLabel *summaryLabel() const { return m_summary; }
    // Every line of the result, depth-first, for the tests and for Copy.
    QStringList resultLines() const;

Q_SIGNALS:
    void openRequested(const sema::check::ElementRef &element);

protected:
    void changeEvent(QEvent *event) override;

private:
    void showParameters();
    void explainChosen();
    void retranslate();

    const Document *m_document = nullptr;
    QList<Id> m_context;
    QList<reason::Fact> m_goals;
    NameChooser *m_rule;
    QWidget *m_pinBox;
    QFormLayout *m_pinLayout;
    QList<NameChooser *> m_pins;
    Id m_pinnedRule = 0; // the rule m_pins are for
    QPushButton *m_explain, *m_explainGoals;
    QLabel *m_ruleLabel, *m_hint, *m_summary;
    QTreeWidget *m_result;
};

} // namespace sema::ui
