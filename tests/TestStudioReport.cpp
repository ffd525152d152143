// The studio's report on the Mesa sample: File > Report writes a PDF and an XHTML
// version. Checked independently of the writer: the PDF's page count (pdfinfo) against the layout
// rules of ReportWriter applied to the counts of the content; its text (pdftotext) and the HTML's
// (QXmlStreamReader) hold the table header, the zone name, every route sheet heading, the seed and
// the config hash; the route-sheet rows equal a greedy episode recomputed here with
// EvaluationRunner (cells and times in the shift), and the street of each row equals a brute-force
// nearest-street search over the shapefile read here with OGR; the hashes equal sha256 of the files.

#include "PatrolError.h"
#include "env/EvaluationRunner.h"
#include "env/GreedyPolicy.h"
#include "env/PatrolGraph.h"
#include "learn/RunFolder.h"
#include "learn/RunSummary.h"
#include "learn/TrainedPolicy.h"
#include "learn/Trainer.h"
#include "MapView.h"
#include "report/ReportBuilder.h"
#include "studio/ComparisonTableModel.h"
#include "studio/EvaluationDock.h"
#include "studio/ReportRequestFactory.h"
#include "studio/MainWindow.h"
#include "ReportWriter.h"
#include "TestLearnFixtures.h"
#include "TestStudioFixtures.h"
#include "PdfReadBack.h"
#include "TestPaths.h"

#include <QAction>
#include <QComboBox>
#include <QCryptographicHash>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QFile>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace patrol;
using namespace patrol::studio;

namespace {

using patrol::test::pdfPages;

QString run(const QString &program, const QStringList &arguments)
{
    return patrol::test::toolOutput(program, arguments);
}

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QString sha256(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return QString();
    return QString::fromLatin1(QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex());
}

// The parsed XHTML: all text, the route-sheet tables (patrol -> rows of cell texts), elements by id.
struct Html
{
    QString error;
    QString text;
    QMap<int, QList<QStringList>> sheets;
    QMap<QString, QString> byId;
    QStringList images;
};

Html parseHtml(const QString &path)
{
    Html h;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        h.error = QStringLiteral("cannot open");
        return h;
    }
    QXmlStreamReader xml(&f);
    int patrol = 0;
    QStringList row;
    bool inCell = false;
    QString cell;
    QStringList idStack; // id of each open element ("" when none)
    QMap<QString, QString> openTexts;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            const QString id = xml.attributes().value(QStringLiteral("id")).toString();
            idStack << id;
            if (!id.isEmpty())
                openTexts[id].clear();
            if (xml.name() == QLatin1String("section") && id.startsWith(QLatin1String("patrol-")))
                patrol = id.mid(7).toInt();
            if (xml.name() == QLatin1String("img"))
                h.images << xml.attributes().value(QStringLiteral("src")).toString();
            if (patrol > 0 && xml.name() == QLatin1String("tr"))
                row.clear();
            if (patrol > 0 && xml.name() == QLatin1String("td")) {
                inCell = true;
                cell.clear();
            }
        } else if (xml.isEndElement()) {
            const QString id = idStack.takeLast();
            if (!id.isEmpty())
                h.byId[id] = openTexts.take(id);
            if (xml.name() == QLatin1String("section"))
                patrol = 0;
            if (patrol > 0 && xml.name() == QLatin1String("td")) {
                inCell = false;
                row << cell;
            }
            if (patrol > 0 && xml.name() == QLatin1String("tr") && !row.isEmpty())
                h.sheets[patrol] << row;
            h.text += QLatin1Char(' ');
        } else if (xml.isCharacters()) {
            h.text += xml.text();
            if (inCell)
                cell += xml.text();
            for (auto it = openTexts.begin(); it != openTexts.end(); ++it)
                it.value() += xml.text();
        }
    }
    if (xml.hasError())
        h.error = QStringLiteral("line %1: %2").arg(xml.lineNumber()).arg(xml.errorString());
    h.text = h.text.simplified();
    return h;
}

// Mesa's streets read here with OGR, in the working CRS: label "#<ID>" and the polylines.
struct TestStreet
{
    QString label;
    std::vector<std::vector<QPointF>> parts;
};

std::vector<TestStreet> readStreets(const QString &path, int epsg, bool *hasTextField)
{
    GDALAllRegister();
    std::vector<TestStreet> out;
    GDALDatasetUniquePtr ds(GDALDataset::Open(path.toUtf8().constData(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
    if (!ds)
        return out;
    OGRLayer *layer = ds->GetLayer(0);
    OGRFeatureDefn *defn = layer->GetLayerDefn();
    *hasTextField = false;
    for (int i = 0; i < defn->GetFieldCount(); ++i)
        *hasTextField = *hasTextField || defn->GetFieldDefn(i)->GetType() == OFTString;
    const int id = defn->GetFieldIndex("ID");
    OGRSpatialReference target;
    target.importFromEPSG(epsg);
    target.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    OGRSpatialReference source(*layer->GetSpatialRef());
    source.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&source, &target));
    for (auto &feature : *layer) {
        OGRGeometry *g = feature->GetGeometryRef();
        if (!g)
            continue;
        g->transform(ct.get());
        TestStreet s;
        s.label = QStringLiteral("#%1").arg(feature->GetFieldAsInteger64(id));
        const auto add = [&](const OGRLineString *line) {
            std::vector<QPointF> part;
            for (int i = 0; i < line->getNumPoints(); ++i)
                part.emplace_back(line->getX(i), line->getY(i));
            s.parts.push_back(part);
        };
        if (wkbFlatten(g->getGeometryType()) == wkbLineString)
            add(g->toLineString());
        else if (wkbFlatten(g->getGeometryType()) == wkbMultiLineString)
            for (const OGRLineString *line : *g->toMultiLineString())
                add(line);
        out.push_back(s);
    }
    return out;
}

QString nearestStreet(const std::vector<TestStreet> &streets, QPointF p)
{
    double best = std::numeric_limits<double>::infinity();
    QString label;
    for (const TestStreet &s : streets) {
        for (const auto &part : s.parts) {
            for (size_t i = 0; i + 1 < part.size(); ++i) {
                const QPointF a = part[i], b = part[i + 1];
                const double dx = b.x() - a.x(), dy = b.y() - a.y();
                const double len2 = dx * dx + dy * dy;
                const double t = len2 > 0 ? std::clamp(((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / len2, 0.0, 1.0) : 0.0;
                const double d = std::hypot(p.x() - a.x() - t * dx, p.y() - a.y() - t * dy);
                if (d < best) {
                    best = d;
                    label = s.label;
                }
            }
        }
    }
    return label;
}

} // namespace

class TestStudioReport : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void cleanupTestCase();
    void greedyReport();
    void reportWithTrainingRun();
    void longShiftSpansPages();
    void failedHtmlKeepsThePreviousReport();
    void cliReportMatchesStudio();
    void noGridIsRefused();
    void projectNameIsFilledIn_data();
    void projectNameIsFilledIn();

private:
    bool writeReport(const QString &base, const ReportOptions &options);
    // A report of the window's Mesa grid without the window: the greedy from the best start.
    ReportRequest greedyRequest(const QString &zoneName, int agents) const;

    MainWindow *m_window = nullptr;
    QTemporaryDir m_dir;
    // greedyReport's route sheets and config hash, for the CLI's report of the same settings.
    QMap<int, QList<QStringList>> m_greedySheets;
    QString m_greedyConfigHash;
};

void TestStudioReport::initTestCase()
{
    if (!QFile::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
        QFAIL("sample data missing: run scripts/setup.sh");
    // PATROL_KEEP_REPORT=1 keeps the reports written (to look at them) and prints where.
    if (!qEnvironmentVariableIsEmpty("PATROL_KEEP_REPORT")) {
        m_dir.setAutoRemove(false);
        qInfo() << "reports in" << m_dir.path();
    }
    for (const char *tool : {"pdfinfo", "pdftotext"})
        if (QStandardPaths::findExecutable(QLatin1String(tool)).isEmpty())
            QFAIL(qPrintable(QStringLiteral("%1 missing: scripts/setup.sh installs poppler-utils").arg(QLatin1String(tool))));
    m_window = studio::testing::newTestWindow({});
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    QSignalSpy shown(m_window, &MainWindow::gridShown);
    QVERIFY(m_window->session()->openProject(TestPaths::resources(u"/samples/mesa/mesa.patrolproj")));
    QVERIFY(shown.wait(60000));
    QVERIFY(m_window->session()->result());
    QCOMPARE(m_window->session()->result()->cells.zoneNodeCount(), 308);

    // The Evaluation dock's table: the greedy from the best start with N = 3 and N = 5.
    EvaluationDock *dock = m_window->evaluationDock();
    dock->startCombo()->setCurrentIndex(dock->startCombo()->findData(QStringLiteral("best")));
    dock->runEdit()->clear();
    for (int n : {3, 5}) {
        dock->agentsSpin()->setValue(n);
        QSignalSpy finished(dock, &EvaluationDock::evaluationFinished);
        dock->evaluate();
        QVERIFY(finished.wait(60000));
    }
    QCOMPARE(dock->model()->rowCount(), 2);
}

void TestStudioReport::cleanupTestCase()
{
    delete m_window;
}

bool TestStudioReport::writeReport(const QString &base, const ReportOptions &options)
{
    QSignalSpy written(m_window, &MainWindow::reportWritten);
    QSignalSpy failed(m_window, &MainWindow::errorReported);
    if (!m_window->writeReport(base, options))
        return false;
    if (!written.wait(120000)) {
        qWarning() << "report failed:" << failed;
        return false;
    }
    return written.first().at(0).toString() == base + QStringLiteral(".pdf") && written.first().at(1).toString() == base + QStringLiteral(".html");
}

ReportRequest TestStudioReport::greedyRequest(const QString &zoneName, int agents) const
{
    ReportRequest request;
    request.projectName = QStringLiteral("Mesa");
    request.zoneName = zoneName;
    request.streets.path = TestPaths::sampleData(u"/mesa/streets.shp");
    request.crimes.path = TestPaths::sampleData(u"/mesa/crimes.shp");
    request.result = m_window->session()->result();
    request.scenario.agents = agents;
    request.scenario.start = StartMode::Best;
    return request;
}

void TestStudioReport::greedyReport()
{
    const int agents = 3;
    const QString base = m_dir.filePath(QStringLiteral("mesa-report"));
    ReportOptions options;
    options.useRun = false;
    options.agents = agents;
    options.start = StartMode::Best;
    options.seed = 11;
    options.shiftStart = QTime(22, 0); // a night shift: the clock wraps past midnight
    QVERIFY(writeReport(base, options));
    const QString pdf = base + QStringLiteral(".pdf"), html = base + QStringLiteral(".html");
    QVERIFY(QFile::exists(pdf));
    QVERIFY(!QFile::exists(pdf + QStringLiteral(".part")));

    // The episode, recomputed: the greedy (L = 6) from the best start, N = 3, T = 50.
    const GridBuildResult &result = *m_window->session()->result();
    const int steps = m_window->session()->project().scenario.steps;
    QCOMPARE(steps, 50);
    const PatrolGraph graph(result.cells);
    EvaluationRequest request;
    request.scenario.agents = agents;
    request.scenario.lineOfSight = GreedyPolicy::kGreedyLineOfSight;
    request.scenario.start = StartMode::Best;
    request.scenario.steps = steps;
    request.episodes = 1;
    request.seed = 11;
    request.routes = RouteKind::StartAndPostStep;
    GreedyPolicy greedy;
    const EvaluationResult episode = EvaluationRunner::run(graph, request, greedy);
    QCOMPARE(episode.runs.size(), size_t{1});
    const auto &routes = episode.runs[0].routes;
    QCOMPARE(routes.size(), size_t(agents));

    // Pages by the layout rules: cover, zone map + statistics, the table (rows / kTableRowsPerPage
    // pages), the replay map, and per patrol ceil((T + 1) / kRouteRowsPerPage) pages; no run.
    const int tableRows = m_window->evaluationDock()->model()->rowCount();
    const int perSheet = (steps + 1 + ReportWriter::kRouteRowsPerPage - 1) / ReportWriter::kRouteRowsPerPage;
    const int tablePages = tableRows > ReportWriter::kTableRowsBesideMap ? (tableRows + ReportWriter::kTableRowsPerPage - 1) / ReportWriter::kTableRowsPerPage : 0;
    const int expectedPages = 2 + tablePages + 1 + agents * perSheet;
    QCOMPARE(pdfPages(pdf), expectedPages);

    // The texts, in the PDF and in the HTML.
    const QString configHash = sha256(ReportWriter::filesFolder(html) + QStringLiteral("/config.json"));
    QCOMPARE(configHash.size(), 64);
    QStringList texts{QStringLiteral("W3 W5 W10 W20 Entropy"), QStringLiteral("Zone 1"), QStringLiteral("Patrol report: Zone 1"),
                      QStringLiteral("Seed 11"), configHash, QStringLiteral("BSD-3-clause")};
    // The sample's background layer is on the map, so it is a listed and hashed source too.
    texts << QStringLiteral("background: schools.shp") << sha256(TestPaths::sampleData(u"/mesa/schools.shp"));
    for (int i = 1; i <= agents; ++i)
        texts << QStringLiteral("Route sheet: Patrol %1").arg(i);
    const QString pdfText = run(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")}).simplified();
    QVERIFY(!pdfText.isEmpty());
    const Html page = parseHtml(html);
    QVERIFY2(page.error.isEmpty(), qPrintable(page.error));
    for (const QString &t : texts) {
        QVERIFY2(pdfText.contains(t), qPrintable(QStringLiteral("PDF lacks \"%1\"").arg(t)));
        QVERIFY2(page.text.contains(t), qPrintable(QStringLiteral("HTML lacks \"%1\"").arg(t)));
    }
    QVERIFY(!pdfText.contains(QStringLiteral("Route sheet: Patrol %1").arg(agents + 1)));
    QVERIFY(!pdfText.contains(QStringLiteral("Training curves"))); // no run
    // The zone map's caption says what it shows: a new project's style leaves the crimes off the grid.
    QVERIFY(!m_window->mapView()->mapStyle().crimesOverGrid);
    QVERIFY(pdfText.contains(QStringLiteral("(viridis: dark low, yellow high), streets and the zone outline.")));
    // Page 1's one-line result: the best W3 of the table's greedy rows with N = 3, as printed
    // (3 decimals), in whole percent; no learned row.
    std::optional<double> greedyW3;
    for (const ComparisonRow &row : m_window->evaluationDock()->model()->table().rows())
        if (row.agents == agents && row.method == QLatin1String("Greedy") && row.w[0])
            greedyW3 = std::max(greedyW3.value_or(0.0), std::round(*row.w[0] * 1000.0) / 1000.0);
    QVERIFY(greedyW3);
    const QString headline = QStringLiteral("The greedy baseline covers %1 % of the top 3 % crime cells per shift.").arg(qRound(*greedyW3 * 100.0));
    QCOMPARE(page.byId.value(QStringLiteral("headline")), headline);
    QVERIFY2(pdfText.contains(headline), qPrintable(headline));
    // Page 1 of the PDF starts with it, right under the title.
    const QString firstPage = run(QStringLiteral("pdftotext"), {QStringLiteral("-l"), QStringLiteral("1"), pdf, QStringLiteral("-")}).simplified();
    QVERIFY2(firstPage.startsWith(QStringLiteral("Patrol report: Zone 1 ") + headline), qPrintable(firstPage.left(200)));
    // Every data-hash label is whole in the PDF: role, file name and hash on one line.
    const QString layout1 = run(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), QStringLiteral("-l"), QStringLiteral("1"), pdf, QStringLiteral("-")});
    QVERIFY2(layout1.contains(QRegularExpression(QStringLiteral("crimes: crimes\\.shp +%1").arg(sha256(TestPaths::sampleData(u"/mesa/crimes.shp"))))),
             qPrintable(layout1));
    // The config shown is the file hashed, and holds the episode's settings.
    QFile configFile(ReportWriter::filesFolder(html) + QStringLiteral("/config.json"));
    QVERIFY(configFile.open(QIODevice::ReadOnly));
    const QByteArray config = configFile.readAll();
    QCOMPARE(page.byId.value(QStringLiteral("config")), QString::fromUtf8(config));
    QCOMPARE(page.byId.value(QStringLiteral("config-hash")), QStringLiteral("sha256 ") + configHash);
    const QJsonObject configObject = QJsonDocument::fromJson(config).object();
    QCOMPARE(configObject.value(QStringLiteral("scenario")).toObject().value(QStringLiteral("agents")).toInt(), agents);
    QCOMPARE(configObject.value(QStringLiteral("seed")).toString(), QStringLiteral("11"));
    // Data hashes: the streets' shapefile and the cell table, hashed here.
    QTemporaryDir scratch;
    result.cells.writeJsonl(scratch.filePath(QStringLiteral("cells.jsonl")));
    QVERIFY(page.text.contains(sha256(scratch.filePath(QStringLiteral("cells.jsonl")))));
    QVERIFY(page.text.contains(sha256(TestPaths::sampleData(u"/mesa/streets.shp"))));
    QVERIFY(page.text.contains(sha256(TestPaths::sampleData(u"/mesa/crimes.dbf"))));
    // The images are there and are SVG (XML).
    QCOMPARE(page.images.size(), 2);
    for (const QString &image : page.images) {
        QFile svg(QFileInfo(html).absoluteDir().filePath(image));
        QVERIFY2(svg.open(QIODevice::ReadOnly), qPrintable(image));
        QXmlStreamReader xml(&svg);
        while (!xml.atEnd())
            xml.readNext();
        QVERIFY2(!xml.hasError(), qPrintable(image));
    }

    // The route sheets: step, time (22:00 + 10 min per step), cell id, row/col and nearest street.
    bool hasText = true;
    const std::vector<TestStreet> streets = readStreets(TestPaths::sampleData(u"/mesa/streets.shp"), result.epsg, &hasText);
    QCOMPARE(streets.size(), size_t{293});
    QVERIFY(!hasText); // Mesa's streets have no name: the rule labels them by their ID field
    QCOMPARE(page.sheets.size(), agents);
    for (int i = 0; i < agents; ++i) {
        const QList<QStringList> &rows = page.sheets.value(i + 1);
        QCOMPARE(rows.size(), steps + 1);
        QCOMPARE(routes[size_t(i)].size(), size_t(steps + 1));
        for (int t = 0; t <= steps; ++t) {
            const int node = routes[size_t(i)][size_t(t)];
            const GridCell &cell = result.cells.cell(node);
            const int minutes = (22 * 60 + 10 * t) % (24 * 60);
            const QString clock = QStringLiteral("%1:%2").arg(minutes / 60, 2, 10, QLatin1Char('0')).arg(minutes % 60, 2, 10, QLatin1Char('0'));
            const QString street = nearestStreet(streets, QPointF((cell.col + 0.5) * result.cellSize, (cell.row + 0.5) * result.cellSize));
            const QStringList expected{QString::number(t), clock, QString::number(node), QStringLiteral("%1, %2").arg(cell.row).arg(cell.col),
                                       cell.zone ? QStringLiteral("yes") : QStringLiteral("no"), street};
            QCOMPARE(rows[t], expected);
        }
    }
    QCOMPARE(page.sheets.value(1).last().at(1), QStringLiteral("06:20")); // 22:00 + 500 min
    m_greedySheets = page.sheets;
    m_greedyConfigHash = configHash;
    // The PDF holds the same rows: every patrol's last row, as pdftotext -layout lines it up.
    const QString pdfLayout = run(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")}).simplified();
    for (int i = 1; i <= agents; ++i) {
        const QString last = page.sheets.value(i).last().join(QLatin1Char(' '));
        QVERIFY2(pdfLayout.contains(last), qPrintable(last));
    }
    QVERIFY(pdfText.contains(QStringLiteral("Config hash"))); // no "ﬁ" ligature in the PDF's text
}

void TestStudioReport::reportWithTrainingRun()
{
    // A tiny VDPPO run on the Mesa cells: its curves get a page, its scenario (N = 3) and seed (7)
    // are the report's.
    QTemporaryDir dir;
    const QString cellsPath = dir.filePath(QStringLiteral("cells.jsonl"));
    m_window->session()->result()->cells.writeJsonl(cellsPath);
    const QString runDir = dir.filePath(QStringLiteral("run"));
    Trainer(patrol::testing::tinySettings(cellsPath, runDir, 2)).run(nullptr);
    QVERIFY(QFile::exists(runDir + QStringLiteral("/config.json")));

    const QString base = m_dir.filePath(QStringLiteral("with-run"));
    ReportOptions options;
    options.runDir = runDir;
    QVERIFY(writeReport(base, options));
    const int agents = patrol::testing::tinySettings(cellsPath, runDir, 2).scenario.agents;
    const int steps = m_window->session()->project().scenario.steps;
    const int tableRows = m_window->evaluationDock()->model()->rowCount();
    const int perSheet = (steps + 1 + ReportWriter::kRouteRowsPerPage - 1) / ReportWriter::kRouteRowsPerPage;
    const int tablePages = tableRows > ReportWriter::kTableRowsBesideMap ? (tableRows + ReportWriter::kTableRowsPerPage - 1) / ReportWriter::kTableRowsPerPage : 0;
    const int expectedPages = 3 + tablePages + 1 + agents * perSheet;
    QCOMPARE(pdfPages(base + QStringLiteral(".pdf")), expectedPages);
    const QString pdfText = run(QStringLiteral("pdftotext"), {base + QStringLiteral(".pdf"), QStringLiteral("-")}).simplified();
    QVERIFY(pdfText.contains(QStringLiteral("Training curves")));
    QVERIFY(pdfText.contains(QStringLiteral("Seed 7")));
    QVERIFY(pdfText.contains(QStringLiteral("Route sheet: Patrol %1").arg(agents)));
    QVERIFY(!pdfText.contains(QStringLiteral("Route sheet: Patrol %1").arg(agents + 1)));
    const Html page = parseHtml(base + QStringLiteral(".html"));
    QVERIFY2(page.error.isEmpty(), qPrintable(page.error));
    QCOMPARE(page.images.size(), 5); // zone map, 3 training plots, replay map
    for (const char *name : {"training-reward.svg", "training-losses.svg", "training-coverage.svg"})
        QVERIFY(QFile::exists(ReportWriter::filesFolder(base + QStringLiteral(".html")) + QLatin1Char('/') + QLatin1String(name)));
    // The episode is the run's policy (sampling, seed 7, from its random start), as TrainedPolicy +
    // EvaluationRunner give it directly: step 0 is the start, steps 1..T the post-step route.
    QVERIFY(pdfText.contains(QStringLiteral("Replay map: VDPPO policy, episode 1")));
    const PatrolGraph graph(m_window->session()->result()->cells);
    EvaluationRequest request;
    request.scenario = patrol::testing::tinySettings(cellsPath, runDir, 2).scenario;
    request.scenario.steps = steps;
    request.episodes = 1;
    request.seed = 7;
    request.routes = RouteKind::PostStep;
    auto policy = TrainedPolicy::load(runDir, QString(), request.scenario, graph.observationSize(request.scenario), false);
    const EvaluationResult direct = EvaluationRunner::run(graph, request, *policy);
    // The one-line result with a learned row beside the greedy ones: each number is the best W3
    // of its rows with the report's N, as printed, in whole percent.
    {
        ReportContent content;
        content.scenario.agents = 3;
        content.table = m_window->evaluationDock()->model()->table();
        QCOMPARE(request.scenario.agents, 3);
        content.table.addRow(ComparisonRow::fromEvaluation(QStringLiteral("VDPPO"), QStringLiteral("3"), direct));
        std::optional<double> learned, greedy;
        for (const ComparisonRow &row : content.table.rows()) {
            if (row.agents != 3 || !row.w[0])
                continue;
            std::optional<double> &best = row.method == QLatin1String("Greedy") ? greedy : learned;
            best = std::max(best.value_or(0.0), std::round(*row.w[0] * 1000.0) / 1000.0);
        }
        QVERIFY(learned && greedy);
        const ReportWriter::Headline h = ReportWriter::headline(content);
        QCOMPARE(h.method, QStringLiteral("VDPPO"));
        QCOMPARE(h.learned, std::optional<int>(qRound(*learned * 100.0)));
        QCOMPARE(h.greedy, std::optional<int>(qRound(*greedy * 100.0)));
        QCOMPARE(h.text, QStringLiteral("VDPPO covers %1 % of the top 3 % crime cells per shift; the greedy baseline %2 %.")
                             .arg(*h.learned).arg(*h.greedy));
    }
    QCOMPARE(page.sheets.size(), agents);
    for (int i = 0; i < agents; ++i) {
        const QList<QStringList> &rows = page.sheets.value(i + 1);
        QCOMPARE(rows.size(), steps + 1);
        QCOMPARE(rows[0].at(2), QString::number(direct.runs[0].starts[size_t(i)]));
        QCOMPARE(rows[0].at(1), QStringLiteral("08:00"));
        for (int t = 1; t <= steps; ++t)
            QCOMPARE(rows[t].at(2), QString::number(direct.runs[0].routes[size_t(i)][size_t(t - 1)]));
        QCOMPARE(rows[steps].at(1), QStringLiteral("16:20"));
    }
    // The run's config is part of the hashed config.
    QFile config(ReportWriter::filesFolder(base + QStringLiteral(".html")) + QStringLiteral("/config.json"));
    QVERIFY(config.open(QIODevice::ReadOnly));
    QVERIFY(QJsonDocument::fromJson(config.readAll()).object().contains(QStringLiteral("run")));
    // A finished run is named plainly; the same run marked canceled is labelled so, with its env
    // steps (the last metrics line's) out of its budget (the settings' total_env_steps).
    const QString finished = QStringLiteral("VDPPO run %1").arg(QDir::toNativeSeparators(runDir));
    QVERIFY2(page.text.contains(finished), qPrintable(finished));
    QVERIFY(!page.text.contains(QStringLiteral("canceled:")));
    long long lastSteps = -1;
    {
        QFile metrics(runDir + QStringLiteral("/metrics.jsonl"));
        QVERIFY(metrics.open(QIODevice::ReadOnly));
        for (const QByteArray &line : metrics.readAll().split('\n')) {
            const QJsonObject o = QJsonDocument::fromJson(line).object();
            if (o.value(QStringLiteral("type")).toString() == QLatin1String("iteration"))
                lastSteps = std::max(lastSteps, static_cast<long long>(o.value(QStringLiteral("env_steps")).toDouble()));
        }
    }
    QVERIFY(lastSteps > 0);
    // The tiny run reached its budget; a budget twice as large makes it a run stopped half-way.
    const long long budget = 2 * patrol::testing::tinySettings(cellsPath, runDir, 2).learn.totalEnvSteps;
    QCOMPARE(lastSteps, budget / 2);
    {
        QFile runConfig(runDir + QStringLiteral("/config.json"));
        QVERIFY(runConfig.open(QIODevice::ReadOnly));
        QJsonObject o = QJsonDocument::fromJson(runConfig.readAll()).object();
        runConfig.close();
        QJsonObject learn = o.value(QStringLiteral("learn")).toObject();
        learn.insert(QStringLiteral("total_env_steps"), double(budget));
        o.insert(QStringLiteral("learn"), learn);
        QVERIFY(runConfig.open(QIODevice::WriteOnly | QIODevice::Truncate));
        runConfig.write(QJsonDocument(o).toJson());
    }
    RunStatusMarker canceled;
    canceled.status = RunStatus::Canceled;
    RunFolder(runDir).writeStatus(canceled);
    const QString canceledBase = m_dir.filePath(QStringLiteral("canceled-run"));
    QVERIFY(writeReport(canceledBase, options));
    const QString label = QStringLiteral("VDPPO run %1, canceled: %2 of its %3 environment steps").arg(QDir::toNativeSeparators(runDir)).arg(lastSteps).arg(budget);
    const Html canceledPage = parseHtml(canceledBase + QStringLiteral(".html"));
    QVERIFY2(canceledPage.text.contains(label), qPrintable(label));
    QVERIFY2(run(QStringLiteral("pdftotext"), {canceledBase + QStringLiteral(".pdf"), QStringLiteral("-")}).simplified().contains(label), qPrintable(label));
}

void TestStudioReport::longShiftSpansPages()
{
    // ReportBuilder + ReportWriter without the window: a 12-hour shift (T = 72) has 73 rows per
    // patrol, more than a page holds, so each route sheet takes two pages.
    ReportRequest request = greedyRequest(QStringLiteral("Long shift"), 2);
    request.grid.steps = 72;
    {
        // No table given: the episode's own greedy row.
        const ReportContent alone = ReportBuilder::build(request);
        QCOMPARE(alone.table.rows().size(), size_t{1});
        QCOMPARE(alone.table.rows()[0].agents, 2);
    }
    // A table longer than fits above the replay map (the greedy for N = 1..10): pages of its own.
    const PatrolGraph graph(m_window->session()->result()->cells);
    for (int n = 1; n <= 10; ++n) {
        EvaluationRequest eval;
        eval.scenario.agents = n;
        eval.scenario.lineOfSight = GreedyPolicy::kGreedyLineOfSight;
        eval.scenario.start = StartMode::Best;
        eval.episodes = 1;
        eval.routes = RouteKind::StartAndPostStep;
        GreedyPolicy greedy;
        request.table.addRow(ComparisonRow::fromEvaluation(QStringLiteral("Greedy"), QStringLiteral("Greedy"), EvaluationRunner::run(graph, eval, greedy)));
    }
    QVERIFY(request.table.rows().size() > size_t(ReportWriter::kTableRowsBesideMap));
    const ReportContent content = ReportBuilder::build(request);
    QCOMPARE(content.routeSheets.size(), size_t{2});
    QCOMPARE(content.routeSheets[0].rows.size(), size_t{73});
    QCOMPARE(content.table.rows().size(), size_t{10});
    QVERIFY(73 > ReportWriter::kRouteRowsPerPage);
    const ReportWriter writer(content, m_window->mapView()->renderer());
    const QString pdf = m_dir.filePath(QStringLiteral("long.pdf"));
    writer.writePdf(pdf);
    const int perSheet = (73 + ReportWriter::kRouteRowsPerPage - 1) / ReportWriter::kRouteRowsPerPage;
    QCOMPARE(perSheet, 2);
    const int tablePages = (10 + ReportWriter::kTableRowsPerPage - 1) / ReportWriter::kTableRowsPerPage;
    QCOMPARE(pdfPages(pdf), 2 + tablePages + 1 + 2 * perSheet);
    const QString text = run(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")}).simplified();
    QVERIFY(text.contains(QStringLiteral("Route sheet: Patrol 2 (continued)")));
    QVERIFY(text.contains(QStringLiteral("20:00"))); // 08:00 + 72 · 10 min
}

void TestStudioReport::failedHtmlKeepsThePreviousReport()
{
    // The HTML's folder is swapped in whole: a write that fails half-way (here the cells file to
    // copy is missing, after the maps are written) leaves the previous report and its folder as
    // they were, and no staging folder behind.
    ReportRequest request = greedyRequest(QStringLiteral("Zone 1"), 2);
    const ReportWriter writer(ReportBuilder::build(request), m_window->mapView()->renderer());
    request.scenario.agents = 3; // another report: another config.json
    const ReportWriter other(ReportBuilder::build(request), m_window->mapView()->renderer());
    QVERIFY(other.content().reproducibility.configJson != writer.content().reproducibility.configJson);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString html = dir.filePath(QStringLiteral("kept.html"));
    writer.writeHtml(html);
    const QString folder = ReportWriter::filesFolder(html);
    const QStringList files = QDir(folder).entryList(QDir::Files);
    QVERIFY(files.contains(QStringLiteral("zone-map.svg")) && files.contains(QStringLiteral("config.json")));
    const QByteArray page = readAll(html);
    const QByteArray config = readAll(folder + QStringLiteral("/config.json"));
    const QString missing = dir.filePath(QStringLiteral("no-such-cells.jsonl"));
    for (const QString &target : {html, dir.filePath(QStringLiteral("fresh.html"))}) {
        try {
            other.writeHtml(target, missing);
            QFAIL("a missing cells file was accepted");
        } catch (const PatrolError &e) {
            QVERIFY2(e.message().contains(QStringLiteral("no-such-cells.jsonl cannot be read")), qPrintable(e.message()));
        }
    }
    QCOMPARE(QDir(folder).entryList(QDir::Files), files);
    QCOMPARE(readAll(folder + QStringLiteral("/config.json")), config); // not the other report's
    QCOMPARE(readAll(html), page);
    // Nothing of the failed fresh report, and no staging folder.
    QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
             (QStringList{QStringLiteral("kept.html"), QStringLiteral("kept_files")}));
}

void TestStudioReport::cliReportMatchesStudio()
{
    // `patrol report` on the project file with greedyReport's settings: the same route sheets and
    // the same config hash (the config holds no paths), and the pages of the same layout rules
    // (the CLI has no comparison table of its own: one row, above the replay map).
    QVERIFY(!m_greedySheets.isEmpty());
    const QString base = m_dir.filePath(QStringLiteral("cli-report"));
    QProcess p;
    p.start(TestPaths::binaryDir(u"/patrol"),
            {QStringLiteral("report"), QStringLiteral("--project"), TestPaths::resources(u"/samples/mesa/mesa.patrolproj"),
             QStringLiteral("--out"), base + QStringLiteral(".pdf"), QStringLiteral("--agents"), QStringLiteral("3"), QStringLiteral("--init"),
             QStringLiteral("best"), QStringLiteral("--seed"), QStringLiteral("11"), QStringLiteral("--shift-start"), QStringLiteral("22:00")});
    QVERIFY(p.waitForFinished(120000));
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    const int agents = 3, steps = 50;
    const int perSheet = (steps + 1 + ReportWriter::kRouteRowsPerPage - 1) / ReportWriter::kRouteRowsPerPage;
    QCOMPARE(pdfPages(base + QStringLiteral(".pdf")), 2 + 1 + agents * perSheet);
    const Html page = parseHtml(base + QStringLiteral(".html"));
    QVERIFY2(page.error.isEmpty(), qPrintable(page.error));
    QCOMPARE(page.sheets, m_greedySheets);
    QCOMPARE(sha256(ReportWriter::filesFolder(base + QStringLiteral(".html")) + QStringLiteral("/config.json")), m_greedyConfigHash);
    QVERIFY(page.text.contains(QStringLiteral("sha256 ") + m_greedyConfigHash));

    // A bad option fails with one clear line and writes nothing.
    QProcess bad;
    bad.start(TestPaths::binaryDir(u"/patrol"), {QStringLiteral("report"), QStringLiteral("--out"), m_dir.filePath(QStringLiteral("bad"))});
    QVERIFY(bad.waitForFinished(60000));
    QCOMPARE(bad.exitCode(), 1);
    QVERIFY(QString::fromUtf8(bad.readAllStandardError()).contains(QStringLiteral("--project")));
    QVERIFY(!QFile::exists(m_dir.filePath(QStringLiteral("bad.pdf"))));
}

void TestStudioReport::noGridIsRefused()
{
    MainWindow *window = studio::testing::newTestWindow({});
    // File > Report… is the studio's way in.
    auto *action = window->findChild<QAction *>(QStringLiteral("actionReport"));
    QVERIFY(action);
    QCOMPARE(action->shortcut(), QKeySequence(QStringLiteral("Ctrl+Shift+P")));
    QSignalSpy failed(window, &MainWindow::errorReported);
    QVERIFY(!window->writeReport(m_dir.filePath(QStringLiteral("nothing"))));
    QCOMPARE(failed.size(), 1);
    QVERIFY(failed.first().first().toString().contains(QStringLiteral("grid")));
    QVERIFY(!QFile::exists(m_dir.filePath(QStringLiteral("nothing.pdf"))));
    delete window;
}

void TestStudioReport::projectNameIsFilledIn_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("projectPath");
    QTest::addColumn<QString>("expected");
    QTest::newRow("the project's own name") << QStringLiteral("Mesa, Arizona (GeoDaNet sample)") << QString()
                                            << QStringLiteral("Mesa, Arizona (GeoDaNet sample)");
    QTest::newRow("no name: the file's") << QString() << QStringLiteral("/data/Gothenburg centre.patrolproj") << QStringLiteral("Gothenburg centre");
    QTest::newRow("no name, never saved") << QString() << QString() << QStringLiteral("Untitled");
}

void TestStudioReport::projectNameIsFilledIn()
{
    QFETCH(QString, name);
    QFETCH(QString, projectPath);
    QFETCH(QString, expected);
    StudioProject project = m_window->session()->project();
    project.name = name;
    ReportOptions options;
    options.useRun = false;
    options.projectPath = projectPath;
    const ReportRequest request = ReportRequestFactory::fromProject(project, m_window->session()->result(), TrainerSettings(),
                                                                    ComparisonTable(), QString(), options);
    QCOMPARE(request.projectName, expected);
    QCOMPARE(ReportBuilder::build(request).projectName, expected);
}

QTEST_MAIN(TestStudioReport)
#include "TestStudioReport.moc"
