#pragma once

#include "model/types.h"

#include <QAbstractTableModel>
#include <QColor>
#include <QList>

namespace sema::ui {

class Document;

// The props of one group with their validity in it, as a table. The validity
// is edited in place (a spin box) as an undoable edit of the document; rows
// are tinted by what the validity means: fact, false or assumption.
class GroupPropsModel final : public QAbstractTableModel
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(GroupPropsModel)

public:
    enum Column { FactColumn, ValidityColumn, MeaningColumn, ColumnCount };
    enum Role { SortRole = Qt::UserRole + 1, PropIdRole };

    explicit GroupPropsModel(QObject *parent = nullptr);
    ~GroupPropsModel() override;

    // Reads the group's memberships; an empty document or group clears the table.
    void setGroup(Document *document, Id groupId);
    // Reads the group again, keeping the rows (and the view's selection) when
    // only validities changed.
    void reload();
    Id groupId() const { return m_group; }
    Id propId(int row) const { return m_rows.value(row).propId; }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    QVariant
    headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    // What a validity means (DESIGN §3): 100 a fact, 0 false, between an assumption.
    static QString meaning(int validity);
    // The tint of a row with this validity, light enough for text on it.
    static QColor tint(int validity);

Q_SIGNALS:
    // An edit of a validity the model refused; the row keeps its value.
    void editRefused(const QString &message);

private:
    struct Row
    {
        Id propId = 0;
        QString fact;
        int validity = 100;
    };
    QList<Row> readRows() const;

    Document *m_document = nullptr;
    Id m_group = 0;
    QList<Row> m_rows;
};

} // namespace sema::ui
