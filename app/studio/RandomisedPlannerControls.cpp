#include "RandomisedPlannerControls.h"

#include "FlowLayout.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>

namespace patrol::studio {

RandomisedPlannerControls::RandomisedPlannerControls(const QString &objectPrefix, const QString &checkToolTip, const QString &targetLabel,
                                                     QWidget *parent)
    : QWidget(parent)
{
    auto *row = new FlowLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    m_check = new QCheckBox(tr("Randomised planner"), this);
    m_check->setObjectName(objectPrefix + QStringLiteral("Randomised"));
    m_check->setToolTip(checkToolTip);
    m_target = new QDoubleSpinBox(this);
    m_target->setObjectName(objectPrefix + QStringLiteral("Target"));
    m_target->setRange(0.5, 1.0);
    m_target->setSingleStep(0.05);
    m_target->setDecimals(2);
    m_target->setValue(0.95);
    m_target->setToolTip(tr("Target coverage: the share of the best possible coverage (the planner's bound) "
                            "that the mix must keep on average"));
    auto *label = new QLabel(targetLabel, this);
    label->setBuddy(m_target);
    row->addWidget(m_check);
    row->addWidget(label);
    row->addWidget(m_target);
}

RandomisedPlanConfig RandomisedPlannerControls::studioConfig()
{
    RandomisedPlanConfig config;
    config.poolSeconds = 20.0;
    return config;
}

} // namespace patrol::studio
