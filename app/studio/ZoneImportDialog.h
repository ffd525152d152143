#pragma once

#include "grid/ZoneCatalog.h"

#include <QDialog>

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QTreeWidget;

namespace patrol::studio {

// "Import Zones": the polygons of a zone layer, one row each with the value of the naming
// attribute, its area and its parts; the analyst picks the attribute that names the zones and
// ticks the ones to import. A row can be imported only when its name is unique in the layer (the
// project addresses a zone as attribute = value) and it is a single polygon.
//
// The same chooser picks the areas of an audit (Purpose::Areas): every polygon is an area, named by
// one attribute and weighed by a numeric one (e.g. population); nothing is ticked.
class ZoneImportDialog : public QDialog
{
    Q_OBJECT
public:
    enum class Purpose { Zones, Areas };

    explicit ZoneImportDialog(ZoneCatalog catalog, QWidget *parent = nullptr, Purpose purpose = Purpose::Zones);

    // The naming attribute, and the values of the ticked zones in file order.
    QString nameField() const;
    // Purpose::Areas: the numeric attribute that weighs the areas (empty when the layer has none).
    QString weightField() const;
    QComboBox *weightBox() const { return m_weight; }
    // The fields whose every value reads as a number ≥ 0.
    static QStringList numericFields(const ZoneCatalog &catalog);
    QStringList selectedValues() const;

    QComboBox *fieldBox() const { return m_field; }
    QTreeWidget *featureList() const { return m_list; }
    QLabel *noteLabel() const { return m_note; }
    void setAllChecked(bool checked);

private:
    void fillRows();
    void updateButtons();

    ZoneCatalog m_catalog;
    QComboBox *m_field = nullptr;
    QComboBox *m_weight = nullptr;
    Purpose m_purpose = Purpose::Zones;
    QTreeWidget *m_list = nullptr;
    QLabel *m_note = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
};

} // namespace patrol::studio
