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
//  3. a cell's street is the nearest street feature with a label (distance to its segments, in
//     the working CRS; a tie goes to the feature read first), by kind where the layer has a
//     `highway` field: a road within kNearMetres first; else a footway, steps or cycleway within
//     it; else the nearer of the nearest road and path; a platform (a tram stop's "B", "21") only
//     when nothing else has a label. Only when no street has a label is the name empty. OSM
//     files: only `highway` features, less the road types the grid leaves out.
class StreetNameIndex
{
public:
    // The kinds of rule 3.
    enum class Kind { Road, Path, Platform };
    static constexpr double kNearMetres = 100.0; // the grid's default snap distance D

    struct Street
    {
        QString label;
        Kind kind = Kind::Road;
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
