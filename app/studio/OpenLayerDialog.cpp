#include "OpenLayerDialog.h"

#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace patrol::studio {

OpenLayerDialog::OpenLayerDialog(const QString &path, const std::vector<VectorLayerInfo> &layers, VectorLayerInfo::Kind wanted, QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("OpenLayerDialog"));
    setWindowTitle(tr("Choose a Layer"));
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("“%1” holds several layers. Choose one:").arg(QFileInfo(path).fileName()), this));
    m_list = new QTreeWidget(this);
    m_list->setObjectName(QStringLiteral("layerList"));
    m_list->setRootIsDecorated(false);
    m_list->setHeaderLabels({tr("Layer"), tr("Geometry"), tr("Features"), tr("CRS")});
    const int preferred = VectorLayerInfo::firstOfKind(layers, wanted);
    for (size_t i = 0; i < layers.size(); ++i) {
        const VectorLayerInfo &l = layers[i];
        auto *item = new QTreeWidgetItem(m_list, {l.name, l.geometryType,
                                                  l.featureCount < 0 ? tr("unknown") : QLocale().toString(l.featureCount),
                                                  l.crs.isEmpty() ? tr("none") : l.crs});
        item->setTextAlignment(2, Qt::AlignRight | Qt::AlignVCenter);
        if (static_cast<int>(i) == (preferred < 0 ? 0 : preferred))
            m_list->setCurrentItem(item);
    }
    m_list->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(m_list);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_list, &QTreeWidget::itemDoubleClicked, this, &QDialog::accept);
    connect(m_list, &QTreeWidget::currentItemChanged, this, [buttons](QTreeWidgetItem *current) {
        buttons->button(QDialogButtonBox::Open)->setEnabled(current != nullptr);
    });
    layout->addWidget(buttons);
    resize(520, 300);
}

QString OpenLayerDialog::selectedLayer() const
{
    const QTreeWidgetItem *item = m_list->currentItem();
    return item ? item->text(0) : QString();
}

} // namespace patrol::studio
