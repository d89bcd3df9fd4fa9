// The editor's flows on a real model, offscreen, through the real widgets: a
// new term classified by the form and by drag and drop, undo and redo with
// readable history, validities edited in a group, delete with undo, rename,
// undo keys in the fields, navigation history, the user's name from the
// settings, and screenshots of each main view in both languages.
#include "tst_editor.h"

#include "elementeditor.h"
#include "factpicker.h"
#include "groupform.h"
#include "grouppropsmodel.h"
#include "navigator.h"
#include "navigatorpage.h"
#include "notation/loader.h"
#include "notationpane.h"
#include "problemsdock.h"
#include "problemsmodel.h"
#include "settingsdialog.h"
#include "store/database.h"
#include "termform.h"
#include "termpicker.h"
#include "termtreemodel.h"

#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTableView>
#include <QTimer>
#include <QTranslator>

#include <functional>

using namespace sema;
using namespace sema::ui;
using namespace editortest;

namespace {

// Runs what and accepts the message box it opens; returns the box's details.
QString acceptMessageBox(const std::function<void()> &what)
{
    QString shown;
    QTimer closer;
    QObject::connect(&closer, &QTimer::timeout, [&] {
        if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget())) {
            shown = box->informativeText();
            box->accept();
        }
    });
    closer.start(20);
    what();
    if (!QTest::qWaitFor([&] { return !shown.isEmpty(); }, 2000))
        qWarning("no message box was shown");
    return shown;
}

} // namespace

void TestEditor::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("SemaTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_editor"));
    // Settings of this run only: another run at the same time (ctest -j, a second
    // build) must not see this one's recent files.
    QVERIFY(m_dir.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_dir.path());
    QSettings().clear();
    QSettings().setValue(QStringLiteral("user/name"), L("инженер"));

    QVERIFY(m_dir.isValid());
    m_template = m_dir.filePath(QStringLiteral("template.db"));
    Result<std::unique_ptr<Database>> db = Database::create(m_template, QStringLiteral("test"));
    QVERIFY2(db.ok(), qPrintable(db.error()));
    Model model(*db.value(), QStringLiteral("test"));
    const QString data = QStringLiteral(SEMA_PAPER_DATA_DIR);
    for (const char *file :
         {"vocabulary.txt", "classification.txt", "facts.txt", "inheritance_type.txt",
          "action_door_to_position.txt", "event_door_closed.txt", "plan_room_a_to_b.txt"}) {
        Result<notation::LoadReport> r =
            notation::loadFile(model, data + QLatin1Char('/') + QLatin1String(file));
        QVERIFY2(r.ok(), qPrintable(r.error()));
    }
    // A WAL file is folded back in when the last connection closes: the copies are whole.
}

void TestEditor::init()
{
    // Every test edits its own copy of the sample.
    m_modelPath = m_dir.filePath(QStringLiteral("apartment-%1.db").arg(++m_copies));
    QVERIFY(QFile::copy(m_template, m_modelPath));
    m_window = std::make_unique<MainWindow>();
    m_window->resize(1280, 800);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    const Status s = m_window->loadFile(m_modelPath);
    QVERIFY2(s.ok(), qPrintable(s.error()));
    QVERIFY(!m_window->document()->isReadOnly());
}

void TestEditor::cleanup()
{
    m_window.reset();
}

QModelIndexList TestEditor::termRows(Id term) const
{
    TermTreeModel *tree = m_window->navigator()->termModel();
    QSet<Id> path{term};
    for (Id a : model().ancestors(term))
        path.insert(a);
    tree->fetchWhere(path);
    return tree->indexesOf(term);
}

bool TestEditor::waitForChecks() const
{
    ProblemsWidget *p = m_window->problems();
    return QTest::qWaitFor([&] { return !p->isChecking() && p->model()->checker(); }, 20000);
}

QList<check::CheckId> TestEditor::problems() const
{
    QList<check::CheckId> out;
    ProblemsModel *m = m_window->problems()->model();
    for (int r = 0; r < m->rowCount(); ++r)
        out << m->at(r).check;
    return out;
}

void TestEditor::newTermClassifiedByFormWithUndo()
{
    action("newTermAction")->trigger();
    TermForm *form = m_window->editor()->termForm();
    QVERIFY(form->isVisible());
    // The new term opens with its name selected: typing replaces it.
    QTRY_VERIFY(form->nameEdit()->hasFocus());
    QTest::qWait(50); // the views are refreshed after the edit: the selection must outlive it
    QCOMPARE(form->nameEdit()->selectedText(), form->nameEdit()->text());
    QVERIFY(!form->nameEdit()->text().isEmpty());
    typeText(form->nameEdit(), L("Кресло-мягкое"));
    QTest::keyClick(form->nameEdit(), Qt::Key_Return);
    const Id chair = termId("Кресло-мягкое");
    QVERIFY2(chair, "the new term was not renamed");
    QCOMPARE(m_window->editor()->element(), (ElementRef{ElementKind::Term, chair}));

    // Add a superclass with the picker: it completes names and refuses what would loop.
    TermPicker *picker = form->superclassPicker();
    picker->setFocus();
    typeText(picker, L("Мебель"));
    QTest::keyClick(picker, Qt::Key_Return);
    QTRY_VERIFY(model().fits(chair, termId("Мебель")));
    QTRY_COMPARE(form->superclassList()->count(), 2); // Терм (new terms go under it) and Мебель
    QVERIFY(!form->superclassList()->findItems(L("Мебель"), Qt::MatchExactly).isEmpty());

    // The tree shows it under Мебель (twice: Мебель has two places in the sample).
    QTRY_VERIFY(!termRows(chair).isEmpty());
    QStringList parents;
    for (const QModelIndex &i : termRows(chair))
        parents << i.parent().data(ElementNameRole).toString();
    QVERIFY2(parents.contains(L("Мебель")), qPrintable(parents.join(QLatin1Char(','))));

    // Readable history, every step committed to the file.
    QCOMPARE(undo()->count(), 3);
    QCOMPARE(undo()->text(0), L("Create term Новый-терм").replace(L("Новый-терм"), L("New-term")));
    QCOMPARE(undo()->text(1), L("Rename term New-term to Кресло-мягкое"));
    QCOMPARE(undo()->text(2), L("Add superclass Кресло-мягкое → Мебель"));
    QVERIFY(m_window->isWindowModified());
    {
        Result<std::unique_ptr<Database>> other =
            Database::open(m_modelPath, Database::Mode::ReadOnly);
        QVERIFY(other.ok());
        Model reader(*other.value());
        QVERIFY(reader.fits(*reader.termId(L("Кресло-мягкое")), *reader.termId(L("Мебель"))));
    }

    // Undo and redo, as the user would: the shortcut.
    QTest::keySequence(m_window.get(), QKeySequence::Undo);
    QTRY_VERIFY(!model().fits(chair, termId("Мебель")));
    QTRY_COMPARE(form->superclassList()->count(), 1);
    // Redo is both Ctrl+Shift+Z and Ctrl+Y, on every platform.
    QTest::keySequence(m_window.get(), QKeySequence(QStringLiteral("Ctrl+Shift+Z")));
    QTRY_VERIFY(model().fits(chair, termId("Мебель")));
    QTRY_COMPARE(form->superclassList()->count(), 2);
    QTest::keySequence(m_window.get(), QKeySequence::Undo);
    QTRY_VERIFY(!model().fits(chair, termId("Мебель")));
    QTest::keySequence(m_window.get(), QKeySequence(QStringLiteral("Ctrl+Y")));
    QTRY_VERIFY(model().fits(chair, termId("Мебель")));
    QTRY_COMPARE(form->superclassList()->count(), 2);

    // A superclass that would make a cycle is not offered, and refused if typed.
    picker->setFocus();
    picker->setText(L("Кресло-мягкое"));
    QVERIFY(!picker->term());
    QVERIFY(!picker->problem().isEmpty());
    // Remove one with the form: Терм goes, Мебель stays.
    QListWidgetItem *root = form->superclassList()->findItems(L("Терм"), Qt::MatchExactly).value(0);
    QVERIFY(root);
    form->superclassList()->clearSelection();
    root->setSelected(true);
    form->removeSelectedSuperclasses();
    QTRY_COMPARE(form->superclassList()->count(), 1);
    QVERIFY(model().fits(chair, RootTermId)); // still, through Мебель
    QCOMPARE(undo()->text(undo()->count() - 1), L("Remove superclass Кресло-мягкое → Терм"));
}

void TestEditor::refusedNameStaysAsTyped()
{
    action("newTermAction")->trigger();
    TermForm *form = m_window->editor()->termForm();
    const Id created = m_window->currentElement().id;
    QLineEdit *name = form->nameEdit();
    QTRY_VERIFY(name->hasFocus());
    const int steps = undo()->count();
    // A name the model has: refused with one sentence; the field keeps what was typed.
    typeText(name, L("Кабинет"));
    QTest::keyClick(name, Qt::Key_Return);
    auto *message = form->findChild<QLabel *>(QStringLiteral("formMessage"));
    QTRY_VERIFY(message->isVisible());
    QVERIFY2(message->text().startsWith(L("A term named 'Кабинет' already exists")),
             qPrintable(message->text()));
    QCOMPARE(undo()->count(), steps);
    QCOMPARE(name->text(), L("Кабинет"));
    QVERIFY(name->hasFocus());
    QCOMPARE(name->selectedText(), L("Кабинет"));
    // Corrected, it is taken.
    QTest::keyClick(name, Qt::Key_End);
    typeText(name, L("-2"));
    QTest::keyClick(name, Qt::Key_Return);
    QTRY_COMPARE(model().term(created)->name, L("Кабинет-2"));
    QTRY_VERIFY(!message->isVisible());
    QCOMPARE(name->text(), L("Кабинет-2"));
}

void TestEditor::dragAddsAndMovesSuperclass()
{
    TermTreeModel *tree = m_window->navigator()->termModel();
    const Id wardrobe = termId("Шкаф-Платяной"), table = termId("Стол"), closet = termId("Шкаф");
    QVERIFY(wardrobe && table && closet);
    const QModelIndex from = termRows(wardrobe).value(0);
    QVERIFY(from.isValid());
    QCOMPARE(from.parent().data(ElementIdRole).toLongLong(), closet);
    const QModelIndex onto = termRows(table).value(0);
    QVERIFY(onto.isValid());

    // A plain drop adds the superclass.
    std::unique_ptr<QMimeData> mime(tree->mimeData({from}));
    QVERIFY(tree->canDropMimeData(mime.get(), Qt::CopyAction, -1, -1, onto));
    QVERIFY(tree->dropMimeData(mime.get(), Qt::CopyAction, -1, -1, onto));
    QTRY_VERIFY(model().superclasses(wardrobe).contains(table));
    QVERIFY(model().superclasses(wardrobe).contains(closet));
    QCOMPARE(undo()->text(undo()->count() - 1), L("Add superclass Шкаф-Платяной → Стол"));
    QTest::keySequence(m_window.get(), QKeySequence::Undo);
    QTRY_VERIFY(!model().superclasses(wardrobe).contains(table));

    // Shift (a move) also takes it from the parent it was dragged from: one step.
    tree = m_window->navigator()->termModel(); // rebuilt after the edit
    const QModelIndex again = termRows(wardrobe).value(0);
    mime.reset(tree->mimeData({again}));
    QVERIFY(tree->dropMimeData(mime.get(), Qt::MoveAction, -1, -1, termRows(table).value(0)));
    QTRY_COMPARE(model().superclasses(wardrobe), QList<Id>{table});
    QCOMPARE(undo()->text(undo()->count() - 1), L("Move Шкаф-Платяной from Шкаф to Стол"));
    QTest::keySequence(m_window.get(), QKeySequence::Undo);
    QTRY_COMPARE(model().superclasses(wardrobe), QList<Id>{closet});

    // A drop that makes a cycle is refused with a message; nothing changes.
    tree = m_window->navigator()->termModel();
    const int steps = undo()->count();
    mime.reset(tree->mimeData({termRows(closet).value(0)}));
    const QString shown = acceptMessageBox([&] {
        QVERIFY(
            tree->dropMimeData(mime.get(), Qt::CopyAction, -1, -1, termRows(wardrobe).value(0)));
    });
    QVERIFY2(shown.contains(QStringLiteral("cycle")), qPrintable(shown));
    QCOMPARE(undo()->count(), steps);
}

void TestEditor::groupValiditiesEdited()
{
    const Id group = *model().groupId(L("Стационарная-модель"));
    m_window->openElement({ElementKind::Group, group});
    GroupForm *form = m_window->editor()->groupForm();
    QTableView *table = form->propsTable();
    QAbstractItemModel *shown = table->model();
    QVERIFY(shown->rowCount() > 3);

    // Edit one validity in place (what the spin box delegate does).
    const QModelIndex v = shown->index(0, GroupPropsModel::ValidityColumn);
    const Id prop = shown->index(0, 0).data(GroupPropsModel::PropIdRole).toLongLong();
    QVERIFY(shown->flags(v) & Qt::ItemIsEditable);
    QVERIFY(shown->setData(v, 80));
    QCOMPARE(model().validity(group, prop), std::optional<int>(80));
    const QString fact = m_window->document()->factText(prop);
    QCOMPARE(undo()->text(undo()->count() - 1),
             L("Set validity of %1 in Стационарная-модель to 80").arg(fact));
    QTRY_COMPARE(shown->index(0, GroupPropsModel::MeaningColumn).data().toString(),
                 QStringLiteral("assumption"));
    QVERIFY(!shown->setData(v, 150)); // the spin box never offers it; the model refuses it

    // Bulk: three rows at once, one undo step.
    table->selectionModel()->clearSelection();
    for (int r = 1; r <= 3; ++r)
        table->selectionModel()->select(shown->index(r, 0),
                                        QItemSelectionModel::Select | QItemSelectionModel::Rows);
    const int steps = undo()->count();
    form->bulkValidity()->setValue(0);
    QVERIFY(form->setSelectedValidity(0));
    QCOMPARE(undo()->count(), steps + 1);
    QCOMPARE(undo()->text(steps), L("Set validity of 3 prop(s) in Стационарная-модель to 0"));
    QTRY_COMPARE(shown->index(2, GroupPropsModel::MeaningColumn).data().toString(),
                 QStringLiteral("false"));
    action("undoAction")->trigger();
    QTRY_COMPARE(shown->index(2, GroupPropsModel::ValidityColumn).data().toInt(), 100);

    // The filter narrows by predicate or term, Cyrillic in any case.
    form->filterEdit()->setText(L("кабинет"));
    QTRY_VERIFY(shown->rowCount() > 0);
    for (int r = 0; r < shown->rowCount(); ++r)
        QVERIFY(shown->index(r, 0).data().toString().contains(L("Кабинет")));
    form->filterEdit()->clear();

    // A new fact, picked slot by slot (only fitting terms), joins the group in one step.
    form->bulkValidity()->setValue(70);
    const Id inHall = *model().predicateId(L("_НАХОДИТСЯ-В_"));
    const QList<Id> where{termId("Стол-письменный"), termId("Кабинет")};
    QVERIFY(!model().findProp(inHall, where));
    const int rows = shown->rowCount();
    form->factPicker()->setFact(inHall, where);
    QVERIFY2(form->factPicker()->fact(), qPrintable(form->factPicker()->problem()));
    QTest::mouseClick(form->factPicker()->addButton(), Qt::LeftButton);
    QTRY_COMPARE(shown->rowCount(), rows + 1);
    const std::optional<Id> added = model().findProp(inHall, where);
    QVERIFY(added);
    QCOMPARE(model().validity(group, *added), std::optional<int>(70));
    QCOMPARE(
        undo()->text(undo()->count() - 1),
        L("Add _НАХОДИТСЯ-В_(Стол-письменный, Кабинет) to Стационарная-модель with validity 70"));
    action("undoAction")->trigger();
    QTRY_COMPARE(shown->rowCount(), rows);
    QVERIFY(!model().findProp(inHall, where)); // the new prop went with the step

    // Del removes the selected props from the group (and Undo puts them back).
    const int before = shown->rowCount();
    table->setFocus();
    table->selectionModel()->clearSelection();
    table->selectRow(0);
    QTest::keyClick(table, Qt::Key_Delete);
    QTRY_COMPARE(shown->rowCount(), before - 1);
    action("undoAction")->trigger();
    QTRY_COMPARE(shown->rowCount(), before);
}

void TestEditor::deleteAndUndo()
{
    action("newTermAction")->trigger();
    const Id fresh = m_window->editor()->element().id;
    QVERIFY(fresh);
    QVERIFY(model().term(fresh));
    m_window->navigator()->setFocus();
    QVERIFY(m_window->deleteCurrentElement());
    QVERIFY(model().term(fresh)->deleted);
    QTRY_VERIFY(termRows(fresh).isEmpty());
    action("undoAction")->trigger();
    QTRY_VERIFY(!model().term(fresh)->deleted);
    QTRY_VERIFY(!termRows(fresh).isEmpty());

    // A term still in use is not deleted: the dialog says why, and nothing changes.
    m_window->openElement({ElementKind::Term, termId("Помещение")});
    const QString shown = acceptMessageBox([&] { QVERIFY(!m_window->deleteCurrentElement()); });
    QVERIFY(!shown.isEmpty());
    QVERIFY(!model().term(termId("Помещение"))->deleted);
}

void TestEditor::renameWithF2FollowsEverywhere()
{
    const Id door = termId("Дверь-Х");
    m_window->openElement({ElementKind::Term, door});
    QTest::keyClick(m_window.get(), Qt::Key_F2);
    TermForm *form = m_window->editor()->termForm();
    QTRY_VERIFY(form->nameEdit()->hasFocus());
    QCOMPARE(form->nameEdit()->selectedText(), L("Дверь-Х"));
    typeText(form->nameEdit(), L("Дверь-Прихожая"));
    QTest::keyClick(form->nameEdit(), Qt::Key_Return);
    QTRY_COMPARE(model().termName(door), L("Дверь-Прихожая"));
    // The rule that uses it prints the new name; the tree shows it.
    m_window->openElement({ElementKind::Rule, *model().ruleId(L("Дверь_закрылась"))});
    QVERIFY(
        m_window->editor()->notationPane()->editor()->toPlainText().contains(L("Дверь-Прихожая")));
    QVERIFY(!termRows(door).isEmpty());
    QCOMPARE(termRows(door).first().data(ElementNameRole).toString(), L("Дверь-Прихожая"));

    // Under a filter the new name does not match while its superclass still does: the term
    // stays in the editor with its name focused, and its superclass does not become current
    // (the next keys must not rename Дверь).
    NavigatorPage *terms = m_window->navigator()->page(Navigator::Terms);
    m_window->navigator()->setCurrentPage(Navigator::Terms);
    terms->filterEdit()->setText(L("двер"));
    terms->applyFilter();
    QVERIFY(m_window->navigator()->selectElement({ElementKind::Term, door}));
    QTest::keyClick(m_window.get(), Qt::Key_F2);
    QTRY_VERIFY(form->nameEdit()->hasFocus());
    typeText(form->nameEdit(), L("Вход-в-прихожую"));
    QTest::keyClick(form->nameEdit(), Qt::Key_Return);
    QTRY_COMPARE(model().termName(door), L("Вход-в-прихожую"));
    QTest::qWait(50);
    QCOMPARE(m_window->editor()->element(), (ElementRef{ElementKind::Term, door}));
    QVERIFY(terms->currentElement().isNull());
    QCOMPARE(form->nameEdit()->text(), L("Вход-в-прихожую"));
}

void TestEditor::undoKeysInFields()
{
    const Id door = termId("Дверь-Х");
    m_window->openElement({ElementKind::Term, door});
    TermForm *form = m_window->editor()->termForm();
    QLineEdit *name = form->nameEdit();
    name->setFocus();
    QTRY_VERIFY(name->hasFocus());
    // Typing not yet recorded: Ctrl+Z takes the letters back, the model is untouched.
    name->end(false);
    typeText(name, L("-2"));
    QCOMPARE(name->text(), L("Дверь-Х-2"));
    const int steps = undo()->count();
    QTest::keySequence(name, QKeySequence::Undo);
    QCOMPARE(name->text(), L("Дверь-Х"));
    QCOMPARE(undo()->count(), steps);
    QCOMPARE(undo()->index(), steps);
    // Recorded (Enter): the next Ctrl+Z, still in the field, undoes the rename itself.
    name->selectAll();
    typeText(name, L("Дверь-Кухни"));
    QTest::keyClick(name, Qt::Key_Return);
    QTRY_COMPARE(model().termName(door), L("Дверь-Кухни"));
    QVERIFY(name->hasFocus());
    QTest::keySequence(name, QKeySequence::Undo);
    QTRY_COMPARE(model().termName(door), L("Дверь-Х"));
    QTRY_COMPARE(name->text(), L("Дверь-Х"));
    QTest::keySequence(name, QKeySequence::Redo);
    QTRY_COMPARE(model().termName(door), L("Дверь-Кухни"));
    // Leaving the field does not record the name again.
    form->descEdit()->setFocus();
    QTest::qWait(20);
    QCOMPARE(undo()->index(), undo()->count());
    QCOMPARE(undo()->text(undo()->count() - 1), L("Rename term Дверь-Х to Дверь-Кухни"));
}

void TestEditor::backAndForward()
{
    const Id a = termId("Шкаф"), b = termId("Стол");
    const Id rule = *model().ruleId(L("Дверь_закрылась"));
    m_window->openElement({ElementKind::Term, a});
    m_window->openElement({ElementKind::Term, b});
    m_window->openElement({ElementKind::Rule, rule});
    QTest::keyClick(m_window.get(), Qt::Key_Left, Qt::AltModifier);
    QCOMPARE(m_window->editor()->element(), (ElementRef{ElementKind::Term, b}));
    QTest::keyClick(m_window.get(), Qt::Key_Left, Qt::AltModifier);
    QCOMPARE(m_window->editor()->element(), (ElementRef{ElementKind::Term, a}));
    QTest::keyClick(m_window.get(), Qt::Key_Right, Qt::AltModifier);
    QTest::keyClick(m_window.get(), Qt::Key_Right, Qt::AltModifier);
    QCOMPARE(m_window->editor()->element(), (ElementRef{ElementKind::Rule, rule}));
    QCOMPARE(m_window->navigator()->currentElement(), (ElementRef{ElementKind::Rule, rule}));
}

void TestEditor::settingsNameTheEditor()
{
    auto recUser = [&](Id term) {
        QSqlQuery q(m_window->document()->database().sql());
        q.prepare(QStringLiteral("SELECT RecUser FROM Terms WHERE ID = ?"));
        q.addBindValue(term);
        return q.exec() && q.next() ? q.value(0).toString() : QString();
    };
    // The name from the settings (set in initTestCase) is written with every edit.
    const Id door = termId("Дверь-Х");
    QVERIFY(m_window->document()->perform(model().describeTerm(door, L("Входная дверь"))));
    QCOMPARE(recUser(door), L("инженер"));
    // Changed in the Settings dialog: the next edit carries the new name.
    SettingsDialog dialog(m_window.get());
    dialog.userEdit()->setText(L("Петров"));
    dialog.languageCombo()->setCurrentIndex(dialog.languageCombo()->findData(QStringLiteral("ru")));
    QTimer::singleShot(0, &dialog, &SettingsDialog::accept);
    QCOMPARE(dialog.exec(), int(QDialog::Accepted));
    QCOMPARE(SettingsDialog::userName(), L("Петров"));
    QCOMPARE(SettingsDialog::language(), QStringLiteral("ru"));
    m_window->document()->model().setUser(
        SettingsDialog::userName()); // what the window does on accept
    QVERIFY(m_window->document()->perform(model().describeTerm(door, L("Дверь в прихожую"))));
    QCOMPARE(recUser(door), L("Петров"));
    QSettings().setValue(QStringLiteral("user/name"), L("инженер"));
    QSettings().remove(QStringLiteral("ui/language"));
}

void TestEditor::shoot(const QString &name, QSize size)
{
    m_window->resize(size);
    QApplication::processEvents();
    QTest::qWait(50);
    const QString file = QStringLiteral(SEMA_SCREENSHOT_DIR "/") + name;
    QVERIFY2(m_window->grab().save(file), qPrintable(file));
    qInfo("screenshot: %s", qPrintable(file));
}

void TestEditor::screenshots()
{
    for (const bool russian : {false, true}) {
        // As the application does: English takes its plural forms from sema_en.qm.
        const QString lang = russian ? QStringLiteral("ru") : QStringLiteral("en");
        QTranslator translator;
        if (!translator.load(QStringLiteral(SEMA_QM_DIR "/sema_%1.qm").arg(lang)))
            QSKIP("the .qm files are not built");
        QApplication::installTranslator(&translator);
        m_window = std::make_unique<MainWindow>();
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(m_window->loadFile(m_modelPath).ok());
        QVERIFY(waitForChecks());
        for (const QSize size : {QSize(1280, 800), QSize(1920, 1080)}) {
            const QString suffix =
                QStringLiteral("_%1_%2x%3.png").arg(lang).arg(size.width()).arg(size.height());
            m_window->openElement({ElementKind::Term, termId("Шкаф")});
            shoot(QStringLiteral("editor_term") + suffix, size);
            m_window->openElement({ElementKind::Group, *model().groupId(L("Стационарная-модель"))});
            shoot(QStringLiteral("editor_group") + suffix, size);
            m_window->openElement(
                {ElementKind::Rule, *model().ruleId(L("Движение-РБ-из_в_через_"))});
            shoot(QStringLiteral("editor_rule") + suffix, size);
        }
        m_window.reset();
        QApplication::removeTranslator(&translator);
    }
}

QTEST_MAIN(TestEditor)
