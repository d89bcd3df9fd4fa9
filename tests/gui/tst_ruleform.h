// The rule form test, in four files: what the form shows, its threshold,
// probability, type and name, focusing a part and the screenshots in
// tst_ruleform.cpp; the parameters in tst_ruleform_params.cpp; the statements
// and their slots in tst_ruleform_statements.cpp; the form in the main window
// at a user's sizes, in Russian, in tst_ruleform_window.cpp.
#pragma once

#include "document.h"
#include "model/model.h"
#include "ruleform.h"
#include "typing.h"

#include <QAbstractItemView>
#include <QCompleter>
#include <QLabel>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <memory>

namespace sema::ui {
class MainWindow;
}

namespace ruleformtest {

inline QString L(const char *s)
{
    return QString::fromUtf8(s);
}

using sematest::typeText;

// Replaces a line edit's text by typing, then presses Enter (with the completion
// popup closed, as after the user picked the name from it).
inline void enter(QLineEdit *edit, const QString &text)
{
    edit->setFocus();
    edit->selectAll();
    QTest::keyClick(edit, Qt::Key_Backspace);
    typeText(edit, text);
    if (QCompleter *c = edit->completer(); c && c->popup() && c->popup()->isVisible())
        c->popup()->hide();
    QTest::keyClick(edit, Qt::Key_Return);
}

inline QStringList completions(QLineEdit *edit)
{
    QStringList out;
    QAbstractItemModel *m = edit->completer()->model();
    for (int r = 0; r < m->rowCount(); ++r)
        out << m->index(r, 0).data().toString();
    return out;
}

} // namespace ruleformtest

class TestRuleForm final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();
    void cleanup();

    void showsParamsAndStatements();
    void thresholdEditedAndUndone();
    void constantChangedThroughSlotPicker();
    void addedParamUsedInEffect();
    void statementRemovedAndMoved();
    void newStatementWaitsForItsPredicate();
    void predicateChangeKeepsFittingArgs();
    void typingStaysWithItsStatement();
    void tabWalksTheSlots();
    void paramRenamedAndRetyped();
    void paramTypeChosenInPopup();
    void eventProbability();
    void typeSwitchedAndUndone();
    void refusedRenameChangesNothing();
    void focusFieldFindsTheParts();
    void screenshot();
    void fitsTheWindowInRussian();
    void windowScreenshots();

private:
    using Id = sema::Id;
    sema::Model &model() const { return m_doc->model(); }
    Id ruleId(const char *name) const { return model().ruleId(ruleformtest::L(name)).value_or(0); }
    Id termId(const char *name) const { return model().termId(ruleformtest::L(name)).value_or(0); }
    sema::Rule rule(const char *name) const
    {
        return model().rule(ruleId(name)).value_or(sema::Rule{});
    }
    QUndoStack *undo() const { return m_doc->undoStack(); }
    QLabel *message() const { return m_form->findChild<QLabel *>(QStringLiteral("formMessage")); }
    void show(const char *rule);
    // A main window of its own on a copy of the model, at this size.
    void openWindow(std::unique_ptr<sema::ui::MainWindow> &window, QSize size);
    // The rule in the window's editor, on this tab, its statement row selected, scrolled to the
    // top.
    void showInWindow(sema::ui::MainWindow &window, const char *rule, int tab, int row);

    QTemporaryDir m_dir;
    QString m_template;
    int m_copies = 0;
    std::unique_ptr<sema::ui::Document> m_doc;
    std::unique_ptr<sema::ui::RuleForm> m_form;
};
