#pragma once

#include "MapRenderer.h"
#include "report/ReportContent.h"

#include <QByteArray>
#include <QCoreApplication>
#include <QRectF>
#include <QString>

#include <optional>

#include <vector>

class QPainter;

namespace patrol {
class PartialFolder;
}

namespace patrol::studio {

class TrainingCurves;

// The training curves of the report, as SVG drawings (ReportChart, painted on any thread).
struct ReportCurves
{
    QByteArray reward;   // episode reward mean with the min–max band
    QByteArray losses;   // policy and value loss, entropy, KL
    QByteArray coverage; // W3…W20 of the periodic evaluations, greedy dashed
    bool isEmpty() const { return reward.isEmpty(); }
};

// Lays a ReportContent out as a PDF (A4 portrait, QPdfWriter at 96 units per inch so that the map
// and the plots paint in their own logical pixels) and as an XHTML page with its SVG images, the
// canonical config.json and cells.jsonl in "<name>_files/" beside it. Everything is vector: the
// maps are painted by MapRenderer straight onto the PDF painter and into SVG, the plots are SVG.
// Writes are atomic (QSaveFile). Runs on any thread.
//
// Layout rules (pageCount() follows them):
//   page 1            title, scenario, data sources with attributions, reproducibility block;
//   page 2            the zone map with the heat map, and the grid statistics;
//   page 3            the training curves (only when there is a run with curves);
//   next page         the coverage table and, below it, the replay map of the episode with the
//                     patrols' colours, when the table has at most kTableRowsBesideMap rows;
//                     a longer table takes pages of its own first (kTableRowsPerPage rows a page),
//                     and the replay map its own page after them; "How close to the best
//                     possible" (the planner's rows) sits between them when it has at most
//                     kBoundRowsBesideMap lines, else on pages of its own before the map;
//   then              the Audit page (only when the content has audits): its table and plots;
//   then              the Trade-off page (only with audits and trade-off points): its table and plot;
//   then              one route sheet per patrol, each starting on a new page, kRouteRowsPerPage
//                     rows (steps) a page.
class ReportWriter
{
    Q_DECLARE_TR_FUNCTIONS(patrol::studio::ReportWriter)
public:
    static constexpr int kRouteRowsPerPage = 54;
    static constexpr int kTableRowsPerPage = 36;
    static constexpr int kTableRowsBesideMap = 8;
    // "How close to the best possible" sits above the replay map up to this many lines (both
    // starts and both conventions give about 20: then it takes pages of its own).
    static constexpr int kBoundRowsBesideMap = 8;
    static constexpr int kBoundRowsPerPage = 56;

    // `renderer` carries the grid result, the zones and the map style of the studio.
    ReportWriter(ReportContent content, MapRenderer renderer, ReportCurves curves = {});

    static int pageCount(const ReportContent &content, bool hasCurves);
    int pageCount() const { return pageCount(m_content, !m_curves.isEmpty()); }

    // Throw PatrolError naming the path when a file cannot be written.
    void writePdf(const QString &path) const;
    // Also writes filesFolder(path) with the images, config.json and cells.jsonl (when given),
    // whole or not at all: staged in a PartialFolder and swapped in before the HTML is written.
    void writeHtml(const QString &path, const QString &cellsJsonl = {}) const;
    // The same into a folder the caller staged (and may already have written cells.jsonl into).
    void writeHtml(const QString &path, PartialFolder &files, const QString &cellsJsonl) const;
    QString html(const QString &filesFolderName) const;
    static QString filesFolder(const QString &htmlPath); // "<dir>/<base>_files"


    // GUI thread: the plots of a run's curves as SVG (width × height logical pixels).
    static ReportCurves renderCurves(const TrainingCurves &curves, int width = 680, int height = 290);

    const ReportContent &content() const { return m_content; }

    // The Audit section's plots as SVG: the Lorenz curves of every policy, and the feedback loop's
    // drift without (solid) and with (dashed) the correction. Empty when there is nothing to plot.
    static QByteArray auditLorenzSvg(const std::vector<PolicyAudit> &audits, int width = 680, int height = 300);
    static QByteArray auditDriftSvg(const std::vector<PolicyAudit> &audits, int width = 680, int height = 260);
    // The trade-off plot as SVG: W_ψ (psiIndex into CoverageMetrics::kPsi; 2: W10) against the
    // positional predictability, a dot per point without a target, the targets' points joined.
    static QByteArray tradeOffSvg(const std::vector<TradeOffPoint> &points, int psiIndex = 2, int width = 680, int height = 340);

    // Page 1's one-line result for a commander, from the report's own comparison table: the best
    // W3 (printed to 3 decimals, shown as a whole percent) of the learned rows and of the greedy
    // rows, among the rows with the report's N when there are any. Empty when no row has a W3.
    struct Headline
    {
        QString method;             // the learned row's method; empty: greedy rows only
        std::optional<int> learned; // percent
        std::optional<int> greedy;  // percent
        QString text;
    };
    static Headline headline(const ReportContent &content);
    // "VDPPO run <dir>", with "canceled: 40000 of its 100000 environment steps" (or partial,
    // failed, still training) for a run that did not reach its budget.
    static QString runCaption(const ReportContent &content);

private:
    void paintZoneMap(QPainter &painter, const QRectF &target) const;
    void paintReplayMap(QPainter &painter, const QRectF &target) const;
    QByteArray mapSvg(bool replay, QSize size) const;
    MapRenderer replayRenderer() const;

    ReportContent m_content;
    MapRenderer m_renderer;
    ReportCurves m_curves;
};

} // namespace patrol::studio
