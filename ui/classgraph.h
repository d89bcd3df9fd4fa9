#pragma once

#include "graphviz/graphviz.h"
#include "model/types.h"

#include <QWidget>

#include <optional>

class QAction;
class QLabel;
class QSpinBox;
class QStackedWidget;

namespace sema {
class Model;
}

namespace sema::ui {

class SvgGraphView;

// The classification DAG around center as DOT: its superclasses up to depth
// levels and its subclasses down to depth levels, edges from subclass to
// superclass with the root on top. The walk goes level by level, nearest
// first, and stops adding terms at maxNodes; each term whose neighbours were
// cut then gets one "… N more" node. Nodes are "term<ID>" (termNodeId).
// With several centres (the types a rule's parameters take), one graph around all of them.
DotGraph
classificationGraph(const Model &model, const QList<Id> &centers, int depth, int maxNodes = 200);
inline DotGraph classificationGraph(const Model &model, Id center, int depth, int maxNodes = 200)
{
    return classificationGraph(model, QList<Id>{center}, depth, maxNodes);
}
QByteArray classificationDot(const Model &model, Id center, int depth, int maxNodes = 200);

QString termNodeId(Id term);
std::optional<Id> termOfNodeId(const QString &nodeId); // none for "more" nodes

// The Graph dock: the classification around one term, laid out by Graphviz,
// with depth, zoom and export. While hidden it only remembers what to show
// and renders when shown, so selecting terms with the dock closed costs nothing.
class ClassGraphWidget final : public QWidget
{
    Q_OBJECT

public:
    static constexpr int DefaultDepth = 2;
    static constexpr int MaxDepth = 6;

    explicit ClassGraphWidget(QWidget *parent = nullptr);
    ~ClassGraphWidget() override;

    // The model to draw from (not owned; nullptr when no file is open). Clears the term.
    void setModel(const Model *model);
    Id term() const { return m_terms.value(0); } // the first shown; 0 when none
    QList<Id> terms() const { return m_terms; }
    int depth() const;
    void setDepth(int depth);
    SvgGraphView *view() const { return m_view; }

public Q_SLOTS:
    void showTerm(sema::Id id); // 0 shows the "select a term" hint
    // The terms an element uses (a rule's parameter types, a predicate's slots) in one
    // graph; title names its exports.
    void showTerms(const QList<sema::Id> &terms, const QString &title);
    void refresh(); // after the model changed

Q_SIGNALS:
    // A term node was clicked: the window selects that term (and calls showTerm).
    void termActivated(sema::Id id);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void render();
    void showHint(const QString &text);
    void exportAs(bool png);

    const Model *m_model = nullptr;
    QList<Id> m_terms;
    QString m_title;
    bool m_stale = false; // a refresh was asked for while hidden
    QSpinBox *m_depth;
    QStackedWidget *m_pages;
    QLabel *m_hint;
    SvgGraphView *m_view;
    QAction *m_exportSvg;
    QAction *m_exportPng;
};

} // namespace sema::ui
