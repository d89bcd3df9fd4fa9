// Who may do what on a server model: the password a connection may need, the
// privileges of the connecting role, and the team's roles that sema-cli
// server-init makes (docs/server.md, "Roles").

#include "database.h"
#include "schema.h"

#include <QHash>
#include <QSet>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>

#include <mutex>

namespace sema {

namespace {

// Set by the GUI thread or sema-cli's main, read by any connecting thread.
std::mutex passwordMutex;
Database::PasswordPrompt passwordPrompt;
// The passwords given this session, by server and user: the editor's worker
// threads and its later connections reconnect without asking again.
QHash<QString, QString> givenPasswords;

QString passwordKey(const ServerLocation &s)
{
    return s.host + QLatin1Char('\n') + QString::number(s.port) + QLatin1Char('\n') + s.user;
}

} // namespace

void Database::setPasswordPrompt(PasswordPrompt prompt)
{
    const std::lock_guard lock(passwordMutex);
    passwordPrompt = std::move(prompt);
}

Status Database::openServerConnection(QSqlDatabase &db)
{
    const QString key = passwordKey(*m_server);
    std::optional<QString> password;
    {
        const std::lock_guard lock(passwordMutex);
        if (const auto it = givenPasswords.constFind(key); it != givenPasswords.constEnd())
            password = *it;
    }
    for (int attempt = 0;; ++attempt) {
        if (password)
            db.setPassword(*password);
        if (db.open())
            break;
        // libpq's words, which never hold the password. No code comes with them:
        // the refusal is the server's, in the server's language (lc_messages),
        // English or the one of this project's users; libpq's own is never translated.
        const QString text = db.lastError().databaseText().trimmed();
        const bool none = text.contains(QLatin1String("no password supplied"));
        const bool refused =
            text.contains(QLatin1String("password authentication failed")) ||
            text.contains(QStringLiteral("не прошёл проверку подлинности (по паролю)"));
        if (refused && password) {
            const std::lock_guard lock(passwordMutex);
            givenPasswords.remove(key);
        }
        PasswordPrompt prompt;
        {
            const std::lock_guard lock(passwordMutex);
            prompt = passwordPrompt;
        }
        if ((none || refused) && prompt && attempt < 3)
            password = prompt(m_path, refused);
        else
            password.reset();
        if (!password) {
            if (none)
                return Error{QStringLiteral("%1: cannot connect: the server asks for a password, "
                                            "and none was given; put it in ~/.pgpass (or the "
                                            "file PGPASSFILE names), mode 0600, as the line "
                                            "HOST:PORT:DATABASE:USER:PASSWORD")
                                 .arg(m_path)};
            return Error{QStringLiteral("%1: cannot connect: %2").arg(m_path, text)};
        }
    }
    if (password) {
        const std::lock_guard lock(passwordMutex);
        givenPasswords.insert(key, *password);
    }
    return {};
}

Status Database::readServerPrivileges()
{
    QSqlQuery q(sql());
    // Every table of the schema, whatever later versions of Sema add to it.
    q.prepare(QStringLiteral(
        "SELECT current_user, has_schema_privilege(n.oid, 'USAGE'), "
        "string_agg(c.relname, ', ' ORDER BY c.relname) FILTER (WHERE NOT "
        "has_table_privilege(c.oid, 'SELECT')), "
        "coalesce(bool_and(has_table_privilege(c.oid, 'INSERT') AND has_table_privilege(c.oid, "
        "'UPDATE') AND has_table_privilege(c.oid, 'DELETE')), true) "
        "FROM pg_namespace n LEFT JOIN pg_class c ON c.relnamespace = n.oid AND c.relkind IN "
        "('r', 'p') WHERE n.nspname = ? GROUP BY n.oid"));
    q.addBindValue(m_server->model);
    if (!q.exec() || !q.next())
        return sqlError(m_path, q.lastError());
    m_serverRole = q.value(0).toString();
    if (!q.value(1).toBool())
        return Error{QStringLiteral("%1: you (%2) may not read this model: your role has no "
                                    "privilege on it (ask the server's administrator for %3)")
                         .arg(m_path, m_serverRole, QLatin1String(ReaderRole))};
    // Tables made by another role than the one whose default privileges grant them.
    if (const QString unreadable = q.value(2).toString(); !unreadable.isEmpty())
        return Error{QStringLiteral("%1: you (%2) may not read the model's tables %3 (the "
                                    "server's administrator grants them by running sema-cli "
                                    "server-init again)")
                         .arg(m_path, m_serverRole, unreadable)};
    m_mayWrite = q.value(3).toBool();
    if (!m_mayWrite && m_mode == Mode::ReadWrite) {
        m_mode = Mode::ReadOnly;
        return exec(QStringLiteral("SET default_transaction_read_only TO on"));
    }
    return {};
}

Status Database::requireCreatePrivilege()
{
    QSqlQuery q(sql());
    if (!q.exec(QStringLiteral("SELECT current_user, current_database(), "
                               "has_database_privilege(current_database(), 'CREATE')")) ||
        !q.next())
        return sqlError(m_path, q.lastError());
    if (q.value(2).toBool())
        return {};
    return Error{
        QStringLiteral("%1: you (%2) may not make models in the database %3: your role "
                       "has no CREATE privilege on it (new models are pushed by the "
                       "user who ran sema-cli server-init; %4 edits existing ones)")
            .arg(m_path, q.value(0).toString(), q.value(1).toString(), QLatin1String(EditorRole))};
}

Result<QStringList> Database::initServerRoles(const QString &connection,
                                              const QStringList &readers,
                                              const QStringList &editors)
{
    Result<ServerLocation> where = parseServerLocation(connection, ModelName::Optional);
    if (!where)
        return Error{where.error()};
    ServerLocation server = *where;
    server.model.clear(); // the whole database, every model in it
    Result<std::unique_ptr<Database>> connected = connectToServer(server, Mode::ReadWrite);
    if (!connected)
        return Error{connected.error()};
    Database &d = **connected;
    const QString &at = d.m_path;
    const QString reader = QLatin1String(ReaderRole), editor = QLatin1String(EditorRole);
    QSqlQuery q(d.sql());
    if (!q.exec(QStringLiteral("SELECT current_user, current_database(), r.rolsuper OR "
                               "r.rolcreaterole, pg_has_role(d.datdba, 'USAGE') FROM pg_roles r, "
                               "pg_database d WHERE r.rolname = current_user AND d.datname = "
                               "current_database()")) ||
        !q.next())
        return sqlError(at, q.lastError());
    const QString me = q.value(0).toString(), database = q.value(1).toString();
    const bool mayMakeRoles = q.value(2).toBool(), ownsDatabase = q.value(3).toBool();

    QSet<QString> roles;
    if (!q.exec(QStringLiteral("SELECT rolname FROM pg_roles")))
        return sqlError(at, q.lastError());
    while (q.next())
        roles << q.value(0).toString();
    for (const QString &user : readers + editors)
        if (!roles.contains(user))
            return Error{QStringLiteral("%1: there is no role “%2” on the server (make the login "
                                        "first: CREATE ROLE %3 LOGIN); nothing was changed")
                             .arg(at, user, schema::quoted(user))};
    if ((!roles.contains(reader) || !roles.contains(editor)) && !mayMakeRoles)
        return Error{QStringLiteral("%1: you (%2) may not make roles on this server: server-init "
                                    "needs a superuser or a role with CREATEROLE that owns the "
                                    "models; nothing was changed")
                         .arg(at, me)};

    QStringList done;
    auto run = [&](const QString &statement, const QString &line = {}) -> Status {
        if (Status s = d.exec(statement); !s)
            return s;
        if (!line.isEmpty())
            done << line;
        return {};
    };
    if (Status s = d.exec(QStringLiteral("BEGIN")); !s)
        return Error{s.error()};
    d.m_inTransaction = true;
    // Role names are ours, plain lower-case identifiers: they need no quoting.
    Status s;
    for (const QString &role : {reader, editor}) {
        if (roles.contains(role))
            done << QStringLiteral("role %1 exists").arg(role);
        else if (s = run(QStringLiteral("CREATE ROLE %1 NOLOGIN").arg(role),
                         QStringLiteral("created role %1 (NOLOGIN)").arg(role));
                 !s)
            return Error{s.error()};
    }
    if (s = run(QStringLiteral("GRANT %1 TO %2").arg(reader, editor),
                QStringLiteral("%1 is a member of %2").arg(editor, reader));
        !s)
        return Error{s.error()};
    if (ownsDatabase) {
        if (s = run(QStringLiteral("GRANT CONNECT ON DATABASE %1 TO %2")
                        .arg(schema::quoted(database), reader),
                    QStringLiteral("granted CONNECT on database %1 to %2").arg(database, reader));
            !s)
            return Error{s.error()};
    } else {
        done << QStringLiteral("database %1: CONNECT not granted (only its owner may); the "
                               "default CONNECT of PUBLIC applies")
                    .arg(database);
    }

    // A Sema model is a schema whose sema_meta holds Sema's application id, as
    // replaceOnServer recognises one. Only its owner (or a superuser) grants on it.
    struct Candidate
    {
        QString schema, owner;
        bool owned;
    };
    QList<Candidate> candidates;
    if (!q.exec(QStringLiteral("SELECT n.nspname, pg_get_userbyid(n.nspowner), "
                               "pg_has_role(n.nspowner, 'USAGE') FROM pg_namespace n JOIN "
                               "pg_class c ON c.relnamespace = n.oid AND c.relname = 'sema_meta' "
                               "AND c.relkind = 'r' WHERE (SELECT COUNT(*) FROM pg_attribute a "
                               "WHERE a.attrelid = c.oid AND a.attname IN ('key', 'value') AND "
                               "NOT a.attisdropped) = 2 ORDER BY 1")))
        return sqlError(at, q.lastError());
    while (q.next())
        candidates << Candidate{q.value(0).toString(), q.value(1).toString(), q.value(2).toBool()};
    for (const Candidate &c : std::as_const(candidates)) {
        if (!c.owned) {
            done << QStringLiteral("schema %1: skipped: owned by %2 (run server-init as %2, or as "
                                   "a superuser)")
                        .arg(c.schema, c.owner);
            continue;
        }
        const QString schema = schema::quoted(c.schema);
        if (!q.exec(QStringLiteral("SELECT value FROM %1.sema_meta WHERE key = 'application_id'")
                        .arg(schema)))
            return sqlError(at, q.lastError());
        if (!q.next() || q.value(0).toInt() != schema::ApplicationId)
            continue; // not Sema's
        for (const QString &grant :
             {QStringLiteral("GRANT USAGE ON SCHEMA %1 TO %2").arg(schema, reader),
              QStringLiteral("GRANT SELECT ON ALL TABLES IN SCHEMA %1 TO %2").arg(schema, reader),
              QStringLiteral("GRANT SELECT, INSERT, UPDATE, DELETE ON ALL TABLES IN SCHEMA %1 TO "
                             "%2")
                  .arg(schema, editor),
              QStringLiteral("GRANT USAGE, SELECT ON ALL SEQUENCES IN SCHEMA %1 TO %2")
                  .arg(schema, editor)})
            if (s = run(grant); !s)
                return Error{s.error()};
        done
            << QStringLiteral("model %1: %2 may read it, %3 edit it").arg(c.schema, reader, editor);
    }
    // Not per schema: a push makes a new schema, and an upgrade new tables.
    for (const QString &grant :
         {QStringLiteral("GRANT USAGE ON SCHEMAS TO %1").arg(reader),
          QStringLiteral("GRANT SELECT ON TABLES TO %1").arg(reader),
          QStringLiteral("GRANT SELECT, INSERT, UPDATE, DELETE ON TABLES TO %1").arg(editor),
          QStringLiteral("GRANT USAGE, SELECT ON SEQUENCES TO %1").arg(editor)})
        if (s = run(QStringLiteral("ALTER DEFAULT PRIVILEGES ") + grant); !s)
            return Error{s.error()};
    done << QStringLiteral("models that %1 makes from now on: the same grants (default "
                           "privileges)")
                .arg(me);
    for (const auto &[users, role] : {std::pair{readers, reader}, std::pair{editors, editor}})
        for (const QString &user : users)
            if (s = run(QStringLiteral("GRANT %1 TO %2").arg(role, schema::quoted(user)),
                        QStringLiteral("%1 is a member of %2").arg(user, role));
                !s)
                return Error{s.error()};
    if (s = d.exec(QStringLiteral("COMMIT")); !s)
        return Error{s.error()};
    d.m_inTransaction = false;
    return done;
}

} // namespace sema
