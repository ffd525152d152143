#include "ScenarioDock.h"

#include "CrimeFilterPanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace patrol::studio {

ScenarioDock::ScenarioDock(QWidget *parent)
    : QDockWidget(tr("Scenario"), parent)
{
    setObjectName(QStringLiteral("ScenarioDock"));
    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);
    auto *form = new QFormLayout;
    m_zone = new QComboBox(content);
    form->addRow(tr("&Zone:"), m_zone);
    m_cellSize = new QDoubleSpinBox(content);
    m_cellSize->setRange(5.0, 1000.0);
    m_cellSize->setDecimals(1);
    m_cellSize->setSuffix(tr(" m"));
    m_cellSize->setToolTip(tr("Side s of a grid cell, 5 to 1000 m"));
    form->addRow(tr("&Cell size:"), m_cellSize);
    m_snap = new QDoubleSpinBox(content);
    m_snap->setRange(0.0, 1000.0);
    m_snap->setDecimals(1);
    m_snap->setSuffix(tr(" m"));
    m_snap->setToolTip(tr("Crimes farther than D from every street are dropped; 0 counts the raw points"));
    form->addRow(tr("&Snap distance:"), m_snap);
    m_steps = new QSpinBox(content);
    m_steps->setRange(1, 100000);
    m_steps->setToolTip(tr("Shift length T: the steps of one patrol episode"));
    form->addRow(tr("S&teps:"), m_steps);
    layout->addLayout(form);
    auto *filterBox = new QGroupBox(tr("Crime filter"), content);
    auto *filterLayout = new QVBoxLayout(filterBox);
    m_filter = new CrimeFilterPanel(filterBox);
    filterLayout->addWidget(m_filter);
    layout->addWidget(filterBox);
    m_build = new QPushButton(tr("&Build grid"), content);
    layout->addWidget(m_build);
    layout->addStretch();
    setWidget(content);
    setParameters(GridParameters());

    const auto changed = [this] {
        if (!m_syncing)
            Q_EMIT parametersChanged();
    };
    connect(m_cellSize, &QDoubleSpinBox::valueChanged, this, changed);
    connect(m_snap, &QDoubleSpinBox::valueChanged, this, changed);
    connect(m_steps, &QSpinBox::valueChanged, this, changed);
    connect(m_zone, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (!m_syncing)
            Q_EMIT selectedZoneChanged(index);
    });
    connect(m_build, &QPushButton::clicked, this, &ScenarioDock::buildRequested);
}

GridParameters ScenarioDock::parameters() const
{
    GridParameters p;
    p.cellSize = m_cellSize->value();
    p.snapDistance = m_snap->value();
    p.steps = m_steps->value();
    return p;
}

void ScenarioDock::setParameters(const GridParameters &parameters)
{
    m_syncing = true;
    m_cellSize->setValue(parameters.cellSize);
    m_snap->setValue(parameters.snapDistance);
    m_steps->setValue(parameters.steps);
    m_syncing = false;
}

int ScenarioDock::selectedZone() const
{
    return m_zone->currentIndex();
}

} // namespace patrol::studio
