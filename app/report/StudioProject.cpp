#include "StudioProject.h"

#include "JsonFields.h"
#include "PatrolError.h"
#include "SafeWrite.h"
#include "grid/RoadTypes.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>

namespace patrol::studio {

namespace {

QString relative(const QDir &base, const QString &path)
{
    return path.isEmpty() ? QString() : base.relativeFilePath(path);
}

QString absolute(const QDir &base, const QString &path)
{
    return path.isEmpty() ? QString() : QDir::cleanPath(base.absoluteFilePath(path));
}

// Field readers that name the file and the field when the type is wrong.
class Reader
{
public:
    Reader(const QString &file, QString where) : m_file(file), m_where(std::move(where)) {}

    QString text(const QJsonObject &o, const char *key) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined() || v.isNull())
            return {};
        if (!v.isString())
            fail(key, QStringLiteral("a string"));
        return v.toString();
    }
    double number(const QJsonObject &o, const char *key, double fallback) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return fallback;
        if (!v.isDouble())
            fail(key, QStringLiteral("a number"));
        return v.toDouble();
    }
    // A whole number that fits an int; a cast of a larger double would be undefined.
    int integer(const QJsonObject &o, const char *key, int fallback) const
    {
        const double d = number(o, key, fallback);
        if (!isWholeNumber(d, 1e9))
            fail(key, QStringLiteral("a whole number"));
        return static_cast<int>(d);
    }
    QJsonObject object(const QJsonObject &o, const char *key) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return {};
        if (!v.isObject())
            fail(key, QStringLiteral("an object"));
        return v.toObject();
    }
    QJsonArray array(const QJsonObject &o, const char *key) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return {};
        if (!v.isArray())
            fail(key, QStringLiteral("an array"));
        return v.toArray();
    }
    [[noreturn]] void fail(const char *key, const QString &expected) const
    {
        throw PatrolError(QStringLiteral("project file %1: field \"%2%3\" must be %4")
                              .arg(m_file, m_where, QLatin1String(key), expected));
    }
    Reader in(const QString &where) const { return Reader(m_file, m_where + where + QLatin1Char('.')); }

private:
    QString m_file;
    QString m_where;
};

} // namespace

GridRequest StudioProject::gridRequest(int zone) const
{
    GridRequest r;
    r.streets = streets;
    r.crimes = crimes;
    const int index = zone >= 0 ? zone : selectedZone;
    if (index >= 0 && index < static_cast<int>(zones.size()))
        r.zone = zones[static_cast<size_t>(index)].source;
    r.parameters = scenario;
    r.filter = filter;
    return r;
}

QJsonObject StudioProject::toJson(const QDir &base) const
{
    QJsonObject o;
    o[QStringLiteral("format")] = QLatin1String(formatName);
    o[QStringLiteral("version")] = currentVersion;
    o[QStringLiteral("name")] = name;
    QJsonObject streetsObject{{QStringLiteral("path"), relative(base, streets.path)}, {QStringLiteral("layer"), streets.layer}};
    if (!streets.excludedRoadTypes.isEmpty())
        streetsObject[QStringLiteral("exclude_road_types")] = QJsonArray::fromStringList(streets.excludedRoadTypes);
    o[QStringLiteral("streets")] = streetsObject;
    o[QStringLiteral("crimes")] = QJsonObject{{QStringLiteral("path"), relative(base, crimes.path)},
                                              {QStringLiteral("layer"), crimes.layer},
                                              {QStringLiteral("x_column"), crimes.xColumn},
                                              {QStringLiteral("y_column"), crimes.yColumn},
                                              {QStringLiteral("crs"), crimes.crs},
                                              {QStringLiteral("type_field"), crimes.typeField},
                                              {QStringLiteral("date_field"), crimes.dateField}};
    QJsonArray zoneArray;
    for (const ProjectZone &z : zones) {
        QJsonObject zo{{QStringLiteral("name"), z.name}};
        if (!z.source.wkt.isEmpty()) {
            zo[QStringLiteral("wkt")] = z.source.wkt;
        } else {
            zo[QStringLiteral("path")] = relative(base, z.source.path);
            zo[QStringLiteral("layer")] = z.source.layer;
            zo[QStringLiteral("attribute")] = z.source.attribute;
            zo[QStringLiteral("value")] = z.source.value;
        }
        zoneArray.append(zo);
    }
    o[QStringLiteral("zones")] = zoneArray;
    o[QStringLiteral("selected_zone")] = selectedZone;
    o[QStringLiteral("scenario")] = QJsonObject{{QStringLiteral("cell_size"), scenario.cellSize},
                                                {QStringLiteral("steps"), scenario.steps},
                                                {QStringLiteral("snap_distance"), scenario.snapDistance}};
    o[QStringLiteral("filter")] = filter.toJson();
    o[QStringLiteral("style")] = style.toJson();
    QJsonArray runArray;
    for (const QString &run : runs)
        runArray.append(relative(base, run));
    o[QStringLiteral("runs")] = runArray;
    QJsonArray sweepArray;
    for (const QString &sweep : sweeps)
        sweepArray.append(relative(base, sweep));
    o[QStringLiteral("sweeps")] = sweepArray;
    QJsonArray backgroundArray;
    for (BackgroundSource b : backgrounds) {
        if (!b.isConnectionString())
            b.path = relative(base, b.path);
        backgroundArray.append(b.toJson());
    }
    o[QStringLiteral("backgrounds")] = backgroundArray;
    return o;
}

StudioProject StudioProject::fromJson(const QJsonObject &object, const QDir &base, const QString &file)
{
    const Reader read(file, QString());
    if (object.value(QStringLiteral("format")).toString() != QLatin1String(formatName))
        throw PatrolError(QStringLiteral("project file %1: field \"format\" must be \"%2\" (this is not a PatrolStudio project)")
                              .arg(file, QLatin1String(formatName)));
    const QJsonValue version = object.value(QStringLiteral("version"));
    if (!version.isDouble() || version.toDouble() < 1 || version.toDouble() != std::floor(version.toDouble()))
        read.fail("version", QStringLiteral("a whole number ≥ 1"));
    if (version.toDouble() > currentVersion)
        throw PatrolError(QStringLiteral("project file %1: written by a newer PatrolStudio (format version %2; this one reads up to %3)")
                              .arg(file)
                              .arg(version.toDouble())
                              .arg(currentVersion));
    StudioProject p;
    p.name = read.text(object, "name");
    const QJsonObject s = read.object(object, "streets");
    const Reader rs = read.in(QStringLiteral("streets"));
    p.streets.path = absolute(base, rs.text(s, "path"));
    p.streets.layer = rs.text(s, "layer");
    p.streets.excludedRoadTypes = RoadTypes::fromJson(s.value(QLatin1String("exclude_road_types")),
                                                      QStringLiteral("project file %1: field \"streets.exclude_road_types\"").arg(file));
    const QJsonObject c = read.object(object, "crimes");
    const Reader rc = read.in(QStringLiteral("crimes"));
    p.crimes.path = absolute(base, rc.text(c, "path"));
    p.crimes.layer = rc.text(c, "layer");
    p.crimes.xColumn = rc.text(c, "x_column");
    p.crimes.yColumn = rc.text(c, "y_column");
    p.crimes.crs = rc.text(c, "crs");
    p.crimes.typeField = rc.text(c, "type_field");
    p.crimes.dateField = rc.text(c, "date_field");
    const QJsonArray zoneArray = read.array(object, "zones");
    for (int i = 0; i < zoneArray.size(); ++i) {
        const Reader rz = read.in(QStringLiteral("zones[%1]").arg(i));
        if (!zoneArray[i].isObject())
            read.fail(qPrintable(QStringLiteral("zones[%1]").arg(i)), QStringLiteral("an object"));
        const QJsonObject zo = zoneArray[i].toObject();
        ProjectZone z;
        z.name = rz.text(zo, "name");
        z.source.wkt = rz.text(zo, "wkt");
        z.source.path = absolute(base, rz.text(zo, "path"));
        z.source.layer = rz.text(zo, "layer");
        z.source.attribute = rz.text(zo, "attribute");
        z.source.value = rz.text(zo, "value");
        if (z.source.wkt.isEmpty() && z.source.path.isEmpty())
            rz.fail("path", QStringLiteral("a polygon file (or \"wkt\" a polygon in EPSG:4326)"));
        p.zones.push_back(z);
    }
    p.selectedZone = read.integer(object, "selected_zone", 0);
    if (p.selectedZone < 0 || p.selectedZone >= std::max<int>(1, static_cast<int>(p.zones.size())))
        read.fail("selected_zone", QStringLiteral("the index of one of the zones"));
    const QJsonObject sc = read.object(object, "scenario");
    const Reader rsc = read.in(QStringLiteral("scenario"));
    p.scenario.cellSize = rsc.number(sc, "cell_size", p.scenario.cellSize);
    p.scenario.steps = rsc.integer(sc, "steps", p.scenario.steps);
    p.scenario.snapDistance = rsc.number(sc, "snap_distance", p.scenario.snapDistance);
    // The studio's spin boxes would clamp a bad value silently; the project is refused instead.
    const auto label = [&](const char *field) { return QStringLiteral("project file %1: field \"scenario.%2\" is").arg(file, QLatin1String(field)); };
    p.scenario.validate(label("cell_size"), label("steps"), label("snap_distance"));
    const QJsonObject f = read.object(object, "filter");
    const Reader rf = read.in(QStringLiteral("filter"));
    for (const QJsonValue &t : rf.array(f, "types"))
        p.filter.types << t.toString();
    p.filter.from = rf.text(f, "from");
    p.filter.to = rf.text(f, "to");
    p.filter.validate(QStringLiteral("project file %1").arg(file));
    try {
        p.style = MapStyle::fromJson(read.object(object, "style"));
    } catch (const PatrolError &e) {
        throw PatrolError(QStringLiteral("project file %1: %2").arg(file, e.message()));
    }
    for (const QJsonValue &run : read.array(object, "runs"))
        p.runs << absolute(base, run.toString());
    for (const QJsonValue &sweep : read.array(object, "sweeps"))
        p.sweeps << absolute(base, sweep.toString());
    const QJsonArray backgroundArray = read.array(object, "backgrounds");
    for (int i = 0; i < backgroundArray.size(); ++i) {
        const QString field = QStringLiteral("backgrounds[%1]").arg(i);
        if (!backgroundArray[i].isObject())
            read.fail(qPrintable(field), QStringLiteral("an object"));
        BackgroundSource b = BackgroundSource::fromJson(backgroundArray[i].toObject(), QStringLiteral("project file %1: %2").arg(file, field));
        if (!b.isConnectionString())
            b.path = absolute(base, b.path);
        p.backgrounds.push_back(b);
    }
    return p;
}

StudioProject StudioProject::load(const QString &path)
{
    QFile file(path);
    if (!file.exists())
        throw PatrolError(QStringLiteral("project file %1: no such file").arg(path));
    if (!file.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("project file %1: cannot be read (%2)").arg(path, file.errorString()));
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
    if (error.error != QJsonParseError::NoError)
        throw PatrolError(QStringLiteral("project file %1: not valid JSON at byte %2 (%3)").arg(path).arg(error.offset).arg(error.errorString()));
    if (!doc.isObject())
        throw PatrolError(QStringLiteral("project file %1: expected a JSON object at the top level").arg(path));
    return fromJson(doc.object(), QFileInfo(path).absoluteDir(), path);
}

void StudioProject::save(const QString &path) const
{
    writeFileAtomically(path, QJsonDocument(toJson(QFileInfo(path).absoluteDir())).toJson(QJsonDocument::Indented),
                        QStringLiteral("project file %1: cannot be written").arg(path));
}

bool operator==(const StudioProject &a, const StudioProject &b)
{
    const auto sameParameters = [](const GridParameters &x, const GridParameters &y) {
        return x.cellSize == y.cellSize && x.steps == y.steps && x.snapDistance == y.snapDistance;
    };
    return a.name == b.name && a.streets.path == b.streets.path && a.streets.layer == b.streets.layer
           && a.streets.excludedRoadTypes == b.streets.excludedRoadTypes && a.crimes.path == b.crimes.path
           && a.crimes.layer == b.crimes.layer && a.crimes.xColumn == b.crimes.xColumn && a.crimes.yColumn == b.crimes.yColumn
           && a.crimes.crs == b.crimes.crs && a.crimes.typeField == b.crimes.typeField && a.crimes.dateField == b.crimes.dateField
           && a.zones == b.zones && a.selectedZone == b.selectedZone && sameParameters(a.scenario, b.scenario) && a.filter == b.filter
           && a.style == b.style && a.runs == b.runs && a.sweeps == b.sweeps && a.backgrounds == b.backgrounds;
}

} // namespace patrol::studio
