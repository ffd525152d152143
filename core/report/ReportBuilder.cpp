#include "ReportBuilder.h"

#include "Feedback.h"
#include "PatrolError.h"
#include "StreetNameIndex.h"
#include "eval/PolicyChoice.h"
#include "env/PatrolGraph.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QHash>
#include <QMap>

#include <set>

namespace patrol {

namespace {

void checkCanceled(const Feedback *feedback)
{
    if (canceled(feedback))
        throw PatrolError(QStringLiteral("canceled"));
}

void progress(Feedback *feedback, double percent)
{
    if (feedback)
        feedback->setProgress(percent);
}

QString filterText(const CrimeFilter &filter)
{
    if (!filter.isActive())
        return QStringLiteral("all crimes");
    QStringList parts;
    if (!filter.types.isEmpty())
        parts << QStringLiteral("types: %1").arg(filter.types.join(QStringLiteral(", ")));
    if (filter.hasDateRange())
        parts << QStringLiteral("dates: %1 to %2").arg(filter.from.isEmpty() ? QStringLiteral("…") : filter.from,
                                                       filter.to.isEmpty() ? QStringLiteral("…") : filter.to);
    return parts.join(QStringLiteral("; "));
}

// A Debian machine-readable copyright file: its paragraphs as field -> value (continuation lines
// joined with newlines).
QList<QMap<QString, QString>> debianParagraphs(const QString &text)
{
    QList<QMap<QString, QString>> paragraphs;
    QMap<QString, QString> current;
    QString field;
    for (const QString &line : text.split(QLatin1Char('\n'))) {
        if (line.trimmed().isEmpty()) {
            if (!current.isEmpty())
                paragraphs << current;
            current.clear();
            field.clear();
            continue;
        }
        if (line.startsWith(QLatin1Char(' ')) || line.startsWith(QLatin1Char('\t'))) {
            if (!field.isEmpty())
                current[field] += QLatin1Char('\n') + line.trimmed();
            continue;
        }
        const int colon = line.indexOf(QLatin1Char(':'));
        if (colon <= 0)
            continue;
        field = line.left(colon).trimmed();
        current[field] = line.mid(colon + 1).trimmed();
    }
    if (!current.isEmpty())
        paragraphs << current;
    return paragraphs;
}

QStringList attributionLines(const QString &text)
{
    QStringList lines;
    if (text.startsWith(QLatin1String("Format:")) && text.contains(QLatin1String("copyright-format"))) {
        const auto paragraphs = debianParagraphs(text);
        if (!paragraphs.isEmpty()) {
            const auto &header = paragraphs.first();
            const QString name = header.value(QStringLiteral("Upstream-Name"));
            const QString source = header.value(QStringLiteral("Source"));
            if (!name.isEmpty() || !source.isEmpty())
                lines << (source.isEmpty() ? name : name.isEmpty() ? source : QStringLiteral("%1 (%2)").arg(name, source));
        }
        for (const auto &p : paragraphs) {
            if (p.value(QStringLiteral("Files")) != QLatin1String("*"))
                continue;
            const QStringList holders = p.value(QStringLiteral("Copyright")).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
            for (const QString &h : holders)
                lines << QStringLiteral("© %1").arg(h.trimmed());
            const QString licence = p.value(QStringLiteral("License")).section(QLatin1Char('\n'), 0, 0);
            if (!licence.isEmpty())
                lines << QStringLiteral("Licence: %1").arg(licence);
            break;
        }
        if (!lines.isEmpty())
            return lines;
    }
    for (const QString &line : text.split(QLatin1Char('\n'))) {
        if (!line.trimmed().isEmpty())
            lines << line.trimmed();
        if (lines.size() == 6)
            break;
    }
    return lines;
}

} // namespace

QPointF ReportBuilder::cellCentre(const GridCell &cell, double cellSize)
{
    return QPointF((cell.col + 0.5) * cellSize, (cell.row + 0.5) * cellSize);
}

QString ReportBuilder::clockText(QTime shiftStart, int minutes)
{
    return shiftStart.addSecs(minutes * 60).toString(QStringLiteral("HH:mm"));
}

QByteArray ReportBuilder::canonicalJson(const QJsonObject &object)
{
    return QJsonDocument(object).toJson(QJsonDocument::Compact);
}

QString ReportBuilder::sha256Hex(const QByteArray &bytes)
{
    return QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());
}

QString ReportBuilder::sha256OfFile(const QString &path, const QString &role)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("report: %1 file %2 cannot be read for its sha256: %3").arg(role, path, f.errorString()));
    QCryptographicHash h(QCryptographicHash::Sha256);
    if (!h.addData(&f))
        throw PatrolError(QStringLiteral("report: %1 file %2 cannot be read for its sha256").arg(role, path));
    return QString::fromLatin1(h.result().toHex());
}

QStringList ReportBuilder::dataSetFiles(const QString &path)
{
    QStringList files{path};
    const QFileInfo info(path);
    if (info.suffix().compare(QLatin1String("shp"), Qt::CaseInsensitive) == 0) {
        const QDir dir = info.absoluteDir();
        for (const char *suffix : {"shx", "dbf", "prj", "cpg"}) {
            const QString sidecar = dir.filePath(info.completeBaseName() + QLatin1Char('.') + QLatin1String(suffix));
            if (QFileInfo::exists(sidecar))
                files << sidecar;
        }
    }
    return files;
}

ReportSource ReportBuilder::source(const QString &role, const QString &path, const QString &layer)
{
    ReportSource s;
    s.role = role;
    s.path = QFileInfo(path).absoluteFilePath();
    s.layer = layer;
    const QDir dir = QFileInfo(path).absoluteDir();
    for (const char *name : {"copyright", "COPYRIGHT", "LICENSE", "LICENCE", "COPYING", "ATTRIBUTION"}) {
        for (const char *suffix : {"", ".txt", ".md"}) {
            const QString candidate = dir.filePath(QLatin1String(name) + QLatin1String(suffix));
            QFile f(candidate);
            if (!QFileInfo(candidate).isFile() || !f.open(QIODevice::ReadOnly))
                continue;
            s.attributionFile = candidate;
            s.attribution = attributionLines(QString::fromUtf8(f.readAll()));
            return s;
        }
    }
    return s;
}

std::vector<RouteSheet> ReportBuilder::routeSheets(const EpisodeRun &run, RouteKind kind, const CellTable &cells, double cellSize,
                                                   const StreetNameIndex *names, QTime shiftStart, int minutesPerStep)
{
    std::vector<RouteSheet> sheets;
    QHash<int, QString> streetOf; // node -> label, one search per distinct cell
    for (size_t i = 0; i < run.routes.size(); ++i) {
        // Step 0 is the start; the post-step kind records steps 1..T only.
        std::vector<int> nodes;
        if (kind == RouteKind::PostStep && i < run.starts.size())
            nodes.push_back(run.starts[i]);
        nodes.insert(nodes.end(), run.routes[i].begin(), run.routes[i].end());
        RouteSheet sheet;
        sheet.patrol = static_cast<int>(i) + 1;
        std::set<int> distinct;
        for (size_t t = 0; t < nodes.size(); ++t) {
            const int node = nodes[t];
            if (node < 0 || node >= cells.size())
                throw PatrolError(QStringLiteral("report: patrol %1 is on node %2 at step %3, which is not a cell of the grid (%4 cells)")
                                      .arg(i + 1).arg(node).arg(t).arg(cells.size()));
            const GridCell &cell = cells.cell(node);
            RouteSheetRow row;
            row.step = static_cast<int>(t);
            row.minutes = row.step * minutesPerStep;
            row.clock = clockText(shiftStart, row.minutes);
            row.node = node;
            row.row = cell.row;
            row.col = cell.col;
            row.zone = cell.zone;
            if (names) {
                auto it = streetOf.find(node);
                if (it == streetOf.end())
                    it = streetOf.insert(node, names->nearest(cellCentre(cell, cellSize)).label);
                row.street = *it;
            }
            distinct.insert(node);
            sheet.rows.push_back(row);
        }
        sheet.distinctCells = static_cast<int>(distinct.size());
        sheets.push_back(std::move(sheet));
    }
    return sheets;
}

ReportContent ReportBuilder::build(const ReportRequest &request, Feedback *feedback)
{
    if (!request.result)
        throw PatrolError(QStringLiteral("report: there is no grid; build the grid first"));
    const GridBuildResult &result = *request.result;
    if (result.cells.zoneNodeCount() == 0)
        throw PatrolError(QStringLiteral("report: the grid has no zone cell"));
    progress(feedback, 0.0);

    ReportContent c;
    c.projectName = request.projectName;
    c.zoneName = request.zoneName.isEmpty() ? result.zone.name : request.zoneName;
    c.title = QStringLiteral("Patrol report: %1").arg(c.zoneName);
    c.generated = QDateTime::currentDateTimeUtc();
    c.cellSize = request.grid.cellSize;
    c.snapDistance = request.grid.snapDistance;
    c.scenario = request.scenario;
    c.scenario.steps = request.grid.steps;
    c.crimeFilter = filterText(request.filter);
    c.minutesPerStep = request.minutesPerStep;
    c.shiftStart = request.shiftStart;
    c.epsg = result.epsg;
    c.statistics = result.statistics;
    c.runDir = request.runDir;
    c.runMethod = request.runMethod;
    if (!request.runDir.isEmpty()) {
        try {
            const RunSummary run = RunSummary::read(request.runDir);
            c.runStatus = run.status;
            c.runEnvSteps = run.envSteps;
            c.runBudget = run.learn.totalEnvSteps;
        } catch (const PatrolError &) {
            // A run without a readable summary still gets its curves; its status is just not told.
        }
    }

    c.sources.push_back(source(QStringLiteral("streets"), request.streets.path, request.streets.layer));
    c.sources.push_back(source(QStringLiteral("crimes"), request.crimes.path, request.crimes.layer));
    if (!request.zone.path.isEmpty())
        c.sources.push_back(source(QStringLiteral("zone"), request.zone.path, request.zone.layer));
    // Background layers are on the map, so they are sources too; a tile service is named by its
    // connection, with no file to read an attribution from or to hash.
    for (const BackgroundSource &b : request.backgrounds) {
        if (b.isConnectionString()) {
            ReportSource s;
            s.role = QStringLiteral("background");
            s.path = b.path;
            s.layer = b.layer;
            c.sources.push_back(s);
        } else {
            c.sources.push_back(source(QStringLiteral("background"), b.path, b.layer));
        }
    }

    // The episode: the one given, or the greedy baseline from the scenario's start.
    EvaluationResult evaluation;
    if (request.evaluation) {
        evaluation = *request.evaluation;
        c.episodePolicy = request.evaluationMethod.isEmpty() ? QStringLiteral("Greedy") : request.evaluationMethod;
    } else {
        const PatrolGraph graph(result.cells);
        const PolicyChoice greedy = PolicyChoice::greedy(c.scenario);
        greedy.scenario.validate(graph.zoneNodeCount());
        const EvaluationRequest eval = greedy.evaluationRequest(request.seed, 1);
        evaluation = EvaluationRunner::run(graph, eval, *greedy.policy, nullptr);
        c.episodePolicy = QStringLiteral("Greedy");
    }
    checkCanceled(feedback);
    progress(feedback, 30.0);
    if (request.episode < 0 || request.episode >= static_cast<int>(evaluation.runs.size()))
        throw PatrolError(QStringLiteral("report: episode %1 is not one of the %2 evaluated").arg(request.episode).arg(evaluation.runs.size()));
    c.episodeNumber = request.episode;
    c.routeKind = evaluation.routes;
    c.episode = evaluation.runs[static_cast<size_t>(request.episode)];
    c.table = request.table;
    c.bounds = request.bounds;
    c.audits = request.audits;
    c.tradeOff = request.tradeOff;
    if (c.table.isEmpty())
        c.table.addRow(ComparisonRow::fromEvaluation(c.episodePolicy, c.episodePolicy == QLatin1String("Greedy") ? QStringLiteral("Greedy")
                                                                                                               : QString::number(evaluation.scenario.lineOfSight),
                                                     evaluation));
    c.table.sortPaperOrder();

    // Route sheets with the street names.
    std::optional<StreetNameIndex> names;
    if (!request.streets.path.isEmpty()) {
        names = StreetNameIndex::read(request.streets, result.epsg);
        c.streetRule = names->ruleText();
    }
    checkCanceled(feedback);
    progress(feedback, 60.0);
    c.routeSheets = routeSheets(c.episode, c.routeKind, result.cells, result.cellSize, names ? &*names : nullptr, request.shiftStart,
                                request.minutesPerStep);

    // Reproducibility: the canonical config and the data hashes.
    Reproducibility &r = c.reproducibility;
    r.productVersion = QStringLiteral(PATROL_VERSION);
    r.qtVersion = QString::fromLatin1(qVersion());
    r.seed = request.seed;
    QJsonObject config;
    config.insert(QStringLiteral("product"), QJsonObject{{QStringLiteral("name"), QStringLiteral("PatrolStudio")}, {QStringLiteral("version"), r.productVersion}});
    config.insert(QStringLiteral("zone"), c.zoneName);
    config.insert(QStringLiteral("grid"), request.grid.toJson());
    config.insert(QStringLiteral("filter"), request.filter.toJson());
    config.insert(QStringLiteral("scenario"), c.scenario.toJson());
    config.insert(QStringLiteral("seed"), QString::number(request.seed));
    config.insert(QStringLiteral("evaluation"), QJsonObject{{QStringLiteral("policy"), c.episodePolicy},
                                                            {QStringLiteral("start"), startModeName(evaluation.scenario.start)},
                                                            {QStringLiteral("line_of_sight"), evaluation.scenario.lineOfSight},
                                                            {QStringLiteral("seed"), QString::number(evaluation.seed)},
                                                            {QStringLiteral("episode"), request.episode},
                                                            {QStringLiteral("routes"), routeKindName(evaluation.routes)}});
    config.insert(QStringLiteral("shift"), QJsonObject{{QStringLiteral("start"), request.shiftStart.toString(QStringLiteral("HH:mm"))},
                                                       {QStringLiteral("minutes_per_step"), request.minutesPerStep}});
    if (!request.runDir.isEmpty()) {
        QFile f(QDir(request.runDir).filePath(QStringLiteral("config.json")));
        if (f.open(QIODevice::ReadOnly)) {
            QJsonObject run = QJsonDocument::fromJson(f.readAll()).object();
            // The run's own absolute cells path would tie the hash to one machine; its sha256 stays.
            QJsonObject cells = run.value(QStringLiteral("cells")).toObject();
            cells.remove(QStringLiteral("path"));
            run.insert(QStringLiteral("cells"), cells);
            config.insert(QStringLiteral("run"), run);
        }
    }
    r.configJson = canonicalJson(config);
    r.configSha256 = sha256Hex(r.configJson);

    for (const ReportSource &s : c.sources) {
        if (s.role == QLatin1String("background") && BackgroundSource::isConnectionString(s.path))
            continue;
        for (const QString &file : dataSetFiles(s.path)) {
            checkCanceled(feedback);
            r.dataHashes.push_back({s.role, file, sha256OfFile(file, s.role)});
        }
    }
    if (!request.cellsPath.isEmpty()) {
        result.cells.writeJsonl(request.cellsPath);
        r.dataHashes.push_back({QStringLiteral("cells.jsonl"), request.cellsPath, sha256OfFile(request.cellsPath, QStringLiteral("cells.jsonl"))});
    } else {
        r.dataHashes.push_back({QStringLiteral("cells.jsonl"), QString(), sha256Hex(result.cells.toJsonl())});
    }
    progress(feedback, 100.0);
    return c;
}

} // namespace patrol
