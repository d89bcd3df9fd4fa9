// The rule form test: this file, the form in the main window at the sizes a user
// has (1280×800 and 1920×1080), in Russian, whose labels are the longest: the
// form fits its pane (no horizontal scrolling, nothing cut at the right), a
// statement's slots show without scrolling, and the field + moves the focus to
// is scrolled into view. And the window's screenshots in both languages.
#include "elementeditor.h"
#include "mainwindow.h"
#include "namechooser.h"
#include "statementlist.h"
#include "termpicker.h"
#include "tst_ruleform.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QListWidget>
#include <QScrollArea>
#include <QScrollBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolButton>
#include <QTranslator>

using namespace sema;
using namespace sema::ui;
using namespace ruleformtest;

namespace {

// The Russian translation, installed for the scope (the window is made inside it).
struct Translation
{
    QTranslator translator;
    bool loaded = false;
    explicit Translation(bool russian)
    {
        if (russian && translator.load(QStringLiteral(SEMA_QM_DIR "/sema_ru.qm")))
            loaded = QApplication::installTranslator(&translator);
    }
    ~Translation()
    {
        if (loaded)
            QApplication::removeTranslator(&translator);
    }
    Q_DISABLE_COPY_MOVE(Translation)
};

void settle()
{
    // The layouts ask again when one they nest in changed: until they are done.
    for (int i = 0; i < 5; ++i) {
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
        QApplication::processEvents();
    }
}

// The part of w the scroll area's viewport shows, in the viewport's coordinates.
QRect inViewport(const QScrollArea *scroll, const QWidget *w)
{
    return {w->mapTo(scroll->viewport(), QPoint(0, 0)), w->size()};
}

QString describe(const QRect &r)
{
    return QStringLiteral("(%1,%2 %3×%4)").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height());
}

} // namespace

void TestRuleForm::openWindow(std::unique_ptr<MainWindow> &window, QSize size)
{
    const QString path = m_dir.filePath(QStringLiteral("window-%1.db").arg(++m_copies));
    QVERIFY(QFile::copy(m_template, path));
    window = std::make_unique<MainWindow>();
    window->resize(size);
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    QApplication::setActiveWindow(window.get());
    const Status s = window->loadFile(path);
    QVERIFY2(s.ok(), qPrintable(s.error()));
    window->resize(size);
    settle();
}

void TestRuleForm::showInWindow(MainWindow &window, const char *name, int tab, int row)
{
    const std::optional<Id> id = window.document()->model().ruleId(L(name));
    QVERIFY2(id, name);
    window.openElement({ElementKind::Rule, *id});
    RuleForm *form = window.editor()->ruleForm();
    form->tabs()->setCurrentIndex(tab);
    if (tab != RuleForm::ParamsTab && row >= 0)
        form->statementList(Section(tab))->setCurrentRow(row);
    settle();
    window.editor()->formScrollArea()->verticalScrollBar()->setValue(0);
    settle();
}

void TestRuleForm::fitsTheWindowInRussian()
{
    const Translation ru(true);
    if (!ru.loaded)
        QSKIP("sema_ru.qm is not built");
    std::unique_ptr<MainWindow> window;
    openWindow(window, {1280, 800});
    if (QTest::currentTestFailed())
        return;
    ElementEditor *editor = window->editor();
    QScrollArea *scroll = editor->formScrollArea();
    RuleForm *form = editor->ruleForm();

    for (const char *name :
         {"Дверь_закрылась", "Движение-РБ-из_в_через_", "Остановка-из-за-близости-препятствия"}) {
        for (int tab = RuleForm::ParamsTab; tab <= RuleForm::EffectDelTab; ++tab) {
            showInWindow(*window, name, tab, 0);
            const QString where = QStringLiteral("%1, tab %2").arg(L(name)).arg(tab);
            const int viewport = scroll->viewport()->width();
            QVERIFY2(!scroll->horizontalScrollBar()->isVisible(), qPrintable(where));
            QVERIFY2(scroll->widget()->width() <= viewport,
                     qPrintable(QStringLiteral("%1: the form is %2 wide in %3")
                                    .arg(where)
                                    .arg(scroll->widget()->width())
                                    .arg(viewport)));
            QVERIFY2(form->sizeHint().width() <= viewport,
                     qPrintable(QStringLiteral("%1: the form asks for %2 of %3")
                                    .arg(where)
                                    .arg(form->sizeHint().width())
                                    .arg(viewport)));
            // Nothing cut at the right: the fields and the buttons beside the lists.
            QList<QWidget *> parts{form->typeCombo(), form->probabilityHint(), form->descEdit(),
                                   form->addParamButton(), form->paramDownButton()};
            for (int s = 0; s < SectionCount; ++s) {
                StatementList *list = form->statementList(Section(s + 1));
                parts << list->addButton() << list->downButton() << list->predicateCombo();
                for (int slot = 0; slot < list->slotCount(); ++slot)
                    parts << list->argPicker(slot);
            }
            for (QWidget *w : std::as_const(parts)) {
                if (!w->isVisible())
                    continue;
                const QRect r = inViewport(scroll, w);
                QVERIFY2(r.left() >= 0 && r.right() < viewport,
                         qPrintable(QStringLiteral("%1: %2 at %3 in a viewport %4 wide")
                                        .arg(where, w->objectName(), describe(r))
                                        .arg(viewport)));
            }
        }
    }

    // A statement's slots show under it without scrolling the form.
    showInWindow(*window, "Дверь_закрылась", RuleForm::PreconditionTab, 0);
    QVERIFY(form->tabs()->tabText(RuleForm::PreconditionTab).startsWith(L("Предусловие")));
    StatementList *pre = form->statementList(Section::Precondition);
    QCOMPARE(pre->slotCount(), 2);
    for (int slot = 0; slot < pre->slotCount(); ++slot) {
        const QRect r = inViewport(scroll, pre->argPicker(slot));
        QVERIFY2(scroll->viewport()->rect().contains(r),
                 qPrintable(QStringLiteral("slot %1 at %2 in a viewport of %3")
                                .arg(slot + 1)
                                .arg(describe(r), describe(scroll->viewport()->rect()))));
    }

    // + moves the focus to the field to type in: the user must see it.
    const auto focusShown = [&](const QString &where) {
        QWidget *focus = QApplication::focusWidget();
        QVERIFY2(focus && form->isAncestorOf(focus), qPrintable(where));
        QTRY_VERIFY2(
            scroll->viewport()->rect().contains(inViewport(scroll, focus)),
            qPrintable(QStringLiteral("%1: %2 at %3 in a viewport of %4")
                           .arg(where, focus->objectName(), describe(inViewport(scroll, focus)),
                                describe(scroll->viewport()->rect()))));
    };
    for (const char *name : {"Дверь_закрылась", "Движение-РБ-из_в_через_"})
        for (int s = 0; s < SectionCount; ++s) {
            showInWindow(*window, name, s + 1, 0);
            StatementList *list = form->statementList(Section(s + 1));
            QTest::mouseClick(list->addButton(), Qt::LeftButton);
            QTRY_VERIFY(list->newPredicateChooser()->isVisible());
            QVERIFY(list->newPredicateChooser()->isAncestorOf(QApplication::focusWidget()) ||
                    QApplication::focusWidget() == list->newPredicateChooser());
            focusShown(QStringLiteral("%1, + in section %2").arg(L(name)).arg(s + 1));
            list->cancelNewStatement();
        }
    showInWindow(*window, "Движение-РБ-из_в_через_", RuleForm::ParamsTab, -1);
    const int params = form->paramTable()->rowCount();
    QTest::mouseClick(form->addParamButton(), Qt::LeftButton);
    QTRY_COMPARE(form->paramTable()->rowCount(), params + 1);
    QTRY_COMPARE(QApplication::focusWidget(), static_cast<QWidget *>(form->paramTerm(params)));
    focusShown(QStringLiteral("+ in Parameters"));
}

void TestRuleForm::windowScreenshots()
{
    const QString dir = QStringLiteral(SEMA_SCREENSHOT_DIR);
    QVERIFY(QDir().mkpath(dir));
    for (const bool russian : {false, true}) {
        const Translation translation(russian);
        if (russian && !translation.loaded)
            QSKIP("sema_ru.qm is not built");
        const QString lang = russian ? QStringLiteral("ru") : QStringLiteral("en");
        for (const QSize size : {QSize(1280, 800), QSize(1920, 1080)}) {
            std::unique_ptr<MainWindow> window;
            openWindow(window, size);
            if (QTest::currentTestFailed())
                return;
            const QString suffix =
                QStringLiteral("_%1_%2x%3.png").arg(lang).arg(size.width()).arg(size.height());
            const auto shoot = [&](const QString &name) {
                settle();
                QTest::qWait(50);
                const QString file = dir + QLatin1Char('/') + name + suffix;
                QVERIFY2(window->grab().save(file), qPrintable(file));
                qInfo("screenshot: %s", qPrintable(file));
            };
            showInWindow(*window, "Дверь_закрылась", RuleForm::ParamsTab, -1);
            shoot(QStringLiteral("window-rule-params"));
            showInWindow(*window, "Дверь_закрылась", RuleForm::PreconditionTab, 0);
            shoot(QStringLiteral("window-rule-statement"));
            StatementList *pre = window->editor()->ruleForm()->statementList(Section::Precondition);
            QTest::mouseClick(pre->addButton(), Qt::LeftButton);
            shoot(QStringLiteral("window-rule-add"));
            pre->cancelNewStatement();
            showInWindow(*window, "Движение-РБ-из_в_через_", RuleForm::PreconditionTab, 2);
            shoot(QStringLiteral("window-rule-long"));
        }
    }
}
