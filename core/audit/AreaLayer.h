#pragma once

#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace patrol {

class CellTable;

// One area (a neighbourhood, a beat) of an audit: the shares of patrol time, crime and the area's
// attribute (e.g. population) that fall in it.
struct AreaShare
{
    QString name;
    int cells = 0;                      // zone cells whose centre lies in the area
    double weight = 0.0;                // the attribute
    double patrolShare = 0.0;           // Σ p over its cells
    double crimeShare = 0.0;            // Σ q over its cells
    double weightShare = 0.0;           // weight / Σ weight of the areas listed
    std::optional<double> exposureRatio; // patrolShare / weightShare; none when weightShare = 0
    bool highest = false;               // the highest exposure ratio of the list
    bool lowest = false;                // the lowest

    QJsonObject toJson() const; // name, cells, weight, patrol_share, crime_share, weight_share, exposure_ratio, highest, lowest
};

// A polygon layer of areas laid over the cells: each zone cell belongs to the first area (in file
// order) whose polygon contains its centre, ((col + 0.5)·s, (row + 0.5)·s) in the grid's working
// CRS (a WGS 84 / UTM zone, grid-rules.md rule a).
class AreaLayer
{
public:
    struct Area
    {
        QString name;
        double weight = 0.0;
    };

    AreaLayer() = default;
    // For callers that already know which area holds each node: nodeArea [M], −1 for none.
    AreaLayer(std::vector<Area> areas, std::vector<int> nodeArea);

    // Reads the first polygon layer of `path` (or `layer`), names the areas by `nameField` and
    // weighs them by the numeric `weightField`. epsg is the cells' working CRS; 0 takes the UTM zone
    // of the layer's centre, the rule the grid used for its zone. Throws PatrolError naming the
    // file: not readable, no polygon layer, no CRS, a missing or non-numeric field, a negative
    // weight, or no zone cell inside any area (then the CRS or cell size is not the grid's).
    static AreaLayer read(const QString &path, const QString &nameField, const QString &weightField, const CellTable &cells, int epsg = 0,
                          double cellSize = 50.0, const QString &layer = {});

    const std::vector<Area> &areas() const { return m_areas; }
    const std::vector<int> &nodeArea() const { return m_nodeArea; }
    int epsg() const { return m_epsg; }
    QString path() const { return m_path; }

    // The areas that hold at least one zone node, in file order, from the per-node [M] patrol and
    // crime shares (0 off the zone) and the zone flags. Marks the highest and lowest ratio.
    std::vector<AreaShare> shares(const std::vector<double> &patrolShare, const std::vector<double> &crimeShare,
                                  const std::vector<int> &zoneNodes) const;

private:
    std::vector<Area> m_areas;
    std::vector<int> m_nodeArea;
    int m_epsg = 0;
    QString m_path;
};

} // namespace patrol
