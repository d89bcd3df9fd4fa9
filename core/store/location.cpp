#include "location.h"

#include <QFileInfo>
#include <QUrl>
#include <QUrlQuery>

namespace sema {

namespace {

// libpq's connection keywords a connection may carry beyond host, port, user,
// database and model. Their values are passed on as they are, so they may not
// hold the characters QPSQL and libpq use to separate options.
const QStringList PassedOptions{
    QStringLiteral("sslmode"),         QStringLiteral("sslrootcert"),
    QStringLiteral("sslcert"),         QStringLiteral("sslkey"),
    QStringLiteral("connect_timeout"), QStringLiteral("application_name"),
    QStringLiteral("passfile"),        QStringLiteral("target_session_attrs"),
};

} // namespace

bool isServerLocation(const QString &location)
{
    return location.startsWith(QLatin1String("postgresql://"), Qt::CaseInsensitive) ||
           location.startsWith(QLatin1String("postgres://"), Qt::CaseInsensitive);
}

Result<ServerLocation> parseServerLocation(const QString &location, ModelName model)
{
    const QUrl url(location, QUrl::StrictMode);
    auto bad = [&](const QString &what) -> Result<ServerLocation> {
        // The text as typed may hold a password: show only what cannot.
        const QString shown = url.isValid() ? url.toString(QUrl::RemovePassword | QUrl::RemoveQuery)
                                            : QStringLiteral("the connection");
        return Error{QStringLiteral("%1: %2 (expected postgresql://user@host:port/"
                                    "database?model=NAME)")
                         .arg(shown, what)};
    };
    // Not QUrl's errorString(): it quotes the whole text, password and all.
    if (!url.isValid())
        return bad(QStringLiteral("not a valid connection"));
    if (!url.password().isEmpty())
        return bad(QStringLiteral("holds a password, which would be shown and saved with it; "
                                  "put the password in ~/.pgpass (or the file PGPASSFILE names) "
                                  "and leave it out"));
    ServerLocation s;
    s.user = url.userName(QUrl::FullyDecoded);
    s.host = url.host(QUrl::FullyDecoded);
    s.port = url.port(-1);
    s.database = url.path(QUrl::FullyDecoded).mid(1);
    if (s.database.contains(QLatin1Char('/')))
        return bad(QStringLiteral("the database name “%1” holds a “/”").arg(s.database));
    const QUrlQuery query(url);
    QStringList options;
    for (const auto &[key, value] : query.queryItems(QUrl::FullyDecoded)) {
        if (key == QLatin1String("model")) {
            s.model = value;
        } else if (key == QLatin1String("host")) {
            s.host = value;
        } else if (key == QLatin1String("port")) {
            bool ok = false;
            s.port = value.toInt(&ok);
            if (!ok || s.port <= 0 || s.port > 65535)
                return bad(QStringLiteral("port “%1” is not a port number").arg(value));
        } else if (key == QLatin1String("user")) {
            s.user = value;
        } else if (key == QLatin1String("dbname")) {
            s.database = value;
        } else if (key == QLatin1String("password")) {
            return bad(QStringLiteral("holds a password, which would be shown and saved with "
                                      "it; put the password in ~/.pgpass (or the file PGPASSFILE "
                                      "names) and leave it out"));
        } else if (PassedOptions.contains(key)) {
            if (value.isEmpty() || value.contains(QLatin1Char(';')) ||
                value.contains(QLatin1Char(' ')) || value.contains(QLatin1Char('\'')) ||
                value.contains(QLatin1Char('\\')))
                return bad(QStringLiteral("the value of %1 is empty or holds a space, “;”, "
                                          "“'” or “\\”")
                               .arg(key));
            options << key + QLatin1Char('=') + value;
        } else {
            return bad(QStringLiteral("unknown parameter “%1” (known: model, host, port, user, "
                                      "dbname, %2)")
                           .arg(key, PassedOptions.join(QStringLiteral(", "))));
        }
    }
    if (s.model.isEmpty() && model == ModelName::Required)
        return bad(QStringLiteral("names no model: add ?model=NAME, the model's schema on the "
                                  "server"));
    if (s.model.toUtf8().size() > 63)
        return bad(QStringLiteral("the model name “%1” is longer than PostgreSQL's 63 bytes")
                       .arg(s.model));
    if (s.model.contains(QChar(0)))
        return bad(QStringLiteral("the model name holds a NUL character"));
    if (s.model.startsWith(QLatin1String("pg_"), Qt::CaseInsensitive) ||
        s.model == QLatin1String("information_schema"))
        return bad(QStringLiteral("“%1” is a name PostgreSQL keeps for itself").arg(s.model));
    s.options = options.join(QLatin1Char(';'));
    return s;
}

QString locationName(const QString &location)
{
    if (!isServerLocation(location))
        return QFileInfo(location).fileName();
    Result<ServerLocation> where = parseServerLocation(location);
    if (!where)
        return QStringLiteral("a server model"); // the text may hold a password
    return QStringLiteral("%1 on %2").arg(where->model, where->hostName());
}

QString ServerLocation::hostName() const
{
    return host.isEmpty() || host.startsWith(QLatin1Char('/')) ? QStringLiteral("localhost") : host;
}

namespace {

// Percent-encodes what would end or split a part of the connection, and
// nothing else: Cyrillic model names stay readable in titles and messages.
QString encoded(const QString &part, const QString &special)
{
    QString out;
    for (const QChar c : part) {
        if (c.unicode() < 0x20 || c == QLatin1Char('%') || c == QLatin1Char(' ') ||
            special.contains(c))
            out += QString::fromLatin1(QUrl::toPercentEncoding(QString(c)));
        else
            out += c;
    }
    return out;
}

} // namespace

QString ServerLocation::display() const
{
    // Written out by hand: QUrl drops the "//" of an empty authority
    // (postgresql:///db, libpq's default host), and the result must read back
    // as the same connection (it is the model's path for every later open).
    const QString authoritySpecial = QStringLiteral("/?#@:[]&=+\\\"");
    const QString valueSpecial = QStringLiteral("?#&=+\\\"");
    const bool socket = host.startsWith(QLatin1Char('/'));
    QString out = QStringLiteral("postgresql://");
    if (!user.isEmpty())
        out += encoded(user, authoritySpecial) + QLatin1Char('@');
    if (!socket && !host.isEmpty())
        out += host.contains(QLatin1Char(':')) ? QLatin1Char('[') + host + QLatin1Char(']')
                                               : encoded(host, authoritySpecial);
    if (port > 0 && !socket && !host.isEmpty())
        out += QLatin1Char(':') + QString::number(port);
    out += QLatin1Char('/') + encoded(database, authoritySpecial);
    QStringList query;
    if (socket)
        query << QStringLiteral("host=") + encoded(host, valueSpecial);
    if (port > 0 && (socket || host.isEmpty()))
        query << QStringLiteral("port=%1").arg(port);
    if (!model.isEmpty())
        query << QStringLiteral("model=") + encoded(model, valueSpecial);
    for (const QString &o : options.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        const qsizetype eq = o.indexOf(QLatin1Char('='));
        query << o.left(eq) + QLatin1Char('=') + encoded(o.mid(eq + 1), valueSpecial);
    }
    return query.isEmpty() ? out : out + QLatin1Char('?') + query.join(QLatin1Char('&'));
}

} // namespace sema
