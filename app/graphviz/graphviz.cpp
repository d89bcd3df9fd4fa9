#include "graphviz/graphviz.h"

#include <QCoreApplication>

#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>
#include <memory>

namespace sema {

namespace {

// Graphviz reports through one process-wide hook; renderSvg points it here for
// the duration of a call, so the messages reach the user instead of stderr.
QByteArray &graphvizMessages()
{
    static QByteArray messages;
    return messages;
}

int collectGraphvizMessage(char *message)
{
    graphvizMessages() += message;
    return 0;
}

class MessageCapture final
{
public:
    MessageCapture()
        : m_previous(agseterrf(collectGraphvizMessage))
    {
        graphvizMessages().clear();
        agreseterrors();
    }
    ~MessageCapture() { agseterrf(m_previous); }
    MessageCapture(const MessageCapture &) = delete;
    MessageCapture &operator=(const MessageCapture &) = delete;

    // What failed, then Graphviz's own lines ("syntax error in line 1 near '}'").
    Error failure(const QString &what) const
    {
        QStringList lines;
        for (const QByteArray &line : graphvizMessages().split('\n')) {
            QString text = QString::fromUtf8(line.trimmed());
            // Our own sentence already says it failed.
            for (QLatin1String prefix : {QLatin1String("Error: "), QLatin1String("Warning: ")})
                if (text.startsWith(prefix))
                    text.remove(0, prefix.size());
            if (!text.isEmpty())
                lines << text;
        }
        if (lines.isEmpty())
            return Error{what};
        return Error{what + QLatin1String(": ") + lines.join(QLatin1String("; "))};
    }

private:
    agusererrf m_previous;
};

// One context for the process: creating one loads the plugin configuration
// (config6a) and the plugins it names, which is the slow part of a small render.
GVC_t *graphvizContext()
{
    static const std::unique_ptr<GVC_t, int (*)(GVC_t *)> context(gvContext(), gvFreeContext);
    return context.get();
}

} // namespace

Result<QByteArray> renderSvg(const QByteArray &dot)
{
    GVC_t *gvc = graphvizContext();
    if (!gvc)
        return Error{QCoreApplication::translate("sema::ui::Graphviz", "Graphviz could not start")};
    MessageCapture capture;

    // agmemread wants a NUL-terminated string; QByteArray always has one.
    std::unique_ptr<Agraph_t, int (*)(Agraph_t *)> graph(agmemread(dot.constData()), agclose);
    if (!graph)
        return capture.failure(
            QCoreApplication::translate("sema::ui::Graphviz", "Graphviz could not read the graph"));

    if (gvLayout(gvc, graph.get(), "dot") != 0)
        return capture.failure(QCoreApplication::translate("sema::ui::Graphviz",
                                                           "Graphviz could not lay out the graph"));
    // The layout must go before the graph does (agclose runs after this guard).
    const auto freeLayout = [gvc](Agraph_t *g) {
        gvFreeLayout(gvc, g);
    };
    std::unique_ptr<Agraph_t, decltype(freeLayout)> layout(graph.get(), freeLayout);

    char *data = nullptr;
    unsigned int length = 0;
    const int rendered = gvRenderData(gvc, graph.get(), "svg", &data, &length);
    std::unique_ptr<char, void (*)(char *)> svg(data, gvFreeRenderData);
    if (rendered != 0 || !data || length == 0)
        return capture.failure(QCoreApplication::translate(
            "sema::ui::Graphviz", "Graphviz could not render the graph as SVG"));
    return QByteArray(data, qsizetype(length));
}

} // namespace sema
