// The main window test, in two files: the navigator's trees, the filter, the
// details, English notation and the screenshots in tst_mainwindow.cpp; opening,
// dropping and exporting files, a file that is not a model, a paper-schema
// file and the settings that persist in tst_mainwindow_files.cpp; another program
// writing the same model in tst_mainwindow_shared.cpp.
#pragma once

#include "elementref.h"
#include "mainwindow.h"
#include "model/model.h"
#include "navigator.h"

#include <QAbstractItemModel>
#include <QApplication>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <functional>
#include <memory>

namespace mainwindowtest {

inline QString L(const char *s)
{
    return QString::fromUtf8(s);
}

// Every row of a model, depth first, reading lazy children as it goes.
inline void visit(QAbstractItemModel *m,
                  const QModelIndex &parent,
                  const std::function<void(const QModelIndex &)> &f,
                  bool fetch)
{
    if (fetch && m->canFetchMore(parent))
        m->fetchMore(parent);
    for (int r = 0; r < m->rowCount(parent); ++r) {
        const QModelIndex i = m->index(r, 0, parent);
        f(i);
        visit(m, i, f, fetch);
    }
}

inline QStringList names(QAbstractItemModel *m, bool fetch = false)
{
    QStringList out;
    visit(
        m, {}, [&](const QModelIndex &i) { out << i.data(sema::ui::ElementNameRole).toString(); },
        fetch);
    out.removeAll(QString());
    return out;
}

// Accepts the next message box the window shows, keeping its text and its
// informative text, as a user who reads it and clicks OK.
class MessageBoxReader final
{
public:
    MessageBoxReader()
    {
        m_timer.setInterval(20);
        QObject::connect(&m_timer, &QTimer::timeout, &m_timer, [this] {
            auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
            if (!box)
                return;
            m_shown = box->text() + QLatin1Char('\n') + box->informativeText();
            box->accept();
            m_timer.stop();
        });
        m_timer.start();
    }
    const QString &shown() const { return m_shown; }

private:
    QTimer m_timer;
    QString m_shown;
};

} // namespace mainwindowtest

class TestMainWindow final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();
    void cleanup();

    void opensModel();
    void termTreeIsLazy();
    void termWithTwoParentsAppearsTwice();
    void filterIgnoresCase();
    void everyModelPassesTester();
    void selectionShowsNotation();
    void groupShowsPropsTable();
    void notAModelIsAnError();
    void opensPaperSchemaFile();
    void olderModelThatCannotBeUpgradedOpensReadOnly();
    void plantedTriggerOpensReadOnly();
    void anotherProgramsEditIsShown();
    void anotherProgramsEditKeepsTypedNotation();
    void undoOfAnotherProgramsChangeIsRefused();
    void twoWindowsAndTheCliShareOneModel();
    void renameOnStaleDataIsRefused();
    void notationApplyOnStaleDataIsRefused();
    void waitForAnotherWriterIsShown();
    void changeHistoryShowsWhoAndReverts();
    void dropOpensModel();
    void robotExportAsksAboutErrors();
    void settingsPersist();
    void englishNotation();
    void screenshots();

private:
    void select(sema::ui::Navigator::Page page, const QString &name);

    QTemporaryDir m_dir;
    QString m_modelPath;
    sema::Stats m_stats;
    std::unique_ptr<sema::ui::MainWindow> m_window;
};
