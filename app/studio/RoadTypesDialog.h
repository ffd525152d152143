#pragma once

#include <QDialog>
#include <QStringList>

#include <vector>

class QCheckBox;

namespace patrol::studio {

// Which kinds of OpenStreetMap way count as streets: one check box per road kind (RoadTypes),
// checked = kept. Shown when streets with a `highway` field are opened, and from
// File > Road Types…; the choice is kept with the project's streets.
class RoadTypesDialog : public QDialog
{
    Q_OBJECT
public:
    explicit RoadTypesDialog(QWidget *parent = nullptr);

    // RoadTypes names left out; the boxes of these are unchecked, the others checked.
    void setExcluded(const QStringList &excluded);
    QStringList excluded() const;
    // The box of road kind k (RoadTypes::all() order).
    QCheckBox *box(int k) const { return m_boxes[static_cast<size_t>(k)]; }
    static QString label(int k); // "Footways (footway, path, pedestrian)", translated

private:
    std::vector<QCheckBox *> m_boxes;
};

} // namespace patrol::studio
