#include "LayersDock.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

namespace patrol::studio {

namespace {
QString layerTitle(MapLayer layer)
{
    switch (layer) {
    case MapLayer::HeatMap: return LayersDock::tr("Heat map (σ)");
    case MapLayer::Streets: return LayersDock::tr("Streets");
    case MapLayer::Edges: return LayersDock::tr("Graph edges");
    case MapLayer::Crimes: return LayersDock::tr("Crimes");
    case MapLayer::TopCells: return LayersDock::tr("Top-ψ cells");
    case MapLayer::Zones: return LayersDock::tr("Zones");
    case MapLayer::Dosage: return LayersDock::tr("Dosage (patrol share / crime share)");
    case MapLayer::Exposure: return LayersDock::tr("Observer exposure");
    }
    return {};
}
} // namespace

int LayersDock::rowOf(MapLayer layer)
{
    return mapLayerCount - 1 - static_cast<int>(layer);
}

LayersDock::LayersDock(QWidget *parent)
    : QDockWidget(tr("Layers"), parent)
{
    setObjectName(QStringLiteral("LayersDock"));
    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);
    m_list = new QListWidget(content);
    for (int row = 0; row < mapLayerCount; ++row) {
        const auto layer = static_cast<MapLayer>(mapLayerCount - 1 - row);
        auto *item = new QListWidgetItem(layerTitle(layer), m_list);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
        item->setData(Qt::UserRole, static_cast<int>(layer));
    }
    layout->addWidget(m_list);
    auto *form = new QFormLayout;
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // long labels (Spanish) must not widen the dock
    m_opacity = new QSlider(Qt::Horizontal, content);
    m_opacity->setRange(0, 100);
    m_opacity->setToolTip(tr("Opacity of the selected layer"));
    form->addRow(tr("&Opacity:"), m_opacity);
    m_logScale = new QCheckBox(tr("&Log scale"), content);
    m_logScale->setToolTip(tr("Colour the heat map by log(1 + σ)"));
    form->addRow(tr("Heat map:"), m_logScale);
    m_crimesOverGrid = new QCheckBox(tr("Show over the &grid"), content);
    m_crimesOverGrid->setToolTip(tr("Draw the crime points on top of a built grid as well (they are always shown before)"));
    form->addRow(tr("Crimes:"), m_crimesOverGrid);
    m_topPsi = new QSpinBox(content);
    m_topPsi->setRange(1, 100000);
    m_topPsi->setToolTip(tr("How many cells of highest σ the top-ψ layer outlines"));
    form->addRow(tr("Top &ψ:"), m_topPsi);
    layout->addLayout(form);
    setWidget(content);
    m_list->setCurrentRow(rowOf(MapLayer::HeatMap));

    connect(m_list, &QListWidget::itemChanged, this, [this](QListWidgetItem *item) {
        if (m_syncing)
            return;
        m_style.layer(static_cast<MapLayer>(item->data(Qt::UserRole).toInt())).visible = item->checkState() == Qt::Checked;
        emitChange();
    });
    connect(m_list, &QListWidget::currentRowChanged, this, [this] { syncControls(); });
    connect(m_opacity, &QSlider::valueChanged, this, [this](int value) {
        if (m_syncing)
            return;
        m_style.layer(selectedLayer()).opacity = value / 100.0;
        emitChange();
    });
    connect(m_logScale, &QCheckBox::toggled, this, [this](bool on) {
        if (m_syncing)
            return;
        m_style.logScale = on;
        emitChange();
    });
    connect(m_crimesOverGrid, &QCheckBox::toggled, this, [this](bool on) {
        if (m_syncing)
            return;
        m_style.crimesOverGrid = on;
        emitChange();
    });
    connect(m_topPsi, &QSpinBox::valueChanged, this, [this](int value) {
        if (m_syncing)
            return;
        m_style.topPsi = value;
        emitChange();
    });
    syncControls();
}

MapLayer LayersDock::selectedLayer() const
{
    const QListWidgetItem *item = m_list->currentItem();
    return item ? static_cast<MapLayer>(item->data(Qt::UserRole).toInt()) : MapLayer::HeatMap;
}

void LayersDock::setMapStyle(const MapStyle &style)
{
    m_style = style;
    syncControls();
}

void LayersDock::syncControls()
{
    m_syncing = true;
    for (int row = 0; row < m_list->count(); ++row) {
        QListWidgetItem *item = m_list->item(row);
        item->setCheckState(m_style.layer(static_cast<MapLayer>(item->data(Qt::UserRole).toInt())).visible ? Qt::Checked : Qt::Unchecked);
    }
    m_opacity->setValue(qRound(m_style.layer(selectedLayer()).opacity * 100.0));
    m_logScale->setChecked(m_style.logScale);
    m_crimesOverGrid->setChecked(m_style.crimesOverGrid);
    m_topPsi->setValue(m_style.topPsi);
    m_syncing = false;
}

void LayersDock::emitChange()
{
    Q_EMIT mapStyleChanged(m_style);
}

} // namespace patrol::studio
