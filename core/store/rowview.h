#pragma once

#include <QString>
#include <QVariantList>

namespace sema {

// One row of a table, however it was read: a native scan of the file or a row
// of a change journal. Columns by index, in the layout of schema::Table::columns
// (audit columns last), so one decoder serves both.
class RowView
{
public:
    virtual ~RowView() = default;
    virtual bool isNull(int column) const = 0;
    virtual qint64 integer(int column) const = 0; // 0 for NULL or a non-number
    virtual QString text(int column) const = 0;   // empty for NULL
};

// A journal row (RowChange::before / after).
class VariantRow final : public RowView
{
public:
    explicit VariantRow(const QVariantList &values)
        : m_values(values)
    {}
    bool isNull(int column) const override
    {
        return column >= m_values.size() || m_values[column].isNull();
    }
    // As the file would hold it: a number, or text that reads as an integer
    // (SQLite's INTEGER affinity); other text names nothing, like NULL.
    qint64 integer(int column) const override
    {
        if (column >= m_values.size())
            return 0;
        const QVariant &v = m_values[column];
        bool ok = false;
        const qint64 n = v.toLongLong(&ok);
        return ok ? n : 0;
    }
    QString text(int column) const override
    {
        return column < m_values.size() ? m_values[column].toString() : QString();
    }

private:
    const QVariantList &m_values;
};

} // namespace sema
