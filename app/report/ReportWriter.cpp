#include "ReportWriter.h"

#include "AuditTableRows.h"

#include "PartialFolder.h"
#include "PatrolError.h"
#include "SafeWrite.h"
#include "TrainingCurves.h"
#include "report/ReportBuilder.h"

#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFontMetricsF>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSet>
#include <QRegularExpression>
#include <QSvgGenerator>
#include <QSvgRenderer>

#include "PatrolPalette.h"
#include "ReportChart.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace patrol::studio {

namespace {

// PDF units: 96 per inch, the logical pixels the map and the plots are drawn in.
constexpr int kDpi = 96;
constexpr double kMarginMm = 15.0;
constexpr double mm(double v) { return v * kDpi / 25.4; }
// A4 minus the margins: 180 × 267 mm.
const double kPageWidth = mm(210.0 - 2 * kMarginMm);
const double kPageHeight = mm(297.0 - 2 * kMarginMm);
const double kFooterHeight = 22.0;
const double kContentBottom = kPageHeight - kFooterHeight;
constexpr double kRouteRowHeight = 16.0;
constexpr double kTableRowHeight = 19.0;
// On paper the legend cannot be folded away: a map's zone goes beside it or above it even at
// 55 % of the scale that would fill the frame.
constexpr double kPrintedLegendMinScale = 0.55;

QFont font(double points, bool bold = false)
{
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setStyleHint(QFont::SansSerif);
    f.setStyleStrategy(QFont::PreferNoShaping); // no ligatures: the PDF's text reads and searches as typed
    f.setPointSizeF(points);
    f.setBold(bold);
    return f;
}

QFont monoFont(double points)
{
    QFont f(QStringLiteral("DejaVu Sans Mono"));
    f.setStyleHint(QFont::Monospace);
    f.setFixedPitch(true);
    f.setPointSizeF(points);
    return f;
}

QString esc(const QString &text)
{
    return text.toHtmlEscaped();
}

QString number(double v, int decimals)
{
    return QString::number(v, 'f', decimals);
}

struct Column
{
    QString title;
    double width = 0.0;
    Qt::Alignment align = Qt::AlignLeft;
};

struct Cell
{
    QString text;
    bool bold = false;
};

// A page being laid out: a cursor going down.
class PageCursor
{
public:
    explicit PageCursor(QPainter &p) : painter(p) {}

    QPainter &painter;
    double y = 0.0;

    void heading(const QString &text, double points = 15.0)
    {
        if (y > 0.0)
            y += 8;
        painter.setFont(font(points, true));
        painter.setPen(QColor(0x1a, 0x3a, 0x5c));
        const QFontMetricsF fm(painter.font());
        painter.drawText(QRectF(0, y, kPageWidth, fm.height() + 2), Qt::AlignLeft | Qt::AlignVCenter, text);
        y += fm.height() + 4;
        painter.setPen(QPen(QColor(0x1a, 0x3a, 0x5c), 1.0));
        painter.drawLine(QPointF(0, y), QPointF(kPageWidth, y));
        y += 8;
        painter.setPen(Qt::black);
    }

    void subheading(const QString &text)
    {
        painter.setFont(font(11.5, true));
        painter.setPen(QColor(0x1a, 0x3a, 0x5c));
        const QFontMetricsF fm(painter.font());
        y += 6;
        painter.drawText(QRectF(0, y, kPageWidth, fm.height()), Qt::AlignLeft | Qt::AlignVCenter, text);
        y += fm.height() + 4;
        painter.setPen(Qt::black);
    }

    void paragraph(const QString &text, double points = 9.5, const QColor &colour = Qt::black, double indent = 0.0)
    {
        painter.setFont(font(points));
        painter.setPen(colour);
        QRectF used;
        painter.drawText(QRectF(indent, y, kPageWidth - indent, 2000), Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, text, &used);
        y += used.height() + 3;
        painter.setPen(Qt::black);
    }

    // Rows of label : value.
    void keyValues(const QList<QPair<QString, QString>> &rows, double labelWidth = 200.0, double x = 0.0, double width = kPageWidth)
    {
        const double rowHeight = 16.0;
        for (int r = 0; r < rows.size(); ++r) {
            if (r % 2 == 0)
                painter.fillRect(QRectF(x, y, width, rowHeight), QColor(0xf1, 0xf4, 0xf8));
            painter.setFont(font(9.0, true));
            painter.drawText(QRectF(x + 4, y, labelWidth - 8, rowHeight), Qt::AlignLeft | Qt::AlignVCenter, rows[r].first);
            painter.setFont(font(9.0));
            painter.drawText(QRectF(x + labelWidth, y, width - labelWidth - 4, rowHeight), Qt::AlignLeft | Qt::AlignVCenter, rows[r].second);
            y += rowHeight;
        }
        y += 4;
    }

    void tableHeader(const std::vector<Column> &columns, double rowHeight)
    {
        painter.fillRect(QRectF(0, y, kPageWidth, rowHeight), QColor(0x1a, 0x3a, 0x5c));
        painter.setPen(Qt::white);
        painter.setFont(font(9.0, true));
        double x = 0.0;
        for (const Column &c : columns) {
            painter.drawText(QRectF(x + 4, y, c.width - 8, rowHeight), c.align | Qt::AlignVCenter, c.title);
            x += c.width;
        }
        painter.setPen(Qt::black);
        y += rowHeight;
    }

    void tableRow(const std::vector<Column> &columns, const std::vector<Cell> &cells, double rowHeight, bool shaded, double points = 9.0)
    {
        if (shaded)
            painter.fillRect(QRectF(0, y, kPageWidth, rowHeight), QColor(0xf1, 0xf4, 0xf8));
        double x = 0.0;
        for (size_t i = 0; i < columns.size() && i < cells.size(); ++i) {
            painter.setFont(font(points, cells[i].bold));
            const QFontMetricsF fm(painter.font());
            const QString text = fm.elidedText(cells[i].text, Qt::ElideRight, columns[i].width - 8);
            painter.drawText(QRectF(x + 4, y, columns[i].width - 8, rowHeight), columns[i].align | Qt::AlignVCenter, text);
            x += columns[i].width;
        }
        painter.setPen(QPen(QColor(0xc8, 0xd0, 0xda), 0.5));
        painter.drawLine(QPointF(0, y + rowHeight), QPointF(kPageWidth, y + rowHeight));
        painter.setPen(Qt::black);
        y += rowHeight;
    }
};

bool hasFeedback(const std::vector<PolicyAudit> &audits)
{
    return std::any_of(audits.begin(), audits.end(), [](const PolicyAudit &a) { return a.feedback.has_value(); });
}

QString auditCaption()
{
    return ReportWriter::tr("Does the plan over-police a few streets, and can an observer predict it? One column per policy, over the "
                            "zone's cells; docs/audit.md explains each number.");
}

// The metric's label, then one column per policy sharing the rest of the page.
std::vector<Column> auditColumns(const std::vector<PolicyAudit> &audits)
{
    const double labelWidth = 210.0;
    std::vector<Column> columns{{ReportWriter::tr("Metric"), labelWidth, Qt::AlignLeft}};
    const double width = (kPageWidth - labelWidth) / std::max<double>(1.0, static_cast<double>(audits.size()));
    for (const PolicyAudit &a : audits)
        columns.push_back({a.name, width, Qt::AlignRight});
    return columns;
}

QString tradeOffCaption()
{
    return ReportWriter::tr("Coverage W (model-spec §6.2, over each policy's recorded shifts) against the audit's positional "
                            "predictability: the mean over patrols and steps of the largest chance of finding the patrol on one cell "
                            "(1: every shift alike, as a fixed plan). The randomised planner draws each shift from a mix of near-optimal "
                            "plans; a lower coverage target buys a less predictable mix. Target: the share of the best possible coverage.");
}

std::vector<Column> tradeOffColumns()
{
    // The last header is the longest (Spanish "Previsibilidad posicional"): it gets the room left.
    std::vector<Column> columns{{ReportWriter::tr("Policy"), 210}, {ReportWriter::tr("Target"), 56, Qt::AlignRight}};
    for (int k = 0; k < 4; ++k)
        columns.push_back({ComparisonTable::columnName(k), 56, Qt::AlignRight});
    columns.push_back({ReportWriter::tr("Positional predictability"), kPageWidth - 490, Qt::AlignRight});
    return columns;
}

std::vector<std::vector<Cell>> tradeOffCells(const std::vector<TradeOffPoint> &points)
{
    std::vector<std::vector<Cell>> rows;
    for (const TradeOffPoint &p : points) {
        std::vector<Cell> cells{{p.policy}, {p.target ? QString::number(*p.target, 'f', 2) : QStringLiteral("–")}};
        for (const auto &w : p.w)
            cells.push_back({w ? QString::number(*w, 'f', 3) : ReportWriter::tr("n/a")});
        cells.push_back({QString::number(p.predictability, 'f', 3)});
        rows.push_back(std::move(cells));
    }
    return rows;
}

QColor auditColour(size_t k, size_t count)
{
    return QColor::fromHsv(static_cast<int>((k * 360 / std::max<size_t>(count, 1) + 210) % 360), 190, 200);
}

void footer(QPainter &painter, const ReportContent &c, int page, int pages)
{
    painter.save();
    painter.setPen(QPen(QColor(0x90, 0x9a, 0xa6), 0.8));
    const double top = kPageHeight - kFooterHeight + 6;
    painter.drawLine(QPointF(0, top), QPointF(kPageWidth, top));
    painter.setFont(font(8.0));
    painter.setPen(QColor(0x50, 0x5a, 0x66));
    const QRectF box(0, top + 2, kPageWidth, kFooterHeight - 8);
    painter.drawText(box, Qt::AlignLeft | Qt::AlignVCenter,
                     ReportWriter::tr("PatrolStudio %1 · %2 · %3").arg(c.reproducibility.productVersion, c.title, c.generated.toString(QStringLiteral("yyyy-MM-dd HH:mm 'UTC'"))));
    painter.drawText(box, Qt::AlignRight | Qt::AlignVCenter, ReportWriter::tr("Page %1 of %2").arg(page).arg(pages));
    painter.restore();
}

QString startText(StartMode mode)
{
    switch (mode) {
    case StartMode::Random:
        return ReportWriter::tr("random");
    case StartMode::Best:
        return ReportWriter::tr("best (highest-σ cells)");
    case StartMode::Hybrid:
        return ReportWriter::tr("hybrid");
    }
    return {};
}

QList<QPair<QString, QString>> scenarioRows(const ReportContent &c)
{
    const ScenarioConfig &s = c.scenario;
    return {
        {ReportWriter::tr("Zone"), c.zoneName},
        {ReportWriter::tr("Project"), c.projectName},
        {ReportWriter::tr("Cell size s"), ReportWriter::tr("%1 m").arg(number(c.cellSize, 0))},
        {ReportWriter::tr("Snap distance D"), ReportWriter::tr("%1 m").arg(number(c.snapDistance, 0))},
        {ReportWriter::tr("Crimes counted"), c.crimeFilter},
        {ReportWriter::tr("Patrols N"), QString::number(s.agents)},
        {ReportWriter::tr("Line of sight L"), c.episodePolicy == QLatin1String("Greedy")
                                                  ? ReportWriter::tr("%1 (the greedy baseline of the episode sees L = 6)").arg(s.lineOfSight)
                                                  : QString::number(s.lineOfSight)},
        {ReportWriter::tr("Steps T"), ReportWriter::tr("%1 (%2 min each, shift %3–%4)")
                                          .arg(s.steps)
                                          .arg(c.minutesPerStep)
                                          .arg(ReportBuilder::clockText(c.shiftStart, 0), ReportBuilder::clockText(c.shiftStart, s.steps * c.minutesPerStep))},
        {ReportWriter::tr("Start"), startText(s.start)},
        {ReportWriter::tr("ν (out of zone)"), number(s.nu, 2)},
        {ReportWriter::tr("η (normaliser)"), number(s.eta, 2)},
        {ReportWriter::tr("α (exploration)"), number(s.alpha, 2)},
    };
}

QList<QPair<QString, QString>> statisticsRows(const GridStatistics &s)
{
    return {
        {ReportWriter::tr("Working CRS"), s.workingCrs},
        {ReportWriter::tr("Zone area"), ReportWriter::tr("%1 km²").arg(number(s.zoneAreaKm2, 3))},
        {ReportWriter::tr("Crime density"), ReportWriter::tr("%1 per km²").arg(number(s.crimeDensityPerKm2, 1))},
        {ReportWriter::tr("Nodes (M)"), QString::number(s.keptNodes)},
        {ReportWriter::tr("Zone nodes"), QString::number(s.zoneNodes)},
        {ReportWriter::tr("Auxiliary nodes"), QString::number(s.auxiliaryNodes)},
        {ReportWriter::tr("Edges"), QString::number(s.edges)},
        {ReportWriter::tr("Box (rows × cols)"), ReportWriter::tr("%1 × %2").arg(s.boxRowMax - s.boxRowMin + 1).arg(s.boxColMax - s.boxColMin + 1)},
        {ReportWriter::tr("Street features"), QString::number(s.streetFeatures)},
        {ReportWriter::tr("Crime points"), QString::number(s.crimePoints)},
        {ReportWriter::tr("Crimes kept"), QString::number(s.crimesKept)},
        {ReportWriter::tr("Crimes in zone nodes"), QString::number(s.crimesInZoneNodes)},
        {ReportWriter::tr("Dropped: too far"), QString::number(s.crimesDroppedTooFar)},
        {ReportWriter::tr("Dropped: outside cells"), QString::number(s.crimesDroppedOutsideKept)},
        {ReportWriter::tr("Left out by the filter"), QString::number(s.crimesFilteredOut)},
        {ReportWriter::tr("Median snap distance"), ReportWriter::tr("%1 m").arg(number(s.medianSnapDistance, 1))},
        {ReportWriter::tr("Maximum snap distance"), ReportWriter::tr("%1 m").arg(number(s.maxSnapDistance, 1))},
        {ReportWriter::tr("Walkable cells (map)"), QString::number(s.walkableCells)},
    };
}

// The comparison table's columns: [Method], LoS, Start, N, S, W3, W5, W10, W20, Entropy.
std::vector<Column> tableColumns(const ComparisonTable &t)
{
    std::vector<Column> columns;
    const bool method = t.showsMethodColumn();
    if (method)
        columns.push_back({ReportWriter::tr("Method"), 80});
    columns.push_back({ReportWriter::tr("LoS"), method ? 64.0 : 90.0});
    columns.push_back({ReportWriter::tr("Start"), 70});
    columns.push_back({QStringLiteral("N"), 40, Qt::AlignRight});
    columns.push_back({QStringLiteral("S"), 46, Qt::AlignRight});
    double used = 0.0;
    for (const Column &c : columns)
        used += c.width;
    const double w = (kPageWidth - used) / ComparisonTable::kColumns;
    for (int k = 0; k < ComparisonTable::kColumns; ++k)
        columns.push_back({ComparisonTable::columnName(k), w, Qt::AlignRight});
    return columns;
}

std::vector<Cell> tableCells(const ComparisonTable &t, int r)
{
    const ComparisonRow &row = t.rows()[static_cast<size_t>(r)];
    std::vector<Cell> cells;
    if (t.showsMethodColumn())
        cells.push_back({row.method});
    cells.push_back({row.losLabel});
    cells.push_back({row.init});
    cells.push_back({QString::number(row.agents)});
    cells.push_back({QString::number(row.episodes)});
    for (int k = 0; k < ComparisonTable::kColumns; ++k) {
        const std::optional<double> v = ComparisonTable::printedValue(row, k);
        cells.push_back({v ? number(*v, k == ComparisonTable::kColumns - 1 ? 2 : 3) : QStringLiteral("n/a"), t.isBest(r, k)});
    }
    return cells;
}

std::vector<Column> routeColumns()
{
    return {{ReportWriter::tr("Step"), 46, Qt::AlignRight},
            {ReportWriter::tr("Time"), 56, Qt::AlignRight},
            {ReportWriter::tr("Cell"), 56, Qt::AlignRight},
            {ReportWriter::tr("Row, col"), 110, Qt::AlignRight},
            {ReportWriter::tr("Zone"), 50, Qt::AlignHCenter},
            {ReportWriter::tr("Street"), kPageWidth - 318}};
}

std::vector<Cell> routeCells(const RouteSheetRow &r)
{
    return {{QString::number(r.step)},
            {r.clock},
            {QString::number(r.node)},
            {QStringLiteral("%1, %2").arg(r.row).arg(r.col)},
            {r.zone ? ReportWriter::tr("yes") : ReportWriter::tr("no")},
            {r.street}};
}

QString routeSummary(const ReportContent &c, const RouteSheet &s)
{
    const int steps = s.rows.empty() ? 0 : s.rows.back().step;
    return ReportWriter::tr("%1 policy, episode %2. %3 steps from %4 to %5, %6 distinct cells; start at cell %7.")
        .arg(c.episodePolicy)
        .arg(c.episodeNumber + 1)
        .arg(steps)
        .arg(s.rows.empty() ? QString() : s.rows.front().clock, s.rows.empty() ? QString() : s.rows.back().clock)
        .arg(s.distinctCells)
        .arg(s.rows.empty() ? -1 : s.rows.front().node);
}

QString tableCaption()
{
    return ReportWriter::tr("Coverage index W_ψ: the share of the ψ % highest-σ zone cells visited during the shift; entropy: how unpredictable "
                            "the routes are. Best value of each column in bold; the greedy baseline sits beside the learned policies. "
                            "S: episodes evaluated.");
}

QString boundRowText(const BoundRow &row)
{
    switch (row.kind) {
    case BoundRow::Kind::Planner: return ReportWriter::tr("Planner");
    case BoundRow::Kind::Bound: return ReportWriter::tr("Upper bound");
    case BoundRow::Kind::Share: break;
    }
    const QString policy = row.losLabel == QLatin1String("Greedy") || row.losLabel.isEmpty() ? row.method
                                                                                           : ReportWriter::tr("%1 L=%2").arg(row.method, row.losLabel);
    return ReportWriter::tr("%1: share of the bound").arg(policy);
}

QString boundCaption()
{
    return ReportWriter::tr("The upper bound is proven: no patrol routes of this length from the same starts can cover more "
                            "of the highest-σ cells, so a share of 1.000 means a policy does as well as is possible.");
}

// The columns of "How close to the best possible": Row, Counting, Start, N, W3, W5, W10, W20.
std::vector<Column> boundColumns()
{
    // The W columns need about 35 of their 60 points; the labels need the rest.
    std::vector<Column> columns{{ReportWriter::tr("Row"), 200}, {ReportWriter::tr("Counting"), 68}, {ReportWriter::tr("Start"), 148},
                                {QStringLiteral("N"), 24, Qt::AlignRight}};
    double used = 0.0;
    for (const Column &c : columns)
        used += c.width;
    for (int k = 0; k < 4; ++k)
        columns.push_back({ComparisonTable::columnName(k), (kPageWidth - used) / 4, Qt::AlignRight});
    return columns;
}

// Its rows: the plan, the bound, the gap (1 − W_plan / W_bound) below the bound, and each
// policy's share of the bound, per counting convention and start.
std::vector<std::vector<Cell>> boundCells(const std::vector<BoundRow> &rows)
{
    std::vector<std::vector<Cell>> table;
    const auto add = [&](const QString &label, const BoundRow &row, const std::array<std::optional<double>, 4> &w) {
        std::vector<Cell> cells{{label},
                                {row.convention == QLatin1String("post-step") ? ReportWriter::tr("post-step") : ReportWriter::tr("with starts")},
                                {startText(startModeFromName(row.init))},
                                {QString::number(row.agents)}};
        for (const auto &v : w)
            cells.push_back({v ? number(*v, 3) : QStringLiteral("n/a")});
        table.push_back(std::move(cells));
    };
    for (size_t i = 0; i < rows.size(); ++i) {
        const BoundRow &row = rows[i];
        add(boundRowText(row), row, row.w);
        if (row.kind == BoundRow::Kind::Bound && i > 0 && rows[i - 1].kind == BoundRow::Kind::Planner) {
            std::array<std::optional<double>, 4> gap;
            for (size_t k = 0; k < gap.size(); ++k)
                if (row.w[k] && rows[i - 1].w[k] && *row.w[k] > 0.0)
                    gap[k] = 1.0 - *rows[i - 1].w[k] / *row.w[k];
            add(ReportWriter::tr("Gap (1 − planner / bound)"), row, gap);
        }
    }
    return table;
}

QString boundHtml(const std::vector<BoundRow> &rows)
{
    const std::vector<Column> columns = boundColumns();
    QString h = QStringLiteral("<h2 id=\"best-possible\">%1</h2>\n<p>%2</p>\n<table id=\"bound-table\">\n<tr>")
                    .arg(esc(ReportWriter::tr("How close to the best possible")), esc(boundCaption()));
    for (const Column &col : columns)
        h += QStringLiteral("<th%1>%2</th>").arg(col.align & Qt::AlignRight ? QStringLiteral(" class=\"num\"") : QString(), esc(col.title));
    h += QStringLiteral("</tr>\n");
    for (const std::vector<Cell> &cells : boundCells(rows)) {
        h += QStringLiteral("<tr>");
        for (size_t i = 0; i < cells.size(); ++i)
            h += QStringLiteral("<td%1>%2</td>").arg(columns[i].align & Qt::AlignRight ? QStringLiteral(" class=\"num\"") : QString(), esc(cells[i].text));
        h += QStringLiteral("</tr>\n");
    }
    return h + QStringLiteral("</table>\n");
}

int ceilDiv(int a, int b)
{
    return (a + b - 1) / b;
}

void drawSvg(QPainter &painter, const QByteArray &svg, const QRectF &target)
{
    QSvgRenderer renderer(svg);
    if (renderer.isValid())
        renderer.render(&painter, target);
}

// "streets: streets.shp (layer roads)"; a tile service has no file name, so it is named as one.
QString sourceTitle(const ReportSource &s)
{
    const bool service = BackgroundSource::isConnectionString(s.path);
    return ReportWriter::tr("%1: %2").arg(s.role, service ? ReportWriter::tr("tile service") : QFileInfo(s.path).fileName())
           + (s.layer.isEmpty() ? QString() : ReportWriter::tr(" (layer %1)").arg(s.layer));
}

// The file's path, or a service's URL (its GDAL WMS description's ServerUrl, else the connection).
QString sourceWhere(const ReportSource &s)
{
    if (!BackgroundSource::isConnectionString(s.path))
        return QDir::toNativeSeparators(s.path);
    static const QRegularExpression server(QStringLiteral("<ServerUrl>(.*?)</ServerUrl>"));
    const QRegularExpressionMatch m = server.match(s.path);
    return m.hasMatch() ? m.captured(1).replace(QLatin1String("&amp;"), QLatin1String("&")) : s.path;
}

QRectF mapWorld(const MapRenderer &renderer)
{
    QRectF world = renderer.layerExtent(MapLayer::HeatMap);
    const QRectF zones = renderer.layerExtent(MapLayer::Zones);
    if (world.isEmpty())
        world = zones;
    else if (!zones.isEmpty())
        world = world.united(zones);
    if (world.isEmpty())
        world = renderer.extent();
    return world;
}

} // namespace

ReportWriter::ReportWriter(ReportContent content, MapRenderer renderer, ReportCurves curves)
    : m_content(std::move(content))
    , m_renderer(std::move(renderer))
    , m_curves(std::move(curves))
{
}

int ReportWriter::pageCount(const ReportContent &content, bool hasCurves)
{
    int pages = 2 + (hasCurves ? 1 : 0);
    const int tableRows = static_cast<int>(content.table.rows().size());
    if (tableRows > kTableRowsBesideMap)
        pages += ceilDiv(tableRows, kTableRowsPerPage);
    const int boundRows = static_cast<int>(boundCells(content.bounds).size());
    if (boundRows > kBoundRowsBesideMap)
        pages += ceilDiv(boundRows, kBoundRowsPerPage);
    pages += 1; // the replay map (with the short tables above it)
    if (!content.audits.empty())
        pages += content.tradeOff.empty() ? 1 : 2; // the trade-off on a page of its own
    for (const RouteSheet &s : content.routeSheets)
        pages += std::max(1, ceilDiv(static_cast<int>(s.rows.size()), kRouteRowsPerPage));
    return pages;
}

MapRenderer ReportWriter::replayRenderer() const
{
    MapRenderer r = m_renderer;
    MapStyle style = r.style();
    style.layer(MapLayer::Crimes).visible = false;
    style.layer(MapLayer::Edges).visible = false;
    style.layer(MapLayer::TopCells).visible = true;
    style.layer(MapLayer::HeatMap).visible = true;
    style.layer(MapLayer::HeatMap).opacity = std::min(style.layer(MapLayer::HeatMap).opacity, 0.75);
    r.setStyle(style);
    return r;
}

void ReportWriter::paintZoneMap(QPainter &painter, const QRectF &target) const
{
    MapRenderer r = m_renderer;
    MapStyle style = r.style();
    style.layer(MapLayer::HeatMap).visible = true;
    r.setStyle(style);
    const QSize size(static_cast<int>(target.width()), static_cast<int>(target.height()));
    const MapViewport viewport = r.fittingBesideLegend(mapWorld(r), size, painter.font(), kPrintedLegendMinScale, 12.0);
    painter.save();
    painter.translate(target.topLeft());
    painter.setClipRect(QRectF(QPointF(0, 0), size));
    r.render(painter, viewport);
    painter.restore();
    painter.setPen(QPen(QColor(0x90, 0x9a, 0xa6), 0.8));
    painter.drawRect(target);
}

void ReportWriter::paintReplayMap(QPainter &painter, const QRectF &target) const
{
    const MapRenderer r = replayRenderer();
    const QSize size(static_cast<int>(target.width()), static_cast<int>(target.height()));
    const MapViewport viewport = r.fittingBesideLegend(mapWorld(r), size, painter.font(), kPrintedLegendMinScale, 12.0);
    painter.save();
    painter.translate(target.topLeft());
    painter.setClipRect(QRectF(QPointF(0, 0), size));
    r.renderBackground(painter, viewport);
    r.renderLayers(painter, viewport);
    // The routes through the cell centres, offset a little per patrol so that shared cells show
    // every colour; a dot at the start (with the patrol's number) and a square at the end.
    painter.setRenderHint(QPainter::Antialiasing, true);
    const auto &sheets = m_content.routeSheets;
    const int n = static_cast<int>(sheets.size());
    const double cellPx = m_content.cellSize / viewport.metresPerPixel();
    const double spread = std::min(cellPx * 0.5, 2.0 * n) ;
    for (int i = 0; i < n; ++i) {
        const double offset = n > 1 ? (i - (n - 1) / 2.0) * spread / n : 0.0;
        QPolygonF line;
        for (const RouteSheetRow &row : sheets[static_cast<size_t>(i)].rows) {
            const QPointF centre((row.col + 0.5) * m_content.cellSize, (row.row + 0.5) * m_content.cellSize);
            const QPointF p = viewport.worldToScreen(centre) + QPointF(offset, offset);
            if (line.isEmpty() || line.back() != p)
                line << p;
        }
        const QColor colour = PatrolPalette::colour(i);
        painter.setPen(QPen(QColor(255, 255, 255, 200), 4.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter.drawPolyline(line);
        painter.setPen(QPen(colour, 2.2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter.drawPolyline(line);
    }
    // A ring on every cell a patrol visits (a patrol that stays shows as its ring and dot).
    const double ring = std::clamp(cellPx * 0.32, 3.0, 9.0);
    painter.setBrush(Qt::NoBrush);
    for (int i = 0; i < n; ++i) {
        const double offset = n > 1 ? (i - (n - 1) / 2.0) * spread / n : 0.0;
        painter.setPen(QPen(PatrolPalette::colour(i), 1.6));
        QSet<int> drawn;
        for (const RouteSheetRow &row : sheets[static_cast<size_t>(i)].rows) {
            if (drawn.contains(row.node))
                continue;
            drawn.insert(row.node);
            const QPointF centre((row.col + 0.5) * m_content.cellSize, (row.row + 0.5) * m_content.cellSize);
            painter.drawEllipse(viewport.worldToScreen(centre) + QPointF(offset, offset), ring, ring);
        }
    }
    painter.setFont(font(7.0, true));
    for (int i = 0; i < n; ++i) {
        const auto &rows = sheets[static_cast<size_t>(i)].rows;
        if (rows.empty())
            continue;
        const double offset = n > 1 ? (i - (n - 1) / 2.0) * spread / n : 0.0;
        const auto at = [&](const RouteSheetRow &row) {
            return viewport.worldToScreen(QPointF((row.col + 0.5) * m_content.cellSize, (row.row + 0.5) * m_content.cellSize)) + QPointF(offset, offset);
        };
        const QColor colour = PatrolPalette::colour(i);
        const QPointF end = at(rows.back());
        painter.setPen(QPen(Qt::white, 1.2));
        painter.setBrush(colour);
        painter.drawRect(QRectF(end - QPointF(4, 4), QSizeF(8, 8)));
        const QPointF start = at(rows.front());
        painter.drawEllipse(start, 7.0, 7.0);
        painter.setPen(Qt::white);
        painter.drawText(QRectF(start - QPointF(7, 7), QSizeF(14, 14)), Qt::AlignCenter, QString::number(i + 1));
    }
    painter.setBrush(Qt::NoBrush);
    r.renderOverlays(painter, viewport);
    painter.restore();
    painter.setPen(QPen(QColor(0x90, 0x9a, 0xa6), 0.8));
    painter.drawRect(target);
}

QByteArray ReportWriter::mapSvg(bool replay, QSize size) const
{
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setResolution(kDpi);
    svg.setTitle(replay ? tr("Replay map: %1").arg(m_content.zoneName) : tr("Zone map: %1").arg(m_content.zoneName));
    QPainter painter;
    if (!painter.begin(&svg))
        throw PatrolError(QStringLiteral("report: the SVG map cannot be drawn"));
    const QRectF target(QPointF(0, 0), QSizeF(size));
    if (replay)
        paintReplayMap(painter, target);
    else
        paintZoneMap(painter, target);
    painter.end();
    return buffer.data();
}

void ReportWriter::writePdf(const QString &path) const
{
    const ReportContent &c = m_content;
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw PatrolError(QStringLiteral("report %1: the file cannot be written: %2").arg(path, file.errorString()));
    const int pages = pageCount();
    int page = 0;
    {
        QPdfWriter pdf(&file);
        pdf.setResolution(kDpi);
        pdf.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                      QMarginsF(kMarginMm, kMarginMm, kMarginMm, kMarginMm), QPageLayout::Millimeter));
        pdf.setTitle(c.title);
        pdf.setCreator(QStringLiteral("PatrolStudio %1").arg(c.reproducibility.productVersion));
        QPainter painter;
        if (!painter.begin(&pdf))
            throw PatrolError(QStringLiteral("report %1: the PDF cannot be started").arg(path));
        painter.setRenderHint(QPainter::Antialiasing, true);
        painter.setRenderHint(QPainter::TextAntialiasing, true);
        PageCursor cur(painter);
        const auto newPage = [&] {
            footer(painter, c, ++page, pages);
            pdf.newPage();
            cur.y = 0.0;
        };

        // Page 1: title, scenario, sources, reproducibility.
        painter.setFont(font(20.0, true));
        painter.setPen(QColor(0x1a, 0x3a, 0x5c));
        painter.drawText(QRectF(0, 0, kPageWidth, 34), Qt::AlignLeft | Qt::AlignVCenter, c.title);
        cur.y = 36;
        // The result first: the one line a commander reads before anything else.
        if (const QString line = headline(c).text; !line.isEmpty()) {
            cur.paragraph(line, 12.0, QColor(0x1a, 0x3a, 0x5c));
            cur.y += 2;
        }
        cur.paragraph(tr("Coordinated patrol routes for one shift, made with PatrolStudio on %1. For the commander: the map, the coverage "
                         "table and one route sheet per patrol; for the analyst: the data, the settings and the hashes to reproduce it.")
                          .arg(c.generated.toString(QStringLiteral("yyyy-MM-dd HH:mm 'UTC'"))),
                      9.5, QColor(0x40, 0x48, 0x52));
        cur.y += 4;
        cur.heading(tr("Scenario"), 13.0);
        cur.keyValues(scenarioRows(c), 170);
        cur.heading(tr("Data sources"), 13.0);
        for (const ReportSource &s : c.sources) {
            cur.subheading(sourceTitle(s));
            cur.paragraph(sourceWhere(s), 8.0, QColor(0x50, 0x5a, 0x66), 10);
            if (s.attribution.isEmpty())
                cur.paragraph(tr("No copyright or licence file beside the data."), 8.5, Qt::black, 10);
            else
                cur.paragraph(s.attribution.join(QLatin1Char('\n')) + QLatin1Char('\n')
                                  + tr("(from %1)").arg(QFileInfo(s.attributionFile).fileName()),
                              8.5, Qt::black, 10);
        }
        cur.y += 4;
        cur.heading(tr("Reproducibility"), 13.0);
        const Reproducibility &r = c.reproducibility;
        cur.keyValues({{tr("Product version"), tr("PatrolStudio %1 (Qt %2)").arg(r.productVersion, r.qtVersion)},
                       {tr("Seed"), QString::number(r.seed)},
                       {tr("Config hash"), QStringLiteral("sha256 %1").arg(r.configSha256)}},
                      120);
        // The labels' column is as wide as the longest label ("crimes: crimes.shp" and the like),
        // so that no file name is cut off; the hashes follow it.
        double labelWidth = 140.0;
        {
            const QFontMetricsF fm(font(8.0, true), painter.device());
            for (const DataHash &h : r.dataHashes)
                labelWidth = std::max(labelWidth, fm.horizontalAdvance(tr("%1: %2").arg(h.role, h.path.isEmpty() ? h.role : QFileInfo(h.path).fileName())) + 4.0);
            labelWidth = std::min(labelWidth, kPageWidth - 300.0);
        }
        for (const DataHash &h : r.dataHashes) {
            const QString name = h.path.isEmpty() ? h.role : QFileInfo(h.path).fileName();
            painter.setFont(font(8.0, true));
            painter.drawText(QRectF(4, cur.y, labelWidth, 13), Qt::AlignLeft | Qt::AlignVCenter, tr("%1: %2").arg(h.role, name));
            painter.setFont(monoFont(7.0));
            painter.drawText(QRectF(10 + labelWidth, cur.y, kPageWidth - 10 - labelWidth, 13), Qt::AlignLeft | Qt::AlignVCenter, h.sha256);
            cur.y += 13;
        }
        cur.y += 4;
        cur.paragraph(tr("The config hash is the sha256 of the canonical config (compact JSON, keys sorted) saved beside the HTML version "
                         "as config.json; the data hashes are the sha256 of the input files and of the cell table cells.jsonl."),
                      8.0, QColor(0x50, 0x5a, 0x66));
        newPage();

        // Page 2: zone map and grid statistics.
        cur.heading(tr("Zone map: %1").arg(c.zoneName));
        // As tall as the page allows beside the statistics (about 240 units under it): the legend
        // takes a band of the frame, so the height is what the zone keeps.
        const QRectF mapRect(0, cur.y, kPageWidth, std::min(690.0, kContentBottom - cur.y - 240.0));
        paintZoneMap(painter, mapRect);
        cur.y = mapRect.bottom() + 4;
        // The map is drawn in the studio's style, which may leave the crimes off over the grid.
        cur.paragraph((m_renderer.crimesDrawn()
                           ? tr("σ heat map of the %1 m cells (viridis: dark low, yellow high), streets, crimes and the zone outline.")
                           : tr("σ heat map of the %1 m cells (viridis: dark low, yellow high), streets and the zone outline."))
                              .arg(number(c.cellSize, 0)),
                      8.0, QColor(0x50, 0x5a, 0x66));
        cur.heading(tr("Grid statistics"), 13.0);
        {
            const auto rows = statisticsRows(c.statistics);
            const int half = static_cast<int>((rows.size() + 1) / 2);
            const double top = cur.y;
            const double colWidth = kPageWidth / 2 - 6;
            cur.keyValues(rows.mid(0, half), 180, 0, colWidth);
            const double leftBottom = cur.y;
            cur.y = top;
            cur.keyValues(rows.mid(half), 180, kPageWidth / 2 + 6, colWidth);
            cur.y = std::max(cur.y, leftBottom);
        }
        newPage();

        // Page 3: training curves.
        if (!m_curves.isEmpty()) {
            cur.heading(tr("Training curves"));
            cur.paragraph(runCaption(c), 8.5, QColor(0x50, 0x5a, 0x66));
            const QByteArray *plots[3] = {&m_curves.reward, &m_curves.losses, &m_curves.coverage};
            const QString titles[3] = {tr("Episode reward (mean, min–max band)"), tr("Policy and value loss, entropy, KL"),
                                       tr("Coverage W of the periodic evaluations (greedy dashed)")};
            const double plotHeight = std::floor((kContentBottom - cur.y - 3 * 24) / 3.0);
            for (int k = 0; k < 3; ++k) {
                cur.subheading(titles[k]);
                drawSvg(painter, *plots[k], QRectF(0, cur.y, kPageWidth, plotHeight));
                cur.y += plotHeight;
            }
            newPage();
        }

        // The coverage table: on pages of its own when long, else above the replay map.
        const std::vector<Column> columns = tableColumns(c.table);
        const int tableRows = static_cast<int>(c.table.rows().size());
        const auto drawTable = [&](int from, int to, bool continued) {
            cur.heading(continued ? tr("Coverage (continued)") : tr("Coverage"));
            cur.paragraph(tableCaption(), 8.5, QColor(0x40, 0x48, 0x52));
            cur.y += 4;
            cur.tableHeader(columns, kTableRowHeight);
            for (int i = from; i < to; ++i)
                cur.tableRow(columns, tableCells(c.table, i), kTableRowHeight, i % 2 == 1);
            cur.y += 10;
        };
        if (tableRows > kTableRowsBesideMap) {
            for (int p = 0; p * kTableRowsPerPage < tableRows; ++p) {
                drawTable(p * kTableRowsPerPage, std::min(tableRows, (p + 1) * kTableRowsPerPage), p > 0);
                newPage();
            }
        } else {
            drawTable(0, tableRows, false);
        }

        // How close to the best possible: above the replay map (which takes the height left) when
        // short, else on pages of its own.
        if (!c.bounds.empty()) {
            const std::vector<Column> boundCols = boundColumns();
            const auto boundRows = boundCells(c.bounds);
            const int count = static_cast<int>(boundRows.size());
            const bool ownPages = count > kBoundRowsBesideMap;
            for (int p = 0; p * kBoundRowsPerPage < count; ++p) {
                cur.heading(p == 0 ? tr("How close to the best possible") : tr("How close to the best possible (continued)"), 13.0);
                if (p == 0)
                    cur.paragraph(boundCaption(), 8.5, QColor(0x40, 0x48, 0x52));
                cur.y += 2;
                cur.tableHeader(boundCols, 16);
                for (int i = p * kBoundRowsPerPage; i < std::min(count, (p + 1) * kBoundRowsPerPage); ++i)
                    cur.tableRow(boundCols, boundRows[static_cast<size_t>(i)], 15, i % 2 == 1, 8.0);
                cur.y += 8;
                if (ownPages) {
                    if (cur.y > kContentBottom + 0.5)
                        throw PatrolError(QStringLiteral("report %1: the bound table overflows its page (layout error)").arg(path));
                    newPage();
                }
            }
        }
        // The replay map.
        cur.heading(tr("Replay map: %1 policy, episode %2").arg(c.episodePolicy).arg(c.episodeNumber + 1));
        cur.paragraph(tr("The %1 patrols' routes over the σ heat map, one colour each: a numbered dot at the start (%2), a ring on every "
                         "cell visited, a square at the end (%3). Outlined: the highest-σ cells.")
                          .arg(c.routeSheets.size())
                          .arg(ReportBuilder::clockText(c.shiftStart, 0), ReportBuilder::clockText(c.shiftStart, c.scenario.steps * c.minutesPerStep)),
                      8.5, QColor(0x40, 0x48, 0x52));
        const int legendLines = ceilDiv(static_cast<int>(c.routeSheets.size()), 4);
        const double replayHeight = std::min(640.0, kContentBottom - cur.y - legendLines * 16 - 12);
        const QRectF replayRect(0, cur.y, kPageWidth, replayHeight);
        paintReplayMap(painter, replayRect);
        cur.y = replayRect.bottom() + 8;
        painter.setFont(font(8.5));
        painter.setPen(Qt::black);
        for (size_t i = 0; i < c.routeSheets.size(); ++i) {
            const double x = (i % 4) * (kPageWidth / 4);
            const double y = cur.y + (i / 4) * 16;
            painter.fillRect(QRectF(x, y + 3, 18, 9), PatrolPalette::colour(static_cast<int>(i)));
            painter.drawText(QRectF(x + 24, y, kPageWidth / 4 - 26, 16), Qt::AlignLeft | Qt::AlignVCenter,
                             tr("Patrol %1: %2 cells").arg(c.routeSheets[i].patrol).arg(c.routeSheets[i].distinctCells));
        }
        if (!c.audits.empty() || !c.routeSheets.empty())
            newPage();

        // The audit: the table of the policies side by side, the Lorenz curves and the drift.
        if (!c.audits.empty()) {
            cur.heading(tr("Audit"));
            cur.paragraph(auditCaption(), 8.5, QColor(0x40, 0x48, 0x52));
            cur.y += 2;
            const std::vector<Column> auditCols = auditColumns(c.audits);
            cur.tableHeader(auditCols, 18);
            const std::vector<AuditTableRows::Row> rows = AuditTableRows::rows(hasFeedback(c.audits));
            for (size_t r = 0; r < rows.size(); ++r) {
                std::vector<Cell> cells{{rows[r].label, false}};
                for (const PolicyAudit &a : c.audits)
                    cells.push_back({rows[r].value(a), false});
                cur.tableRow(auditCols, cells, 15, r % 2 == 1, 8.0);
            }
            if (!c.audits.front().areas.empty()) // a page holds the policies' rows; the areas' are many
                cur.paragraph(tr("The shares of the %n area(s) are in the HTML version of this report.", nullptr, static_cast<int>(c.audits.front().areas.size())),
                              8.0, QColor(0x50, 0x5a, 0x66));
            const QByteArray lorenz = auditLorenzSvg(c.audits);
            const QByteArray drift = auditDriftSvg(c.audits);
            const double plotHeight = std::floor((kContentBottom - cur.y - 2 * 26) / (drift.isEmpty() ? 1.0 : 2.0));
            cur.subheading(tr("Lorenz curves of patrol time"));
            drawSvg(painter, lorenz, QRectF(0, cur.y, kPageWidth, std::min(plotHeight, 300.0)));
            cur.y += std::min(plotHeight, 300.0);
            if (!drift.isEmpty()) {
                cur.subheading(tr("Feedback loop: drift of the crime map (dashed: with the correction)"));
                drawSvg(painter, drift, QRectF(0, cur.y, kPageWidth, std::min(plotHeight, 260.0)));
                cur.y += std::min(plotHeight, 260.0);
            }
            if (!c.tradeOff.empty()) {
                newPage();
                cur.heading(tr("Trade-off: coverage against predictability"));
                cur.paragraph(tradeOffCaption(), 8.5, QColor(0x40, 0x48, 0x52));
                cur.y += 2;
                const std::vector<Column> cols = tradeOffColumns();
                cur.tableHeader(cols, 18);
                const std::vector<std::vector<Cell>> rows = tradeOffCells(c.tradeOff);
                for (size_t r = 0; r < rows.size(); ++r)
                    cur.tableRow(cols, rows[r], 15, r % 2 == 1, 8.0);
                cur.subheading(tr("Coverage W10 against positional predictability"));
                const double plotHeight = std::min(360.0, kContentBottom - cur.y);
                drawSvg(painter, tradeOffSvg(c.tradeOff), QRectF(0, cur.y, kPageWidth, plotHeight));
                cur.y += plotHeight;
            }
            if (!c.routeSheets.empty())
                newPage();
        }

        // One route sheet per patrol.
        const std::vector<Column> routeCols = routeColumns();
        for (size_t s = 0; s < c.routeSheets.size(); ++s) {
            const RouteSheet &sheet = c.routeSheets[s];
            const int rows = static_cast<int>(sheet.rows.size());
            const int sheetPages = std::max(1, ceilDiv(rows, kRouteRowsPerPage));
            for (int p = 0; p < sheetPages; ++p) {
                cur.heading(p == 0 ? tr("Route sheet: Patrol %1").arg(sheet.patrol) : tr("Route sheet: Patrol %1 (continued)").arg(sheet.patrol));
                painter.fillRect(QRectF(kPageWidth - 14, 2, 14, 14), PatrolPalette::colour(static_cast<int>(s)));
                cur.paragraph(routeSummary(c, sheet) + QLatin1Char(' ') + c.streetRule, 8.5, QColor(0x40, 0x48, 0x52));
                cur.y += 2;
                cur.tableHeader(routeCols, 18);
                for (int i = p * kRouteRowsPerPage; i < std::min(rows, (p + 1) * kRouteRowsPerPage); ++i)
                    cur.tableRow(routeCols, routeCells(sheet.rows[static_cast<size_t>(i)]), kRouteRowHeight, i % 2 == 1, 8.5);
                if (cur.y > kContentBottom + 0.5)
                    throw PatrolError(QStringLiteral("report %1: route sheet %2 overflows its page (layout error)").arg(path).arg(sheet.patrol));
                if (s + 1 < c.routeSheets.size() || p + 1 < sheetPages)
                    newPage();
            }
        }
        footer(painter, c, ++page, pages);
        painter.end();
    }
    if (page != pages)
        throw PatrolError(QStringLiteral("report %1: %2 pages written, %3 expected (layout error)").arg(path).arg(page).arg(pages));
    commitSaveFile(file, QStringLiteral("report %1: the file cannot be written").arg(path));
}

QString ReportWriter::filesFolder(const QString &htmlPath)
{
    const QFileInfo info(htmlPath);
    return info.absoluteDir().filePath(info.completeBaseName() + QStringLiteral("_files"));
}

QString ReportWriter::runCaption(const ReportContent &c)
{
    const QString dir = QDir::toNativeSeparators(c.runDir);
    if (!c.runStatus || *c.runStatus == RunStatus::Finished)
        return tr("%1 run %2").arg(c.runMethod, dir);
    const QString steps = QString::number(c.runEnvSteps), budget = QString::number(c.runBudget);
    switch (*c.runStatus) {
    case RunStatus::Canceled: return tr("%1 run %2, canceled: %3 of its %4 environment steps").arg(c.runMethod, dir, steps, budget);
    case RunStatus::Interrupted: return tr("%1 run %2, partial (interrupted): %3 of its %4 environment steps").arg(c.runMethod, dir, steps, budget);
    case RunStatus::Failed: return tr("%1 run %2, failed: %3 of its %4 environment steps").arg(c.runMethod, dir, steps, budget);
    case RunStatus::Running: return tr("%1 run %2, still training: %3 of its %4 environment steps").arg(c.runMethod, dir, steps, budget);
    case RunStatus::Finished: break;
    }
    return tr("%1 run %2").arg(c.runMethod, dir);
}

ReportWriter::Headline ReportWriter::headline(const ReportContent &content)
{
    const auto &rows = content.table.rows();
    const bool sameN = std::any_of(rows.begin(), rows.end(), [&](const ComparisonRow &r) { return r.agents == content.scenario.agents; });
    Headline h;
    std::optional<double> learned, greedy;
    for (const ComparisonRow &r : rows) {
        if (sameN && r.agents != content.scenario.agents)
            continue;
        const std::optional<double> w3 = ComparisonTable::printedValue(r, 0);
        if (!w3)
            continue;
        const bool isGreedy = r.method == QLatin1String("Greedy");
        std::optional<double> &best = isGreedy ? greedy : learned;
        if (!best || *w3 > *best) {
            best = w3;
            if (!isGreedy)
                h.method = r.method;
        }
    }
    if (learned)
        h.learned = qRound(*learned * 100.0);
    if (greedy)
        h.greedy = qRound(*greedy * 100.0);
    if (h.learned && h.greedy)
        h.text = tr("%1 covers %2 % of the top 3 % crime cells per shift; the greedy baseline %3 %.").arg(h.method).arg(*h.learned).arg(*h.greedy);
    else if (h.learned)
        h.text = tr("%1 covers %2 % of the top 3 % crime cells per shift.").arg(h.method).arg(*h.learned);
    else if (h.greedy)
        h.text = tr("The greedy baseline covers %1 % of the top 3 % crime cells per shift.").arg(*h.greedy);
    return h;
}

QString ReportWriter::html(const QString &folder) const
{
    const ReportContent &c = m_content;
    QString h;
    h += QStringLiteral("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n"
                        "<meta charset=\"UTF-8\"/>\n<title>%1</title>\n<style>\n"
                        "body { font-family: 'DejaVu Sans', Arial, sans-serif; font-size: 10pt; margin: 2em auto; max-width: 180mm; color: #111; }\n"
                        "h1, h2, h3 { color: #1a3a5c; } h2 { border-bottom: 1px solid #1a3a5c; margin-top: 2em; }\n"
                        "table { border-collapse: collapse; margin: 0.5em 0; } th { background: #1a3a5c; color: white; padding: 3px 8px; }\n"
                        "td { padding: 2px 8px; border-bottom: 1px solid #c8d0da; } tr:nth-child(even) td { background: #f1f4f8; }\n"
                        "td.num, th.num { text-align: right; } .note { color: #505a66; font-size: 8.5pt; } code, .hash { font-family: 'DejaVu Sans Mono', monospace; font-size: 8pt; }\n"
                        "img { max-width: 100%; border: 1px solid #909aa6; }\n"
                        "section.sheet { page-break-before: always; } .swatch { display: inline-block; width: 1.4em; height: 0.8em; margin-right: 0.4em; }\n"
                        "@page { size: A4 portrait; margin: 15mm; }\n</style>\n</head>\n<body>\n")
             .arg(esc(c.title));
    h += QStringLiteral("<h1>%1</h1>\n").arg(esc(c.title));
    if (const QString line = headline(c).text; !line.isEmpty())
        h += QStringLiteral("<p id=\"headline\"><strong>%1</strong></p>\n").arg(esc(line));
    h += QStringLiteral("<p class=\"note\">%1</p>\n")
             .arg(esc(tr("Made with PatrolStudio %1 on %2.").arg(c.reproducibility.productVersion, c.generated.toString(QStringLiteral("yyyy-MM-dd HH:mm 'UTC'")))));
    const auto keyValues = [&](const QList<QPair<QString, QString>> &rows, const QString &id) {
        QString t = QStringLiteral("<table id=\"%1\">\n").arg(id);
        for (const auto &[k, v] : rows)
            t += QStringLiteral("<tr><th scope=\"row\">%1</th><td>%2</td></tr>\n").arg(esc(k), esc(v));
        return t + QStringLiteral("</table>\n");
    };
    h += QStringLiteral("<h2 id=\"scenario\">%1</h2>\n").arg(esc(tr("Scenario"))) + keyValues(scenarioRows(c), QStringLiteral("scenario-table"));
    h += QStringLiteral("<h2 id=\"sources\">%1</h2>\n").arg(esc(tr("Data sources")));
    for (const ReportSource &s : c.sources) {
        h += QStringLiteral("<h3>%1</h3>\n<p class=\"note\"><code>%2</code></p>\n")
                 .arg(esc(sourceTitle(s)), esc(sourceWhere(s)));
        if (s.attribution.isEmpty()) {
            h += QStringLiteral("<p>%1</p>\n").arg(esc(tr("No copyright or licence file beside the data.")));
        } else {
            h += QStringLiteral("<p>");
            for (const QString &line : s.attribution)
                h += esc(line) + QStringLiteral("<br/>");
            h += QStringLiteral("<span class=\"note\">%1</span></p>\n").arg(esc(tr("(from %1)").arg(QFileInfo(s.attributionFile).fileName())));
        }
    }
    h += QStringLiteral("<h2 id=\"zone-map\">%1</h2>\n<p><img src=\"%2/zone-map.svg\" alt=\"%3\"/></p>\n")
             .arg(esc(tr("Zone map: %1").arg(c.zoneName)), esc(folder), esc(tr("Zone map with the σ heat map")));
    h += QStringLiteral("<h2 id=\"statistics\">%1</h2>\n").arg(esc(tr("Grid statistics"))) + keyValues(statisticsRows(c.statistics), QStringLiteral("statistics-table"));
    if (!m_curves.isEmpty()) {
        h += QStringLiteral("<h2 id=\"training\">%1</h2>\n<p class=\"note\">%2</p>\n")
                 .arg(esc(tr("Training curves")), esc(runCaption(c)));
        const QString titles[3] = {tr("Episode reward (mean, min–max band)"), tr("Policy and value loss, entropy, KL"),
                                   tr("Coverage W of the periodic evaluations (greedy dashed)")};
        const char *files[3] = {"training-reward.svg", "training-losses.svg", "training-coverage.svg"};
        for (int k = 0; k < 3; ++k)
            h += QStringLiteral("<h3>%1</h3>\n<p><img src=\"%2/%3\" alt=\"%1\"/></p>\n").arg(esc(titles[k]), esc(folder), QLatin1String(files[k]));
    }
    // The coverage table.
    h += QStringLiteral("<h2 id=\"coverage\">%1</h2>\n<p class=\"note\">%2</p>\n<table id=\"coverage-table\">\n<tr>").arg(esc(tr("Coverage")), esc(tableCaption()));
    const std::vector<Column> columns = tableColumns(c.table);
    for (const Column &col : columns)
        h += QStringLiteral("<th%1>%2</th>").arg(col.align & Qt::AlignRight ? QStringLiteral(" class=\"num\"") : QString(), esc(col.title));
    h += QStringLiteral("</tr>\n");
    for (int r = 0; r < static_cast<int>(c.table.rows().size()); ++r) {
        h += QStringLiteral("<tr>");
        const std::vector<Cell> cells = tableCells(c.table, r);
        for (size_t i = 0; i < cells.size(); ++i) {
            const QString text = cells[i].bold ? QStringLiteral("<strong>%1</strong>").arg(esc(cells[i].text)) : esc(cells[i].text);
            h += QStringLiteral("<td%1>%2</td>").arg(columns[i].align & Qt::AlignRight ? QStringLiteral(" class=\"num\"") : QString(), text);
        }
        h += QStringLiteral("</tr>\n");
    }
    h += QStringLiteral("</table>\n");
    if (!c.bounds.empty())
        h += boundHtml(c.bounds);
    // The replay map and its legend.
    h += QStringLiteral("<h2 id=\"replay\">%1</h2>\n<p><img src=\"%2/replay-map.svg\" alt=\"%3\"/></p>\n<p>")
             .arg(esc(tr("Replay map: %1 policy, episode %2").arg(c.episodePolicy).arg(c.episodeNumber + 1)), esc(folder), esc(tr("The patrols' routes over the heat map")));
    for (size_t i = 0; i < c.routeSheets.size(); ++i)
        h += QStringLiteral("<span class=\"swatch\" style=\"background: %1\"></span>%2 &#160; ")
                 .arg(PatrolPalette::colour(static_cast<int>(i)).name(), esc(tr("Patrol %1: %2 cells").arg(c.routeSheets[i].patrol).arg(c.routeSheets[i].distinctCells)));
    h += QStringLiteral("</p>\n");
    // The audit.
    if (!c.audits.empty()) {
        h += QStringLiteral("<h2 id=\"audit\">%1</h2>\n<p class=\"note\">%2</p>\n<table id=\"audit-table\">\n<tr>").arg(esc(tr("Audit")), esc(auditCaption()));
        const std::vector<Column> auditCols = auditColumns(c.audits);
        for (size_t i = 0; i < auditCols.size(); ++i)
            h += QStringLiteral("<th%1>%2</th>").arg(i > 0 ? QStringLiteral(" class=\"num\"") : QString(), esc(auditCols[i].title));
        h += QStringLiteral("</tr>\n");
        for (const AuditTableRows::Row &row : AuditTableRows::rows(hasFeedback(c.audits), c.audits.front().areas)) {
            h += QStringLiteral("<tr><th scope=\"row\" title=\"%1\">%2</th>").arg(esc(row.tooltip), esc(row.label));
            for (const PolicyAudit &a : c.audits)
                h += QStringLiteral("<td class=\"num\">%1</td>").arg(esc(row.value(a)));
            h += QStringLiteral("</tr>\n");
        }
        h += QStringLiteral("</table>\n");
        h += QStringLiteral("<h3>%1</h3>\n<p><img src=\"%2/audit-lorenz.svg\" alt=\"%1\"/></p>\n").arg(esc(tr("Lorenz curves of patrol time")), esc(folder));
        if (hasFeedback(c.audits))
            h += QStringLiteral("<h3>%1</h3>\n<p><img src=\"%2/audit-drift.svg\" alt=\"%1\"/></p>\n")
                     .arg(esc(tr("Feedback loop: drift of the crime map (dashed: with the correction)")), esc(folder));
        if (!c.tradeOff.empty()) {
            h += QStringLiteral("<h2 id=\"trade-off\">%1</h2>\n<p class=\"note\">%2</p>\n<table id=\"trade-off-table\">\n<tr>")
                     .arg(esc(tr("Trade-off: coverage against predictability")), esc(tradeOffCaption()));
            const std::vector<Column> cols = tradeOffColumns();
            for (const Column &col : cols)
                h += QStringLiteral("<th%1>%2</th>").arg(col.align & Qt::AlignRight ? QStringLiteral(" class=\"num\"") : QString(), esc(col.title));
            h += QStringLiteral("</tr>\n");
            for (const std::vector<Cell> &cells : tradeOffCells(c.tradeOff)) {
                h += QStringLiteral("<tr>");
                for (size_t i = 0; i < cells.size(); ++i)
                    h += QStringLiteral("<td%1>%2</td>").arg(cols[i].align & Qt::AlignRight ? QStringLiteral(" class=\"num\"") : QString(), esc(cells[i].text));
                h += QStringLiteral("</tr>\n");
            }
            h += QStringLiteral("</table>\n<h3>%1</h3>\n<p><img src=\"%2/trade-off.svg\" alt=\"%1\"/></p>\n")
                     .arg(esc(tr("Coverage W10 against positional predictability")), esc(folder));
        }
    }
    // Route sheets.
    const std::vector<Column> routeCols = routeColumns();
    for (const RouteSheet &sheet : c.routeSheets) {
        h += QStringLiteral("<section class=\"sheet\" id=\"patrol-%1\">\n<h2>%2</h2>\n<p class=\"note\">%3</p>\n<table class=\"route\">\n<tr>")
                 .arg(sheet.patrol)
                 .arg(esc(tr("Route sheet: Patrol %1").arg(sheet.patrol)), esc(routeSummary(c, sheet) + QLatin1Char(' ') + c.streetRule));
        for (const Column &col : routeCols)
            h += QStringLiteral("<th%1>%2</th>").arg(col.align & Qt::AlignRight ? QStringLiteral(" class=\"num\"") : QString(), esc(col.title));
        h += QStringLiteral("</tr>\n");
        for (const RouteSheetRow &row : sheet.rows) {
            h += QStringLiteral("<tr>");
            const std::vector<Cell> cells = routeCells(row);
            for (size_t i = 0; i < cells.size(); ++i)
                h += QStringLiteral("<td%1>%2</td>").arg(routeCols[i].align & Qt::AlignRight ? QStringLiteral(" class=\"num\"") : QString(), esc(cells[i].text));
            h += QStringLiteral("</tr>\n");
        }
        h += QStringLiteral("</table>\n</section>\n");
    }
    // Reproducibility.
    const Reproducibility &r = c.reproducibility;
    h += QStringLiteral("<h2 id=\"reproducibility\">%1</h2>\n").arg(esc(tr("Reproducibility")));
    h += QStringLiteral("<table id=\"reproducibility-table\">\n<tr><th scope=\"row\">%1</th><td>%2</td></tr>\n<tr><th scope=\"row\">%3</th><td id=\"seed\">%4</td></tr>\n"
                        "<tr><th scope=\"row\">%5</th><td class=\"hash\" id=\"config-hash\">sha256 %6</td></tr>\n")
             .arg(esc(tr("Product version")), esc(tr("PatrolStudio %1 (Qt %2)").arg(r.productVersion, r.qtVersion)), esc(tr("Seed")), QString::number(r.seed),
                  esc(tr("Config hash")), r.configSha256);
    for (const DataHash &d : r.dataHashes)
        h += QStringLiteral("<tr><th scope=\"row\">%1</th><td class=\"hash\">%2</td></tr>\n")
                 .arg(esc(tr("%1: %2").arg(d.role, d.path.isEmpty() ? d.role : QFileInfo(d.path).fileName())), d.sha256);
    h += QStringLiteral("</table>\n<p class=\"note\">%1</p>\n<pre id=\"config\"><code>%2</code></pre>\n")
             .arg(esc(tr("The config hash is the sha256 of this canonical config (compact JSON, keys sorted), also saved as %1/config.json.").arg(folder)),
                  esc(QString::fromUtf8(r.configJson)));
    h += QStringLiteral("</body>\n</html>\n");
    return h;
}

void ReportWriter::writeHtml(const QString &path, const QString &cellsJsonl) const
{
    PartialFolder files(filesFolder(path), QStringLiteral("report %1").arg(path));
    writeHtml(path, files, cellsJsonl);
}

void ReportWriter::writeHtml(const QString &path, PartialFolder &files, const QString &cellsJsonl) const
{
    const QString folder = files.target();
    const auto save = [&](const QString &file, const QByteArray &bytes) {
        writeFileAtomically(file, bytes, QStringLiteral("report %1: %2 cannot be written").arg(path, file));
    };
    const QDir dir(files.path());
    save(dir.filePath(QStringLiteral("zone-map.svg")), mapSvg(false, QSize(680, 600)));
    save(dir.filePath(QStringLiteral("replay-map.svg")), mapSvg(true, QSize(680, 600)));
    if (!m_curves.isEmpty()) {
        save(dir.filePath(QStringLiteral("training-reward.svg")), m_curves.reward);
        save(dir.filePath(QStringLiteral("training-losses.svg")), m_curves.losses);
        save(dir.filePath(QStringLiteral("training-coverage.svg")), m_curves.coverage);
    }
    if (!m_content.audits.empty()) {
        save(dir.filePath(QStringLiteral("audit-lorenz.svg")), auditLorenzSvg(m_content.audits));
        if (hasFeedback(m_content.audits))
            save(dir.filePath(QStringLiteral("audit-drift.svg")), auditDriftSvg(m_content.audits));
        if (!m_content.tradeOff.empty())
            save(dir.filePath(QStringLiteral("trade-off.svg")), tradeOffSvg(m_content.tradeOff));
    }
    save(dir.filePath(QStringLiteral("config.json")), m_content.reproducibility.configJson);
    if (!cellsJsonl.isEmpty() && QFileInfo(cellsJsonl).absoluteFilePath() != QFileInfo(dir.filePath(QStringLiteral("cells.jsonl"))).absoluteFilePath()) {
        QFile in(cellsJsonl);
        if (!in.open(QIODevice::ReadOnly))
            throw PatrolError(QStringLiteral("report %1: %2 cannot be read").arg(path, cellsJsonl));
        save(dir.filePath(QStringLiteral("cells.jsonl")), in.readAll());
    }
    const QByteArray page = html(QFileInfo(folder).fileName()).toUtf8();
    files.commit();
    save(path, page);
}

ReportCurves ReportWriter::renderCurves(const TrainingCurves &c, int width, int height)
{
    ReportCurves out;
    if (c.steps.isEmpty())
        return out;
    const QColor blue(0x1f, 0x77, 0xb4), orange(0xff, 0x7f, 0x0e), green(0x2c, 0xa0, 0x2c), red(0xd6, 0x27, 0x28), purple(0x94, 0x67, 0xbd);

    ReportChart reward;
    reward.xLabel = tr("env steps");
    reward.yLabel = tr("episode reward");
    reward.bands.push_back({tr("min–max"), c.steps, c.rewardMin, c.rewardMax, QColor(0x1f, 0x77, 0xb4, 50)});
    reward.series.push_back({tr("mean"), c.steps, c.rewardMean, blue});
    out.reward = reward.toSvg(width, height, kDpi);

    ReportChart losses;
    losses.xLabel = tr("env steps");
    losses.yLabel = tr("loss, entropy, KL");
    losses.y2Label = tr("value loss");
    losses.series.push_back({tr("policy loss"), c.steps, c.policyLoss, blue});
    losses.series.push_back({tr("value loss"), c.steps, c.valueLoss, orange, Qt::SolidLine, true});
    losses.series.push_back({tr("entropy"), c.steps, c.entropy, green});
    losses.series.push_back({tr("KL"), c.steps, c.kl, red});
    out.losses = losses.toSvg(width, height, kDpi);

    ReportChart coverage;
    coverage.xLabel = tr("env steps");
    coverage.yLabel = tr("coverage W");
    const QColor colours[4]{blue, orange, green, purple};
    const QVector<double> *w[4]{&c.w3, &c.w5, &c.w10, &c.w20};
    const double last = c.steps.last();
    for (int i = 0; i < 4; ++i)
        coverage.series.push_back({ComparisonTable::columnName(i), c.evalSteps, *w[i], colours[i]});
    for (int i = 0; i < 4; ++i) {
        ChartSeries greedy{tr("%1 greedy").arg(ComparisonTable::columnName(i)), {}, {}, colours[i], Qt::DashLine};
        if (std::isfinite(c.baselineW[i])) {
            greedy.x = {0.0, last};
            greedy.y = {c.baselineW[i], c.baselineW[i]};
        }
        coverage.series.push_back(greedy);
    }
    coverage.xRange = std::make_pair(0.0, std::max(last, 1.0));
    coverage.yRange = std::make_pair(0.0, 1.05);
    out.coverage = coverage.toSvg(width, height, kDpi);
    return out;
}

QByteArray ReportWriter::auditLorenzSvg(const std::vector<PolicyAudit> &audits, int width, int height)
{
    if (audits.empty())
        return {};
    ReportChart chart;
    chart.xLabel = tr("share of the cells, least patrolled first");
    chart.yLabel = tr("share of patrol time");
    chart.xRange = std::make_pair(0.0, 1.0);
    chart.yRange = std::make_pair(0.0, 1.0);
    chart.series.push_back({tr("equal time on every cell"), {0.0, 1.0}, {0.0, 1.0}, QColor(0x99, 0x99, 0x99), Qt::DashLine});
    for (size_t k = 0; k < audits.size(); ++k) {
        ChartSeries s{tr("%1 (Gini %2)").arg(audits[k].name, AuditTableRows::value(audits[k].gini)), {}, {}, auditColour(k, audits.size())};
        for (const LorenzPoint &p : audits[k].lorenz) {
            s.x << p.cellShare;
            s.y << p.timeShare;
        }
        chart.series.push_back(std::move(s));
    }
    return chart.toSvg(width, height, kDpi);
}

QByteArray ReportWriter::auditDriftSvg(const std::vector<PolicyAudit> &audits, int width, int height)
{
    if (!hasFeedback(audits))
        return {};
    ReportChart chart;
    chart.xLabel = tr("round");
    chart.yLabel = tr("drift from the true crime map");
    for (size_t k = 0; k < audits.size(); ++k) {
        if (!audits[k].feedback)
            continue;
        const auto add = [&](const std::vector<double> &drift, const QString &name, Qt::PenStyle style) {
            ChartSeries s{name, {}, {}, auditColour(k, audits.size()), style};
            for (size_t r = 0; r < drift.size(); ++r) {
                s.x << static_cast<double>(r);
                s.y << drift[r];
            }
            chart.series.push_back(std::move(s));
        };
        add(audits[k].feedback->drift, audits[k].name, Qt::SolidLine);
        add(audits[k].feedback->driftCorrected, tr("%1, corrected").arg(audits[k].name), Qt::DashLine);
    }
    return chart.toSvg(width, height, kDpi);
}

QByteArray ReportWriter::tradeOffSvg(const std::vector<TradeOffPoint> &points, int psiIndex, int width, int height)
{
    if (points.empty())
        return {};
    const size_t k = static_cast<size_t>(psiIndex);
    ReportChart chart;
    chart.xLabel = tr("Positional predictability (1 = fully predictable)");
    chart.yLabel = tr("Coverage W%1").arg(CoverageMetrics::kPsi[k]);
    chart.xRange = std::make_pair(0.0, 1.05);
    chart.yRange = std::make_pair(0.0, 1.05);
    // A dot per policy (no line); the randomised planner's targets joined, in their order.
    const size_t singles = static_cast<size_t>(std::count_if(points.begin(), points.end(), [](const TradeOffPoint &p) { return !p.target; }));
    ChartSeries curve{QString(), {}, {}, QColor(200, 80, 30)};
    curve.markers = true;
    QStringList targets;
    size_t single = 0;
    for (const TradeOffPoint &p : points) {
        if (p.target) {
            targets << QString::number(std::lround(100.0 * *p.target));
            if (p.w[k]) {
                curve.x << p.predictability;
                curve.y << *p.w[k];
            }
            continue;
        }
        ChartSeries dot{p.policy, {}, {}, auditColour(single++, singles), Qt::NoPen};
        dot.markers = true;
        if (p.w[k]) {
            dot.x << p.predictability;
            dot.y << *p.w[k];
        }
        chart.series.push_back(std::move(dot));
    }
    if (!targets.isEmpty()) {
        curve.name = targets.size() == 1 ? tr("Randomised planner, target %1 %").arg(targets.front())
                                         : tr("Randomised planner, targets %1–%2 %").arg(targets.front(), targets.back());
        chart.series.push_back(std::move(curve));
    }
    return chart.toSvg(width, height, kDpi);
}

} // namespace patrol::studio
