#pragma once

#include "grid/GridRequest.h"

#include <QPointF>
#include <QString>

#include <vector>

namespace patrol {

// The street names of a route sheet. The rule:
//  1. the label field of the streets layer is the first of name, street, street_name, fullname,
//     nombre (case-insensitive, the grid builder's list); else the layer's first text field;
//  2. a layer with no text field at all (Mesa's GeoDaNet streets: ID and Length) is labelled by its
//     integer field "id" as "#17", else by the feature id, so that the street can still be found in
//     a GIS;
//  3. a cell's street is the label of the street feature nearest to the cell centre (distance to
//     its segments, in the working CRS; a tie goes to the feature read first). A nearest feature
//     with an empty label gives an empty name. OSM files: only `highway` features, as the grid.
class StreetNameIndex
{
public:
    struct Street
    {
        QString label;
        std::vector<std::vector<QPointF>> parts; // working CRS
    };
    struct Match
    {
        int street = -1;       // index into streets(); -1 when there is no street
        double distance = 0.0; // metres
        QString label;
    };

    // Reads the streets of `source` into the working CRS EPSG:`epsg`; throws PatrolError naming the
    // file when it cannot be read.
    static StreetNameIndex read(const StreetSource &source, int epsg);

    const std::vector<Street> &streets() const { return m_streets; }
    // The field the labels come from ("name", "FULLNAME", "ID", ...); empty: the feature ids.
    const QString &labelField() const { return m_labelField; }
    // True when the labels are real names (rule 1), false for ids (rule 2).
    bool hasNames() const { return m_hasNames; }
    // The rule as one sentence for the report.
    QString ruleText() const;

    Match nearest(QPointF point) const;

    static double distanceToSegment(QPointF p, QPointF a, QPointF b);

private:
    std::vector<Street> m_streets;
    QString m_labelField;
    bool m_hasNames = false;
};

} // namespace patrol
