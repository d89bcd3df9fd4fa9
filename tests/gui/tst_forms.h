// The forms test, in three files: the fact picker, predicate and task forms in
// tst_forms.cpp, the script form in tst_forms_script.cpp, the group form in
// tst_forms_group.cpp.
#pragma once

#include "document.h"
#include "elementform.h"
#include "model/model.h"
#include "termpicker.h"
#include "typing.h"

#include <QApplication>
#include <QCompleter>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QStringListModel>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <memory>

namespace formstest {

using namespace sema;
using namespace sema::ui;

inline QString L(const char *s)
{
    return QString::fromUtf8(s);
}

using sematest::typeText;

// Replaces what the line edit holds with text, as a user would, and presses Enter.
inline void enter(QLineEdit *edit, const QString &text)
{
    edit->setFocus();
    edit->selectAll();
    typeText(edit, text);
    QTest::keyClick(edit, Qt::Key_Return);
}

inline QStringList offered(TermPicker *picker)
{
    picker->setFocus(); // the candidates are read on first use
    auto *names = qobject_cast<QStringListModel *>(picker->completer()->model());
    return names ? names->stringList() : QStringList();
}

inline QLabel *formMessage(QWidget *form)
{
    return form->findChild<QLabel *>(QStringLiteral("formMessage"));
}

} // namespace formstest

class TestForms final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();
    void cleanup();

    void factPickerOffersFittingTerms();
    void predicateFormEdits();
    void predicateFormRefusesBreakingChanges();
    void scriptFormShowsThePlan();
    void scriptFormEditsTermsAndFacts();
    void scriptFormEditsSteps();
    void scriptAndTaskFormsForgetTheLastOnesInput();
    void taskFormEdits();
    void groupFormKeepsARefusedFact();
    void groupFormForgetsTheLastGroupsInput();
    void validityTypedOutOfRangeIsRefused();
    void screenshots();

private:
    using Id = sema::Id;
    sema::Model &model() const { return m_doc->model(); }
    QUndoStack *undo() const { return m_doc->undoStack(); }
    Id termId(const char *name) const { return model().termId(formstest::L(name)).value_or(0); }
    Id predicateId(const char *name) const
    {
        return model().predicateId(formstest::L(name)).value_or(0);
    }
    // Puts the form in a scroll area the editor's size, on the document, showing id.
    template<class Form> Form *host(Id id);

    QTemporaryDir m_dir;
    QString m_template;
    int m_copies = 0;
    std::unique_ptr<sema::ui::Document> m_doc;
    std::unique_ptr<QScrollArea> m_area;
};

template<class Form> Form *TestForms::host(Id id)
{
    m_area = std::make_unique<QScrollArea>();
    auto *form = new Form;
    m_area->setWidget(form);
    m_area->setWidgetResizable(true);
    m_area->resize(600, 700);
    form->setDocument(m_doc.get());
    form->showElement(id);
    // As the main window does: the views read the model again after the edit, not inside it.
    connect(m_doc.get(), &sema::ui::Document::changed, form, &sema::ui::ElementForm::refresh,
            Qt::QueuedConnection);
    m_area->show();
    if (!QTest::qWaitForWindowExposed(m_area.get()))
        qWarning("the form's window was not exposed");
    return form;
}
