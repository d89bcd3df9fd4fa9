#pragma once

#include "util/result.h"

#include <QString>

namespace sema {

// A model on a PostgreSQL server: one schema of one database, named by a
// connection such as postgresql://user@host:port/database?model=apartment.
// A Unix-socket directory is given as ?host=/path. A password is never part of
// it: a connection is shown in titles, messages and recent files, so the
// password comes from libpq's password file (~/.pgpass, PGPASSFILE) or a prompt.
struct ServerLocation
{
    QString user;     // empty: libpq's default (PGUSER, the login name)
    QString host;     // a name, an address or a socket directory; empty: libpq's default
    int port = -1;    // -1: libpq's default
    QString database; // empty: libpq's default (the user's name)
    QString model;    // the schema holding the model's tables
    // libpq keywords passed on as they are (sslmode, connect_timeout, ...), in
    // QPSQL's form "key=value;key=value".
    QString options;

    // The connection as a user writes it, in one canonical spelling.
    QString display() const;
    // The server as titles name it: the host, or localhost for a socket.
    QString hostName() const;
};

// Whether a model location names a server (postgresql:// or postgres://)
// rather than a file.
bool isServerLocation(const QString &location);

// Whether a connection must name a model: every model location does; a command
// on the whole database (sema-cli server-init) takes one without.
enum class ModelName { Required, Optional };

// Reads a connection; the error says what is wrong with it and what was expected.
Result<ServerLocation> parseServerLocation(const QString &location,
                                           ModelName model = ModelName::Required);

// A model's short name for titles and menus: the file's name, or the model's
// name and its server ("квартира on db.example.org").
QString locationName(const QString &location);

} // namespace sema
