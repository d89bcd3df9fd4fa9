#pragma once

#include "elementref.h"
#include "model/types.h"

#include <QAbstractItemModel>
#include <QSet>

#include <memory>
#include <vector>

namespace sema::ui {

class Document;

// The classification as a tree: the children of a term are its subclasses.
// The classification is a DAG, so a term with several superclasses appears
// under each of them. Children are read when a row is expanded (fetchMore),
// so opening a model with 100k terms reads only the top level.
class TermTreeModel final : public QAbstractItemModel
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(TermTreeModel)

public:
    // Also ElementKindRole, ElementIdRole and ElementNameRole (the bare name;
    // DisplayRole adds the child count).
    enum Role {
        IsTypeRole = FirstModelRole, // a Type-term: it has subclasses
        ChildCountRole,              // number of direct subclasses
    };

    explicit TermTreeModel(Document &document, QObject *parent = nullptr);
    ~TermTreeModel() override;

    QModelIndex index(int row, int column, const QModelIndex &parent = {}) const override;
    QModelIndex parent(const QModelIndex &child) const override;
    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    bool hasChildren(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant
    headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    bool canFetchMore(const QModelIndex &parent) const override;
    // Drag a term onto another: it becomes a subclass (copy action: the edge is
    // added; move action, with Shift: it also leaves the parent it was dragged from).
    QStringList mimeTypes() const override;
    QMimeData *mimeData(const QModelIndexList &indexes) const override;
    Qt::DropActions supportedDropActions() const override;
    Qt::DropActions supportedDragActions() const override;
    bool canDropMimeData(const QMimeData *data,
                         Qt::DropAction action,
                         int row,
                         int column,
                         const QModelIndex &parent) const override;
    bool dropMimeData(const QMimeData *data,
                      Qt::DropAction action,
                      int row,
                      int column,
                      const QModelIndex &parent) override;
    static constexpr const char *MimeType = "application/x-sema-term";
    void fetchMore(const QModelIndex &parent) override;

    // Reads the children of every row, at any depth, whose term is in terms;
    // the filter uses it to load the paths to its matches (their ancestors).
    void fetchWhere(const QSet<Id> &terms);
    // The rows of a term read so far (a term may appear under several parents).
    QModelIndexList indexesOf(Id term) const;

Q_SIGNALS:
    void superclassDropped(sema::Id child, sema::Id oldParent, sema::Id parent, bool move);

private:
    struct Node
    {
        Id term = 0;
        Node *parent = nullptr;
        int row = 0;
        bool fetched = false;
        std::vector<std::unique_ptr<Node>> children;
    };

    Node *nodeOf(const QModelIndex &index) const;
    bool onPath(const Node *node, Id term) const;
    void fetchNode(Node *node, const QModelIndex &index);
    void fetchWhere(Node *node, const QModelIndex &index, const QSet<Id> &terms, int depth);
    void collect(const Node *node, Id term, QModelIndexList &out) const;

    Document &m_document;
    Node m_root; // invisible; its children are the top-level terms
};

} // namespace sema::ui
