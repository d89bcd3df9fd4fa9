// The main window's files: new, open, recent, import and export, saving a
// paper-schema file as a Sema model, and files dropped on the window.
#include "document.h"
#include "export/robotexport.h"
#include "mainwindow.h"
#include "notation/loader.h"
#include "notation/printer.h"
#include "problemsdock.h"
#include "problemsmodel.h"
#include "settingsdialog.h"
#include "store/database.h"
#include "store/transfer.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QToolButton>
#include <QTreeView>
#include <QUrl>

#include <optional>

namespace sema::ui {

namespace {

const QString RecentFilesKey = QStringLiteral("recentFiles");
const QString LastFileKey = QStringLiteral("lastFile");
const QString LastServerKey = QStringLiteral("lastServerModel");

// A file next to the open model with its name and a suffix: where save dialogs
// open (the current directory is the folder Sema was started in).
QString besideModelOf(const QString &model, const QString &suffix)
{
    // A server model has no folder: its exports start in the home folder, named after it.
    if (Result<ServerLocation> where = parseServerLocation(model); isServerLocation(model))
        return QDir::home().filePath((where ? where->model : QStringLiteral("model")) + suffix);
    const QFileInfo info(model);
    return info.absoluteDir().filePath(info.completeBaseName() + suffix);
}

QString canonical(const QString &path)
{
    if (isServerLocation(path))
        return path;
    const QFileInfo info(path);
    const QString c = info.canonicalFilePath();
    return c.isEmpty() ? info.absoluteFilePath() : c;
}

const QString ModelFilter()
{
    return MainWindow::tr("Sema models (*.db *.sqlite *.sqlite3 *.sema);;All files (*)");
}

// A long operation: the wait cursor for its duration.
struct BusyCursor
{
    BusyCursor() { QApplication::setOverrideCursor(Qt::WaitCursor); }
    ~BusyCursor() { QApplication::restoreOverrideCursor(); }
    BusyCursor(const BusyCursor &) = delete;
    BusyCursor &operator=(const BusyCursor &) = delete;
};

} // namespace

void MainWindow::createFileActions()
{
    m_newAction = new QAction(style()->standardIcon(QStyle::SP_FileIcon), tr("&New Model…"), this);
    m_newAction->setShortcut(QKeySequence::New);
    m_newAction->setStatusTip(tr("Create an empty model file"));
    connect(m_newAction, &QAction::triggered, this, &MainWindow::showNewDialog);

    m_openAction =
        new QAction(style()->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), this);
    m_openAction->setShortcut(QKeySequence::Open);
    m_openAction->setStatusTip(tr("Open a model file"));
    connect(m_openAction, &QAction::triggered, this, &MainWindow::showOpenDialog);

    m_openServerAction = new QAction(tr("Open from &Server…"), this);
    m_openServerAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    m_openServerAction->setStatusTip(tr("Open a model a team shares on a PostgreSQL server"));
    connect(m_openServerAction, &QAction::triggered, this, &MainWindow::showOpenServerDialog);

    m_closeAction = new QAction(tr("&Close Model"), this);
    m_closeAction->setShortcuts(
        {QKeySequence(Qt::CTRL | Qt::Key_W), QKeySequence(Qt::CTRL | Qt::Key_F4)});
    m_closeAction->setStatusTip(tr("Close the open model"));
    connect(m_closeAction, &QAction::triggered, this, &MainWindow::closeFile);

    m_reloadAction =
        new QAction(style()->standardIcon(QStyle::SP_BrowserReload), tr("&Reload"), this);
    m_reloadAction->setShortcut(QKeySequence::Refresh);
    m_reloadAction->setStatusTip(tr("Read the model file again (after sema-cli changed it)"));
    connect(m_reloadAction, &QAction::triggered, this, [this] {
        if (m_document)
            openFile(m_document->path());
    });

    m_importAction = new QAction(tr("&Import Notation…"), this);
    m_importAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    m_importAction->setStatusTip(
        tr("Add the terms, facts, rules and plans of a text file to the model (undoable)"));
    connect(m_importAction, &QAction::triggered, this, &MainWindow::showImportDialog);

    m_exportRobotAction = new QAction(tr("&Robot Database…"), this);
    m_exportRobotAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    m_exportRobotAction->setStatusTip(tr("Write the database the robot reads"));
    connect(m_exportRobotAction, &QAction::triggered, this, &MainWindow::showExportRobotDialog);

    m_exportNotationAction = new QAction(tr("&Text Notation…"), this);
    m_exportNotationAction->setStatusTip(tr("Write the whole model in the paper's notation"));
    connect(m_exportNotationAction, &QAction::triggered, this,
            &MainWindow::showExportNotationDialog);

    m_saveAsSemaAction = new QAction(tr("Save as Sema &Model…"), this);
    m_saveAsSemaAction->setStatusTip(
        tr("Copy a database in the paper's schema to a new Sema model you can edit"));
    connect(m_saveAsSemaAction, &QAction::triggered, this, &MainWindow::showSaveAsSemaDialog);

    m_quitAction = new QAction(tr("&Quit"), this);
    m_quitAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));
    m_quitAction->setMenuRole(QAction::QuitRole);
    m_quitAction->setStatusTip(tr("Quit Sema"));
    connect(m_quitAction, &QAction::triggered, this, &QWidget::close);

    m_clearRecentAction = new QAction(tr("&Clear Recent Files"), this);
    connect(m_clearRecentAction, &QAction::triggered, this, [this] {
        QSettings().remove(RecentFilesKey);
        updateRecentFilesMenu();
    });
}

QStringList MainWindow::recentFiles() const
{
    return QSettings().value(RecentFilesKey).toStringList();
}

void MainWindow::addRecentFile(const QString &path)
{
    QStringList files = recentFiles();
    const QString c = canonical(path);
    files.removeAll(c);
    files.prepend(c);
    while (files.size() > MaxRecentFiles)
        files.removeLast();
    QSettings().setValue(RecentFilesKey, files);
    updateRecentFilesMenu();
}

void MainWindow::updateRecentFilesMenu()
{
    m_recentMenu->clear();
    const QStringList files = recentFiles();
    for (qsizetype i = 0; i < files.size(); ++i) {
        const QString &path = files[i];
        // &1 … &8: the digit is the menu shortcut.
        QAction *a =
            m_recentMenu->addAction(QStringLiteral("&%1  %2").arg(i + 1).arg(locationName(path)));
        a->setStatusTip(QDir::toNativeSeparators(path));
        a->setToolTip(QDir::toNativeSeparators(path));
        // A server is only asked when the model is opened.
        a->setEnabled(isServerLocation(path) || QFileInfo::exists(path));
        connect(a, &QAction::triggered, this, [this, path] { openFile(path); });
    }
    if (files.isEmpty()) {
        QAction *none = m_recentMenu->addAction(tr("No Recent Files"));
        none->setEnabled(false);
    } else {
        m_recentMenu->addSeparator();
        m_recentMenu->addAction(m_clearRecentAction);
    }
}

bool MainWindow::isModelFileName(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("db") || suffix == QLatin1String("sqlite") ||
           suffix == QLatin1String("sqlite3") || suffix == QLatin1String("sema");
}

Status MainWindow::loadFile(const QString &path)
{
    Result<std::unique_ptr<Document>> doc = Document::open(path);
    if (!doc)
        return Error{doc.error()};
    setDocument(std::move(doc.value()));
    addRecentFile(path);
    QSettings().setValue(LastFileKey, m_document->path());
    statusBar()->showMessage(m_document->isReadOnly()
                                 ? tr("Opened %1 read-only.").arg(m_document->fileName())
                                 : tr("Opened %1.").arg(m_document->fileName()),
                             StatusMessageMs);
    return {};
}

bool MainWindow::openFile(const QString &path)
{
    Status s = [&] {
        const BusyCursor busy;
        return loadFile(path);
    }();
    if (s)
        return true;
    showError(tr("Cannot Open Model"),
              tr("“%1” could not be opened as a model.").arg(locationName(path)), s.error());
    updateRecentFilesMenu();
    return false;
}

bool MainWindow::openLastFile()
{
    const QString last = QSettings().value(LastFileKey).toString();
    if (last.isEmpty() || (!isServerLocation(last) && !QFileInfo::exists(last)))
        return false;
    return openFile(last);
}

void MainWindow::closeFile()
{
    setDocument(nullptr);
    QSettings().remove(LastFileKey);
}

Status MainWindow::newFile(const QString &path)
{
    if (QFileInfo::exists(path))
        return Error{tr("%1 already exists; a new model needs a new file.").arg(path)};
    Result<std::unique_ptr<Database>> db = Database::create(path, SettingsDialog::userName());
    if (!db)
        return Error{db.error()};
    db.value().reset(); // closed, then opened as any model is
    return loadFile(path);
}

Status MainWindow::importNotation(const QString &path)
{
    if (!m_document || m_document->isReadOnly())
        return Error{tr("No model is open for editing.")};
    Result<notation::LoadReport> report = [&] {
        const BusyCursor busy;
        return notation::loadFile(m_document->model(), path, true);
    }();
    if (!report)
        return Error{report.error()};
    Edit edit = report->edit;
    edit.description = tr("Import %1").arg(QFileInfo(path).fileName());
    if (Status s = m_document->perform(edit); !s)
        return s;
    QString message = tr("Imported %1: %2 terms, %3 facts, %4 rules.")
                          .arg(QFileInfo(path).fileName())
                          .arg(report->terms)
                          .arg(report->props)
                          .arg(report->rules);
    if (!report->warnings.isEmpty())
        message += QLatin1Char(' ') + tr("%n warning(s): %1", nullptr, int(report->warnings.size()))
                                          .arg(report->warnings.first());
    statusBar()->showMessage(message, StatusMessageMs * 2);
    return {};
}

Status MainWindow::exportNotation(const QString &path)
{
    if (!m_document)
        return Error{tr("No model is open.")};
    const BusyCursor busy;
    return writeTextFile(
        path, notation::Printer(m_document->model(), m_document->notationLanguage()).model());
}

Result<QStringList> MainWindow::exportBlockers() const
{
    if (!m_document)
        return Error{tr("No model is open.")};
    const BusyCursor busy;
    std::optional<check::Checker> ownCheck;
    const check::Checker *checker = m_problems->model()->checker();
    if (!checker) {
        Result<check::Checker> run = check::Checker::run(m_document->database());
        if (!run)
            return Error{run.error()};
        checker = &ownCheck.emplace(std::move(*run));
    }
    QStringList lines;
    for (const check::Diagnostic &d : checker->exportBlockers())
        lines.append(ProblemsModel::elementText(*checker, d) + QStringLiteral(": ") +
                     checker->message(d));
    return lines;
}

Status MainWindow::exportRobot(const QString &path, bool force)
{
    if (!m_document)
        return Error{tr("No model is open.")};
    if (!force) {
        Result<QStringList> blockers = exportBlockers();
        if (!blockers)
            return Error{blockers.error()};
        if (!blockers->isEmpty())
            return Error{tr("The model has %n error(s) the robot would act on; not exported. "
                            "The first: %1",
                            nullptr, int(blockers->size()))
                             .arg(blockers->first())};
    }
    const BusyCursor busy;
    Result<RobotExportReport> r =
        exportRobotDatabase(m_document->model(), path, SettingsDialog::userName());
    if (!r)
        return Error{r.error()};
    statusBar()->showMessage(tr("Wrote the robot database %1: %2 terms, %3 rules, %4 scripts.")
                                 .arg(QFileInfo(path).fileName())
                                 .arg(r->terms)
                                 .arg(r->rules)
                                 .arg(r->scripts),
                             StatusMessageMs * 2);
    return {};
}

Status MainWindow::saveAsSemaModel(const QString &path)
{
    if (!m_document)
        return Error{tr("No model is open.")};
    if (QFileInfo::exists(path))
        return Error{tr("%1 already exists; choose a new file.").arg(path)};
    const BusyCursor busy;
    if (m_document->database().isServer()) {
        // A copy of a server model is a whole-model copy, like sema-cli pull.
        Result<CopyReport> copied =
            copyModel(m_document->database(), path, SettingsDialog::userName(), false);
        if (!copied)
            return Error{copied.error()};
        return loadFile(path);
    }
    if (Status s = m_document->database().backupTo(path); !s)
        return s;
    Result<std::unique_ptr<Database>> copy = Database::open(path, Database::Mode::ReadWrite);
    if (!copy)
        return Error{copy.error()};
    Result<QString> backup = (*copy)->upgrade();
    if (!backup) {
        copy.value().reset();
        QFile::remove(path);
        return Error{backup.error()};
    }
    // The upgrade keeps a copy of what it started from; here that is a copy of a copy.
    if (!backup->isEmpty())
        QFile::remove(*backup);
    copy.value().reset();
    return loadFile(path);
}

// ---------------------------------------------------------------- dialogs

void MainWindow::showOpenDialog()
{
    QString dir;
    for (const QString &model :
         (m_document ? QStringList{m_document->path()} : QStringList()) + recentFiles())
        if (!isServerLocation(model)) {
            dir = QFileInfo(model).absolutePath();
            break;
        }
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Model"), dir, ModelFilter());
    if (!path.isEmpty())
        openFile(path);
}

void MainWindow::showOpenServerDialog()
{
    QString last = QSettings().value(LastServerKey).toString();
    if (last.isEmpty())
        last = QStringLiteral("postgresql://%1@localhost:5432/sema?model=")
                   .arg(SettingsDialog::userName());
    bool ok = false;
    const QString connection =
        QInputDialog::getText(this, tr("Open from Server"),
                              tr("The model's connection, as "
                                 "postgresql://USER@HOST:PORT/DATABASE?model=NAME.\n"
                                 "The password comes from your ~/.pgpass file; do not type it "
                                 "here."),
                              QLineEdit::Normal, last, &ok)
            .trimmed();
    if (!ok || connection.isEmpty())
        return;
    if (!isServerLocation(connection)) {
        showError(tr("Cannot Open Model"), tr("“%1” is not a server connection.").arg(connection),
                  tr("A connection starts with postgresql://; open a model file with Open…"));
        return;
    }
    if (Result<ServerLocation> where = parseServerLocation(connection); !where) {
        showError(tr("Cannot Open Model"), tr("The connection is not valid."), where.error());
        return;
    }
    if (openFile(connection))
        QSettings().setValue(LastServerKey, connection);
}

void MainWindow::showNewDialog()
{
    // The dialog asks before replacing a file; a model is never written over another, so
    // the old file is moved aside only when the user confirmed it.
    const QString path =
        QFileDialog::getSaveFileName(this, tr("New Model"), tr("model.db"), ModelFilter());
    if (path.isEmpty())
        return;
    if (QFileInfo::exists(path) && !QFile::moveToTrash(path)) {
        showError(
            tr("Cannot Create Model"),
            tr("“%1” exists and could not be moved to the trash.").arg(QFileInfo(path).fileName()),
            {});
        return;
    }
    if (Status s = newFile(path); !s)
        showError(tr("Cannot Create Model"), tr("The new model was not created."), s.error());
}

void MainWindow::showImportDialog()
{
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import Notation"), {}, tr("Notation text (*.txt *.sema.txt);;All files (*)"));
    if (path.isEmpty())
        return;
    if (Status s = importNotation(path); !s)
        showError(tr("Cannot Import"),
                  tr("Nothing from “%1” was added to the model.").arg(QFileInfo(path).fileName()),
                  s.error());
}

void MainWindow::showExportNotationDialog()
{
    if (!m_document)
        return;
    const QString suggested = besideModelOf(m_document->path(), QStringLiteral(".txt"));
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Text Notation"), suggested,
                                                      tr("Notation text (*.txt)"));
    if (path.isEmpty())
        return;
    if (Status s = exportNotation(path); !s)
        showError(tr("Cannot Export"), tr("The notation was not written."), s.error());
    else
        statusBar()->showMessage(tr("Wrote %1.").arg(QFileInfo(path).fileName()), StatusMessageMs);
}

void MainWindow::showExportRobotDialog()
{
    if (!m_document)
        return;
    const QString suggested = besideModelOf(m_document->path(), QStringLiteral("-robot.db"));
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Robot Database"), suggested,
                                                      tr("Robot database (*.db)"));
    if (path.isEmpty())
        return;
    if (canonical(path) == canonical(m_document->path())) {
        showError(tr("Cannot Export"),
                  tr("The robot database must be another file than the model."), {});
        return;
    }
    if (!confirmExportDespiteErrors())
        return;
    if (Status s = exportRobot(path, true); !s)
        showError(tr("Cannot Export"), tr("The robot database was not written."), s.error());
}

bool MainWindow::confirmExportDespiteErrors()
{
    Result<QStringList> blockers = exportBlockers();
    if (!blockers) {
        showError(tr("Cannot Export"), tr("The model could not be checked."), blockers.error());
        return false;
    }
    if (blockers->isEmpty())
        return true;
    constexpr int Shown = 5;
    QStringList first = blockers->mid(0, Shown);
    if (blockers->size() > Shown)
        first.append(tr("… and %n more.", nullptr, int(blockers->size() - Shown)));
    QMessageBox box(
        QMessageBox::Warning, tr("Export Robot Database"),
        tr("The model has %n error(s) the robot would act on.", nullptr, int(blockers->size())),
        QMessageBox::Cancel, this);
    box.setInformativeText(tr("Fix them first, or export anyway."));
    box.setDetailedText(first.join(QLatin1Char('\n')));
    QPushButton *show = box.addButton(tr("Show Problems"), QMessageBox::ActionRole);
    QPushButton *force = box.addButton(tr("Export Anyway"), QMessageBox::DestructiveRole);
    box.setDefaultButton(QMessageBox::Cancel);
    box.exec();
    if (box.clickedButton() == show) {
        m_problems->errorsButton()->setChecked(true);
        if (auto *dock = qobject_cast<QDockWidget *>(m_problems->parentWidget())) {
            dock->show();
            dock->raise();
        }
        m_problems->view()->setFocus();
    }
    return box.clickedButton() == force;
}

void MainWindow::showSaveAsSemaDialog()
{
    if (!m_document)
        return;
    const QString suggested = besideModelOf(m_document->path(), QStringLiteral("-sema.db"));
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save as Sema Model"), suggested, ModelFilter(),
                                     nullptr, QFileDialog::DontConfirmOverwrite);
    if (path.isEmpty())
        return;
    if (Status s = saveAsSemaModel(path); !s)
        showError(tr("Cannot Save"), tr("No Sema model was written."), s.error());
}

// ---------------------------------------------------------------- drag and drop

QString MainWindow::droppedModelFile(const QMimeData *mime)
{
    if (!mime || !mime->hasUrls())
        return {};
    const QList<QUrl> urls = mime->urls();
    if (urls.size() != 1 || !urls.first().isLocalFile())
        return {};
    const QString path = urls.first().toLocalFile();
    return isModelFileName(path) ? path : QString();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (!droppedModelFile(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QString path = droppedModelFile(event->mimeData());
    if (path.isEmpty())
        return;
    event->acceptProposedAction();
    // Open after the drop finishes: a message box inside the drop would block the source.
    QMetaObject::invokeMethod(
        this, [this, path] { openFile(path); }, Qt::QueuedConnection);
}

} // namespace sema::ui
