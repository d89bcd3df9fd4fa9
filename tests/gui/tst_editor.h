// The editor test, in three files: the term and group forms, delete, rename,
// undo in the fields, navigation history, settings and screenshots in
// tst_editor.cpp; the text pane in tst_editor_text.cpp; the Problems and Graph
// docks following the edits and the models under QAbstractItemModelTester in
// tst_editor_docks.cpp.
#pragma once

#include "check/diagnostic.h"
#include "document.h"
#include "mainwindow.h"
#include "model/model.h"
#include "typing.h"

#include <QAction>
#include <QModelIndexList>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <memory>

namespace editortest {

inline QString L(const char *s)
{
    return QString::fromUtf8(s);
}

using sematest::typeText;

} // namespace editortest

class TestEditor final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();
    void cleanup();

    void newTermClassifiedByFormWithUndo();
    void refusedNameStaysAsTyped();
    void dragAddsAndMovesSuperclass();
    void problemsFollowEdits();
    void ruleEditedInTextPane();
    void graphFollowsElement();
    void textPaneUnderlinesErrors();
    void textPaneTabIndents();
    void newRuleWrittenInText();
    void groupValiditiesEdited();
    void deleteAndUndo();
    void renameWithF2FollowsEverywhere();
    void backAndForward();
    void undoKeysInFields();
    void settingsNameTheEditor();
    void modelsPassTester();
    void screenshots();

private:
    using Id = sema::Id;
    sema::Model &model() const { return m_window->document()->model(); }
    Id termId(const char *name) const { return model().termId(editortest::L(name)).value_or(0); }
    QAction *action(const char *name) const
    {
        return m_window->findChild<QAction *>(QLatin1String(name));
    }
    QUndoStack *undo() const { return m_window->document()->undoStack(); }
    // The rows of the term tree that show the term (reading the tree down to it).
    QModelIndexList termRows(Id term) const;
    bool waitForChecks() const;
    QList<sema::check::CheckId> problems() const;
    void shoot(const QString &name, QSize size);

    QTemporaryDir m_dir;
    QString m_template;
    QString m_modelPath;
    std::unique_ptr<sema::ui::MainWindow> m_window;
    int m_copies = 0;
};
