#include "StudioStatusBar.h"

#include "GridBuildTask.h"
#include "MapView.h"
#include "StudioSession.h"
#include "grid/PointTransformer.h"

#include <QAction>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QToolButton>

#include <cmath>

namespace patrol::studio {

StudioStatusBar::StudioStatusBar(StudioSession *session, MapView *map, QAction *cancelBuild, QWidget *parent)
    : QStatusBar(parent), m_session(session), m_map(map), m_cancelBuild(cancelBuild)
{
    setObjectName(QStringLiteral("StudioStatusBar"));
    m_statsLabel = new QLabel(this);
    m_statsLabel->setObjectName(QStringLiteral("statisticsLabel"));
    addWidget(m_statsLabel, 1);
    m_cursorLabel = new QLabel(this);
    m_cursorLabel->setObjectName(QStringLiteral("cursorLabel"));
    // Wide enough for the longest position, so the labels right of it do not jump as it changes.
    m_cursorLabel->setMinimumWidth(m_cursorLabel->fontMetrics().horizontalAdvance(QStringLiteral("E 000000.0  N 0000000.0 m  ·  000.000000°W 00.000000°N")));
    addPermanentWidget(m_cursorLabel);
    m_scaleLabel = new QLabel(this);
    m_scaleLabel->setObjectName(QStringLiteral("scaleLabel"));
    addPermanentWidget(m_scaleLabel);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 100);
    m_progress->setMaximumWidth(160);
    m_progress->hide();
    addPermanentWidget(m_progress);
    m_cancel = new QToolButton(this);
    m_cancel->setDefaultAction(m_cancelBuild);
    m_cancel->setToolButtonStyle(Qt::ToolButtonTextOnly);
    m_cancel->hide();
    addPermanentWidget(m_cancel);

    connect(session, &StudioSession::statusMessage, this, [this](const QString &text, int timeoutMs) {
        if (text.isEmpty())
            clearMessage();
        else
            showMessage(text, timeoutMs);
    });
    connect(session, &StudioSession::projectChanged, m_statsLabel, &QLabel::clear);
    connect(session, &StudioSession::gridChanged, this, &StudioStatusBar::showGrid);
    GridBuildTask *task = session->buildTask();
    connect(task, &GridBuildTask::started, this, [this] { setBusy(true); });
    connect(task, &GridBuildTask::progressChanged, this, [this](double p) { m_progress->setValue(qRound(p)); });
    connect(task, &GridBuildTask::finished, this, [this] { setBusy(false); });
    connect(task, &GridBuildTask::failed, this, [this] { setBusy(false); });
    connect(task, &GridBuildTask::canceled, this, [this] {
        setBusy(false);
        showMessage(tr("Grid build canceled"), 5000);
    });
    connect(map, &MapView::cursorMoved, this, &StudioStatusBar::showCursor);
    connect(map, &MapView::cursorLeft, m_cursorLabel, &QLabel::clear);
    connect(map, &MapView::viewportChanged, this, &StudioStatusBar::updateScale);
}

void StudioStatusBar::showGrid(const std::shared_ptr<const GridBuildResult> &result)
{
    clearMessage();
    if (result->cells.size() == 0) {
        // A preview of the data: no grid statistics yet.
        m_statsLabel->setText(tr("%n street(s), %1 crimes — draw a zone (Ctrl+D), then build the grid (Ctrl+B)", nullptr,
                                 static_cast<int>(result->streets.size()))
                                  .arg(result->crimes.size()));
    } else {
        m_statsLabel->setText(statisticsText());
    }
    for (const QString &w : result->warnings)
        showMessage(w, 10000);
}

QString StudioStatusBar::statisticsText() const
{
    const std::shared_ptr<const GridBuildResult> result = m_session->result();
    if (!result)
        return {};
    const GridStatistics &s = result->statistics;
    return tr("M %1 · zone nodes %2 · aux %3 · edges %4 · %5 km² · crimes kept %6, dropped %7")
        .arg(s.keptNodes)
        .arg(s.zoneNodes)
        .arg(s.auxiliaryNodes)
        .arg(s.edges)
        .arg(QLocale().toString(s.zoneAreaKm2, 'f', 2))
        .arg(s.crimesKept)
        .arg(s.crimesDroppedTooFar + s.crimesDroppedOutsideKept);
}

QString StudioStatusBar::cursorText() const
{
    return m_cursorLabel->text();
}

void StudioStatusBar::showCursor(QPointF world)
{
    QString text = tr("E %1  N %2 m").arg(world.x(), 0, 'f', 1).arg(world.y(), 0, 'f', 1);
    if (const PointTransformer *toLonLat = m_session->toLonLat()) {
        if (const auto ll = toLonLat->transform(world)) {
            const auto hemi = [](double v, QChar pos, QChar neg) {
                return QStringLiteral("%1°%2").arg(std::abs(v), 0, 'f', 6).arg(v < 0 ? neg : pos);
            };
            text += QStringLiteral("  ·  ") + hemi(ll->x(), QLatin1Char('E'), QLatin1Char('W')) + QLatin1Char(' ')
                    + hemi(ll->y(), QLatin1Char('N'), QLatin1Char('S'));
        }
    }
    m_cursorLabel->setText(text);
}

void StudioStatusBar::updateScale()
{
    const double n = m_map->viewport().scaleDenominator(m_map->logicalDpiX());
    m_scaleLabel->setText(tr("1 : %1").arg(QLocale().toString(qRound64(n))));
}

void StudioStatusBar::setBusy(bool busy)
{
    m_progress->setValue(0);
    m_progress->setVisible(busy);
    m_cancel->setVisible(busy);
    m_cancelBuild->setEnabled(busy);
}

} // namespace patrol::studio
