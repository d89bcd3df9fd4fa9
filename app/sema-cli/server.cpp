// sema-cli and a team server: server-init, and the password asked on the terminal.
#include "cli.h"

#include <csignal>
#include <cstdio>
#include <iterator>
#include <string>
#include <termios.h>
#include <unistd.h>

using namespace sema;

namespace {

termios savedTerminal{};

// Ctrl+C at the prompt must not leave the terminal without echo.
extern "C" void restoreTerminalAndStop(int signal)
{
    tcsetattr(STDIN_FILENO, TCSANOW, &savedTerminal); // async-signal-safe
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

} // namespace

namespace sema::cli {

std::optional<QString> askPassword(const QString &connection, bool again)
{
    // Not from a pipe or a script: there the password belongs in ~/.pgpass.
    if (!isatty(STDIN_FILENO))
        return std::nullopt;
    if (tcgetattr(STDIN_FILENO, &savedTerminal) != 0)
        return std::nullopt;
    termios silent = savedTerminal;
    silent.c_lflag &= ~tcflag_t(ECHO);
    err() << (again ? "sema-cli: the password was refused; password for " : "Password for ")
          << connection << ": ";
    err().flush();
    constexpr int stops[] = {SIGINT, SIGTERM, SIGQUIT, SIGHUP};
    struct sigaction restore = {}, before[std::size(stops)] = {};
    restore.sa_handler = restoreTerminalAndStop;
    sigemptyset(&restore.sa_mask);
    for (size_t i = 0; i < std::size(stops); ++i)
        if (sigaction(stops[i], &restore, &before[i]) == 0 && before[i].sa_handler == SIG_IGN)
            sigaction(stops[i], &before[i], nullptr); // an ignored signal stays ignored
    tcsetattr(STDIN_FILENO, TCSANOW, &silent);
    std::string line;
    bool read = false;
    for (int c; (c = std::getchar()) != EOF;) {
        read = true;
        if (c == '\n')
            break;
        line += char(c);
    }
    tcsetattr(STDIN_FILENO, TCSANOW, &savedTerminal);
    for (size_t i = 0; i < std::size(stops); ++i)
        sigaction(stops[i], &before[i], nullptr);
    err() << Qt::endl;
    if (!read)
        return std::nullopt;
    return QString::fromStdString(line);
}

int cmdServerInit(const QStringList &args, const QCommandLineParser &p)
{
    if (args.size() != 1 || !isServerLocation(args[0]))
        return fail(Usage, QStringLiteral("server-init takes one argument: CONNECTION "
                                          "(postgresql://USER@HOST:PORT/DATABASE)"));
    Result<QStringList> done = Database::initServerRoles(
        args[0], p.values(QStringLiteral("reader")), p.values(QStringLiteral("editor")));
    if (!done)
        return fail(Usage, done.error());
    for (const QString &line : done.value())
        out() << line << '\n';
    out().flush();
    return Ok;
}

} // namespace sema::cli
