#include "LayersDock.h"

#include "FileDialogFolder.h"
#include "FlowLayout.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QVBoxLayout>

#include <utility>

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

    auto *backgroundTitle = new QLabel(tr("<b>Background layers</b>"), content);
    backgroundTitle->setToolTip(tr("Rasters are drawn under the heat map, vector layers over it"));
    backgroundTitle->setWordWrap(true);
    layout->addWidget(backgroundTitle);
    m_backgroundList = new QListWidget(content);
    m_backgroundList->setMaximumHeight(84);
    m_backgroundList->setToolTip(tr("Rasters (GeoTIFF, MBTiles, GeoPackage tiles) and tile services, drawn under the heat map, and extra vector layers (schools, pumps), drawn over it; the top row is drawn on top"));
    layout->addWidget(m_backgroundList);
    auto *buttons = new FlowLayout; // wraps in a narrow dock (1366 × 768, Spanish labels)
    auto *add = new QPushButton(tr("A&dd…"), content);
    add->setToolTip(tr("Add a raster or vector file as a background layer"));
    auto *addTiles = new QPushButton(tr("&Tiles…"), content);
    addTiles->setToolTip(tr("Add an XYZ tile service ({z}/{x}/{y} URL) or a GDAL WMS connection (needs a network connection)"));
    m_removeBackground = new QPushButton(tr("Remove"), content);
    m_raiseBackground = new QPushButton(content);
    m_raiseBackground->setIcon(style()->standardIcon(QStyle::SP_ArrowUp));
    m_raiseBackground->setToolTip(tr("Draw the selected background layer higher"));
    m_raiseBackground->setAccessibleName(tr("Move up"));
    m_lowerBackground = new QPushButton(content);
    m_lowerBackground->setIcon(style()->standardIcon(QStyle::SP_ArrowDown));
    m_lowerBackground->setToolTip(tr("Draw the selected background layer lower"));
    m_lowerBackground->setAccessibleName(tr("Move down"));
    for (QPushButton *b : {add, addTiles, m_removeBackground, m_raiseBackground, m_lowerBackground})
        buttons->addWidget(b);
    layout->addLayout(buttons);
    auto *backgroundForm = new QFormLayout;
    backgroundForm->setRowWrapPolicy(QFormLayout::WrapLongRows);
    m_backgroundOpacity = new QSlider(Qt::Horizontal, content);
    m_backgroundOpacity->setRange(0, 100);
    m_backgroundOpacity->setToolTip(tr("Opacity of the selected background layer"));
    m_backgroundColour = new QPushButton(tr("Colour…"), content);
    m_backgroundColour->setToolTip(tr("Colour of the selected vector layer's features"));
    backgroundForm->addRow(tr("Op&acity:"), m_backgroundOpacity);
    backgroundForm->addRow(tr("Features:"), m_backgroundColour);
    layout->addLayout(backgroundForm);
    layout->addStretch();
    setWidget(content);

    connect(add, &QPushButton::clicked, this, &LayersDock::askBackground);
    connect(addTiles, &QPushButton::clicked, this, &LayersDock::askTileService);
    connect(m_backgroundColour, &QPushButton::clicked, this, &LayersDock::askBackgroundColour);
    connect(m_backgroundList, &QListWidget::currentRowChanged, this, [this] { syncBackgroundControls(); });
    connect(m_backgroundList, &QListWidget::itemChanged, this, [this](QListWidgetItem *item) {
        if (m_syncing)
            return;
        const int index = item->data(Qt::UserRole).toInt();
        std::vector<BackgroundSource> sources = m_backgroundSources;
        sources[size_t(index)].visible = item->checkState() == Qt::Checked;
        editBackgrounds(std::move(sources), index);
    });
    connect(m_backgroundOpacity, &QSlider::valueChanged, this, [this](int value) {
        const int index = selectedBackground();
        if (m_syncing || index < 0)
            return;
        std::vector<BackgroundSource> sources = m_backgroundSources;
        sources[size_t(index)].opacity = value / 100.0;
        editBackgrounds(std::move(sources), index);
    });
    connect(m_removeBackground, &QPushButton::clicked, this, [this] {
        const int index = selectedBackground();
        if (index < 0)
            return;
        std::vector<BackgroundSource> sources = m_backgroundSources;
        sources.erase(sources.begin() + index);
        editBackgrounds(std::move(sources), std::min(index, int(sources.size()) - 1));
    });
    // The list shows the top layer first, so "up" is a later place in the drawing order.
    connect(m_raiseBackground, &QPushButton::clicked, this, [this] {
        const int index = selectedBackground();
        if (index < 0 || index + 1 >= int(m_backgroundSources.size()))
            return;
        std::vector<BackgroundSource> sources = m_backgroundSources;
        std::swap(sources[size_t(index)], sources[size_t(index) + 1]);
        editBackgrounds(std::move(sources), index + 1);
    });
    connect(m_lowerBackground, &QPushButton::clicked, this, [this] {
        const int index = selectedBackground();
        if (index <= 0)
            return;
        std::vector<BackgroundSource> sources = m_backgroundSources;
        std::swap(sources[size_t(index)], sources[size_t(index) - 1]);
        editBackgrounds(std::move(sources), index - 1);
    });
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

void LayersDock::setBackgrounds(const std::vector<MapBackground> &backgrounds)
{
    const int selected = selectedBackground();
    ++m_backgroundsShown;
    m_syncing = true;
    m_backgroundSources.clear();
    m_backgroundList->clear();
    for (const MapBackground &b : backgrounds)
        m_backgroundSources.push_back(b.source);
    for (int index = int(backgrounds.size()) - 1; index >= 0; --index) {
        const MapBackground &b = backgrounds[size_t(index)];
        auto *item = new QListWidgetItem(b.source.displayName(), m_backgroundList);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
        item->setCheckState(b.source.visible ? Qt::Checked : Qt::Unchecked);
        item->setData(Qt::UserRole, index);
        QString tip = b.source.path;
        if (!b.error.isEmpty()) {
            item->setIcon(style()->standardIcon(QStyle::SP_MessageBoxWarning));
            tip += QLatin1Char('\n') + b.error;
        } else if (b.layer) {
            tip += QLatin1Char('\n') + b.layer->description;
        } else {
            tip += QLatin1Char('\n') + tr("Reading…");
        }
        item->setToolTip(tip);
    }
    m_syncing = false;
    // The selection stays on its layer; with none yet, the top layer is selected, so the opacity
    // slider shows a layer's value rather than an idle 0.
    const int keep = selected >= 0 ? std::min(selected, int(m_backgroundSources.size()) - 1) : int(m_backgroundSources.size()) - 1;
    if (keep >= 0)
        m_backgroundList->setCurrentRow(int(m_backgroundSources.size()) - 1 - keep);
    syncBackgroundControls();
}

int LayersDock::selectedBackground() const
{
    const QListWidgetItem *item = m_backgroundList->currentItem();
    return item ? item->data(Qt::UserRole).toInt() : -1;
}

void LayersDock::syncBackgroundControls()
{
    const int index = selectedBackground();
    // Also called while setBackgrounds fills the list (the current row moves): it keeps the guard.
    const bool wasSyncing = std::exchange(m_syncing, true);
    m_removeBackground->setEnabled(index >= 0);
    m_raiseBackground->setEnabled(index >= 0 && index + 1 < int(m_backgroundSources.size()));
    m_lowerBackground->setEnabled(index > 0);
    m_backgroundOpacity->setEnabled(index >= 0);
    m_backgroundColour->setEnabled(index >= 0);
    if (index >= 0)
        m_backgroundOpacity->setValue(qRound(m_backgroundSources[size_t(index)].opacity * 100.0));
    m_syncing = wasSyncing;
}

void LayersDock::editBackgrounds(std::vector<BackgroundSource> sources, int selected)
{
    // No edit (the same colour chosen again): the rows keep what was read.
    if (sources == m_backgroundSources)
        return;
    m_backgroundSources = sources;
    const int shownBefore = m_backgroundsShown;
    Q_EMIT backgroundsEdited(sources);
    // The session answers with setBackgrounds at once; a dock on its own shows the sources as they are.
    if (m_backgroundsShown == shownBefore) {
        std::vector<MapBackground> shown;
        for (const BackgroundSource &s : sources)
            shown.push_back({s, nullptr, {}});
        setBackgrounds(shown);
    }
    if (selected >= 0 && selected < int(m_backgroundSources.size()))
        m_backgroundList->setCurrentRow(int(m_backgroundSources.size()) - 1 - selected);
    syncBackgroundControls();
}

void LayersDock::addBackground(const QString &path, const QString &layer)
{
    BackgroundSource source;
    source.path = path;
    source.layer = layer;
    std::vector<BackgroundSource> sources = m_backgroundSources;
    sources.push_back(source);
    editBackgrounds(std::move(sources), int(m_backgroundSources.size()));
}

void LayersDock::addTileService(const QString &url)
{
    addBackground(BackgroundSource::tileServicePath(url));
}

void LayersDock::askBackground()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Add Background Layer"), FileDialogFolder::start(QStringLiteral("background")),
                                                      tr("Map files (*.tif *.tiff *.mbtiles *.gpkg *.jp2 *.vrt *.xml *.shp *.geojson *.json *.kml *.gml *.osm *.bz2);;All files (*)"));
    if (path.isEmpty())
        return;
    FileDialogFolder::remember(QStringLiteral("background"), path);
    addBackground(path);
}

void LayersDock::askTileService()
{
    bool ok = false;
    const QString url = QInputDialog::getText(this, tr("Add Tile Service"),
                                              tr("An XYZ tile URL with {z}, {x} and {y}, for example\nhttps://tile.openstreetmap.org/{z}/{x}/{y}.png,\n"
                                                 "or a GDAL connection (\"WMS:https://…\"). Tiles are fetched over the network."),
                                              QLineEdit::Normal, QString(), &ok);
    if (!ok || url.trimmed().isEmpty())
        return;
    addTileService(url);
}

void LayersDock::askBackgroundColour()
{
    const int index = selectedBackground();
    if (index < 0)
        return;
    const QColor colour = QColorDialog::getColor(QColor(m_backgroundSources[size_t(index)].colour), this, tr("Feature Colour"));
    if (!colour.isValid())
        return;
    std::vector<BackgroundSource> sources = m_backgroundSources;
    sources[size_t(index)].colour = colour.name();
    editBackgrounds(std::move(sources), index);
}

} // namespace patrol::studio
