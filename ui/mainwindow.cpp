#include "mainwindow.h"

#include "detailsview.h"
#include "document.h"
#include "icons.h"
#include "navigator.h"
#include "summaryview.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QUrl>

namespace sema::ui {

namespace {

const QString GeometryKey = QStringLiteral("mainWindow/geometry");
const QString StateKey = QStringLiteral("mainWindow/state");
const QString RecentFilesKey = QStringLiteral("recentFiles");
const QString LastFileKey = QStringLiteral("lastFile");
const QString EnglishNotationKey = QStringLiteral("notation/english");

constexpr int StatusMessageMs = 6000;
constexpr int StateVersion = 1;

QString canonical(const QString &path)
{
    const QFileInfo info(path);
    const QString c = info.canonicalFilePath();
    return c.isEmpty() ? info.absoluteFilePath() : c;
}

} // namespace

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_navigator(new Navigator(this))
    , m_navigatorDock(new QDockWidget(tr("Navigator"), this))
    , m_central(new QStackedWidget(this))
    , m_summary(new SummaryView(m_central))
    , m_details(new DetailsView(m_central))
    , m_readOnlyLabel(new QLabel(this))
{
    setObjectName(QStringLiteral("mainWindow"));
    setWindowIcon(Icons::app());
    setAcceptDrops(true);

    m_central->addWidget(m_summary);
    m_central->addWidget(m_details);
    setCentralWidget(m_central);

    m_navigatorDock->setObjectName(QStringLiteral("navigatorDock"));
    m_navigatorDock->setWidget(m_navigator);
    m_navigatorDock->setAllowedAreas(Qt::LeftDockWidgetArea | Qt::RightDockWidgetArea);
    addDockWidget(Qt::LeftDockWidgetArea, m_navigatorDock);

    m_readOnlyLabel->setText(tr("Read-only"));
    m_readOnlyLabel->setToolTip(tr("This version of Sema shows a model without changing it; "
                                   "editing comes in a later version."));
    m_readOnlyLabel->setContentsMargins(6, 0, 6, 0);
    m_readOnlyLabel->hide();
    statusBar()->addPermanentWidget(m_readOnlyLabel);

    createActions();
    createMenus();

    connect(m_navigator, &Navigator::elementSelected, this, &MainWindow::showElement);
    connect(m_summary, &SummaryView::openRequested, this, &MainWindow::showOpenDialog);

    readSettings();
    updateTitle();
    statusBar()->showMessage(tr("Open a model with File ▸ Open… or drop a .db file here."));
}

MainWindow::~MainWindow()
{
    // The views refer to the document: detach them before it goes.
    m_navigator->setDocument(nullptr);
    m_details->setDocument(nullptr);
    m_summary->setDocument(nullptr);
}

void MainWindow::createActions()
{
    m_openAction =
        new QAction(style()->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), this);
    m_openAction->setShortcut(QKeySequence::Open);
    m_openAction->setStatusTip(tr("Open a model file"));
    connect(m_openAction, &QAction::triggered, this, &MainWindow::showOpenDialog);

    m_closeAction = new QAction(tr("&Close Model"), this);
    m_closeAction->setShortcut(QKeySequence::Close);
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

    m_quitAction = new QAction(tr("&Quit"), this);
    m_quitAction->setShortcut(QKeySequence::Quit);
    m_quitAction->setMenuRole(QAction::QuitRole);
    m_quitAction->setStatusTip(tr("Quit Sema"));
    connect(m_quitAction, &QAction::triggered, this, &QWidget::close);

    m_clearRecentAction = new QAction(tr("&Clear Recent Files"), this);
    connect(m_clearRecentAction, &QAction::triggered, this, [this] {
        QSettings().remove(RecentFilesKey);
        updateRecentFilesMenu();
    });

    m_englishNotationAction = new QAction(tr("&English Notation Keywords"), this);
    m_englishNotationAction->setObjectName(QStringLiteral("englishNotationAction"));
    m_englishNotationAction->setCheckable(true);
    m_englishNotationAction->setStatusTip(
        tr("Print the notation with English keywords (Action:, Precondition:) instead of the "
           "paper's Russian ones"));
    connect(m_englishNotationAction, &QAction::toggled, this, &MainWindow::setEnglishNotation);

    m_aboutAction = new QAction(tr("&About Sema"), this);
    m_aboutAction->setMenuRole(QAction::AboutRole);
    connect(m_aboutAction, &QAction::triggered, this, &MainWindow::showAbout);
    m_aboutQtAction = new QAction(tr("About &Qt"), this);
    m_aboutQtAction->setMenuRole(QAction::AboutQtRole);
    connect(m_aboutQtAction, &QAction::triggered, qApp, &QApplication::aboutQt);
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(m_openAction);
    m_recentMenu = file->addMenu(tr("Recent &Files"));
    file->addAction(m_reloadAction);
    file->addAction(m_closeAction);
    file->addSeparator();
    file->addAction(m_quitAction);

    QMenu *view = menuBar()->addMenu(tr("&View"));
    QAction *toggleNavigator = m_navigatorDock->toggleViewAction();
    toggleNavigator->setText(tr("&Navigator"));
    view->addAction(toggleNavigator);
    view->addSeparator();
    view->addAction(m_englishNotationAction);

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(m_aboutAction);
    help->addAction(m_aboutQtAction);

    QToolBar *tools = addToolBar(tr("Main Toolbar"));
    tools->setObjectName(QStringLiteral("mainToolBar"));
    tools->setMovable(false);
    tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    tools->addAction(m_openAction);
    tools->addAction(m_reloadAction);
    view->insertAction(toggleNavigator, tools->toggleViewAction());

    updateRecentFilesMenu();
}

// ---------------------------------------------------------------- settings

void MainWindow::readSettings()
{
    QSettings settings;
    if (!restoreGeometry(settings.value(GeometryKey).toByteArray()))
        resize(1280, 800);
    if (!restoreState(settings.value(StateKey).toByteArray(), StateVersion))
        resizeDocks({m_navigatorDock}, {340}, Qt::Horizontal);
    m_englishNotationAction->setChecked(settings.value(EnglishNotationKey, false).toBool());
}

void MainWindow::writeSettings() const
{
    QSettings settings;
    settings.setValue(GeometryKey, saveGeometry());
    settings.setValue(StateKey, saveState(StateVersion));
    settings.setValue(EnglishNotationKey, m_englishNotationAction->isChecked());
    if (m_document)
        settings.setValue(LastFileKey, m_document->path());
    else
        settings.remove(LastFileKey);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    writeSettings();
    event->accept();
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
        QAction *a = m_recentMenu->addAction(
            QStringLiteral("&%1  %2").arg(i + 1).arg(QFileInfo(path).fileName()));
        a->setStatusTip(QDir::toNativeSeparators(path));
        a->setToolTip(QDir::toNativeSeparators(path));
        a->setEnabled(QFileInfo::exists(path));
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

// ---------------------------------------------------------------- files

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
    m_navigator->setDocument(nullptr);
    m_details->setDocument(nullptr);
    m_summary->setDocument(nullptr);
    m_document = std::move(doc.value());
    m_document->setNotationLanguage(m_englishNotationAction->isChecked()
                                        ? notation::Language::English
                                        : notation::Language::Russian);
    m_summary->setDocument(m_document.get());
    m_details->setDocument(m_document.get());
    m_navigator->setDocument(m_document.get());
    m_central->setCurrentWidget(m_summary);
    addRecentFile(path);
    QSettings().setValue(LastFileKey, m_document->path());
    updateTitle();
    statusBar()->showMessage(tr("Opened %1 read-only.").arg(m_document->fileName()),
                             StatusMessageMs);
    return {};
}

bool MainWindow::openFile(const QString &path)
{
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const Status s = loadFile(path);
    QApplication::restoreOverrideCursor();
    if (s)
        return true;
    QMessageBox box(QMessageBox::Warning, tr("Cannot Open Model"),
                    tr("“%1” could not be opened as a model.").arg(QFileInfo(path).fileName()),
                    QMessageBox::Ok, this);
    box.setInformativeText(s.error());
    box.exec();
    updateRecentFilesMenu();
    return false;
}

bool MainWindow::openLastFile()
{
    const QString last = QSettings().value(LastFileKey).toString();
    if (last.isEmpty() || !QFileInfo::exists(last))
        return false;
    return openFile(last);
}

void MainWindow::closeFile()
{
    m_navigator->setDocument(nullptr);
    m_details->setDocument(nullptr);
    m_summary->setDocument(nullptr);
    m_document.reset();
    m_central->setCurrentWidget(m_summary);
    QSettings().remove(LastFileKey);
    updateTitle();
}

void MainWindow::showOpenDialog()
{
    QString dir = m_document ? QFileInfo(m_document->path()).absolutePath() : QString();
    if (dir.isEmpty() && !recentFiles().isEmpty())
        dir = QFileInfo(recentFiles().first()).absolutePath();
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open Model"), dir,
        tr("Sema models (*.db *.sqlite *.sqlite3 *.sema);;All files (*)"));
    if (!path.isEmpty())
        openFile(path);
}

void MainWindow::updateTitle()
{
    const bool open = m_document != nullptr;
    m_closeAction->setEnabled(open);
    m_reloadAction->setEnabled(open);
    m_readOnlyLabel->setVisible(open && m_document->isReadOnly());
    if (!open) {
        setWindowFilePath({});
        setWindowTitle(QStringLiteral("Sema"));
        return;
    }
    setWindowFilePath(m_document->path());
    setWindowTitle(tr("%1[*] — Sema").arg(m_document->fileName()));
    setWindowModified(false);
}

// ---------------------------------------------------------------- views

void MainWindow::showElement(const ElementRef &element)
{
    // Switching the central page moves the keyboard focus, and a list that gets the
    // focus selects its first row: that selection arrives here while the switch is
    // still under way. It is kept and shown once the switch is done.
    m_pendingElement = element;
    if (m_showingElement)
        return;
    m_showingElement = true;
    ElementRef shown;
    do {
        shown = m_pendingElement;
        if (!m_document || shown.isNull()) {
            m_central->setCurrentWidget(m_summary);
        } else {
            m_details->showElement(shown);
            m_central->setCurrentWidget(m_details);
        }
    } while (!(shown == m_pendingElement));
    m_showingElement = false;
}

void MainWindow::setEnglishNotation(bool english)
{
    if (!m_document)
        return;
    m_document->setNotationLanguage(english ? notation::Language::English
                                            : notation::Language::Russian);
    m_details->refresh();
}

void MainWindow::showAbout()
{
    QMessageBox box(this);
    box.setWindowTitle(tr("About Sema"));
    box.setIconPixmap(Icons::app().pixmap(64, 64));
    box.setText(tr("<h3>Sema %1</h3>"
                   "<p>An editor for the semantic model of the RB-2 service robot: its terms, "
                   "predicates, facts, rules and plans.</p>")
                    .arg(QCoreApplication::applicationVersion()));
    box.setInformativeText(tr("<p>The model, its database and its notation follow Davydov and "
                              "Platonov, Keldysh Institute of Applied Mathematics, preprint "
                              "2017-7.</p><p>Built with Qt %1.</p>")
                               .arg(QLatin1String(qVersion())));
    box.exec();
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
