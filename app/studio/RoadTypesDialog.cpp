#include "RoadTypesDialog.h"

#include "grid/RoadTypes.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QVBoxLayout>

namespace patrol::studio {

RoadTypesDialog::RoadTypesDialog(QWidget *parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Road Types"));
    auto *layout = new QVBoxLayout(this);
    auto *intro = new QLabel(tr("OpenStreetMap maps footways, steps and tram platforms as lines like any street. "
                                "Uncheck the kinds your patrols cannot use; the grid is built again without them."),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    for (size_t k = 0; k < RoadTypes::all().size(); ++k) {
        auto *box = new QCheckBox(label(static_cast<int>(k)), this);
        box->setObjectName(QStringLiteral("roadType_%1").arg(RoadTypes::name(RoadTypes::all()[k])));
        box->setChecked(true);
        layout->addWidget(box);
        m_boxes.push_back(box);
    }
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

QString RoadTypesDialog::label(int k)
{
    switch (RoadTypes::all()[static_cast<size_t>(k)]) {
    case RoadType::Footway: return tr("Footways (footway, path, pedestrian)");
    case RoadType::Platform: return tr("Platforms (platform)");
    case RoadType::Steps: return tr("Steps (steps)");
    case RoadType::Cycleway: return tr("Cycleways (cycleway)");
    case RoadType::Service: return tr("Service roads (service)");
    }
    return {};
}

void RoadTypesDialog::setExcluded(const QStringList &excluded)
{
    for (size_t k = 0; k < m_boxes.size(); ++k)
        m_boxes[k]->setChecked(!excluded.contains(RoadTypes::name(RoadTypes::all()[k])));
}

QStringList RoadTypesDialog::excluded() const
{
    QStringList out;
    for (size_t k = 0; k < m_boxes.size(); ++k)
        if (!m_boxes[k]->isChecked())
            out << RoadTypes::name(RoadTypes::all()[k]);
    return out;
}

} // namespace patrol::studio
