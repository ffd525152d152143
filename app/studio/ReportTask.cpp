#include "ReportTask.h"

#include "EvaluationDock.h"
#include "ComparisonTableModel.h"
#include "Feedback.h"
#include "MainWindow.h"
#include "MapView.h"
#include "PatrolError.h"
#include "ReportWriter.h"
#include "TrainingCurves.h"
#include "TrainingDock.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "env/PatrolPolicy.h"
#include "learn/TrainedRunLoader.h"
#include "report/ReportBuilder.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QJsonDocument>
#include <QtConcurrent/QtConcurrentRun>

namespace patrol::studio {

namespace {

struct Outcome
{
    QString error;
    int pages = 0;
};

QString basePath(const QString &path)
{
    const QFileInfo info(path);
    const QString suffix = info.suffix().toLower();
    if (suffix == QLatin1String("pdf") || suffix == QLatin1String("html") || suffix == QLatin1String("htm"))
        return info.absoluteDir().filePath(info.completeBaseName());
    return info.absoluteFilePath();
}

} // namespace

ReportTask::ReportTask(MainWindow *window)
    : QObject(window)
    , m_window(window)
{
}

ReportTask::~ReportTask()
{
    cancel();
    for (auto *watcher : findChildren<QFutureWatcher<Outcome> *>()) {
        watcher->disconnect(this);
        watcher->waitForFinished();
    }
}

QString ReportTask::pdfPath(const QString &path)
{
    return basePath(path) + QStringLiteral(".pdf");
}

QString ReportTask::htmlPath(const QString &path)
{
    return basePath(path) + QStringLiteral(".html");
}

void ReportTask::cancel()
{
    if (m_feedback)
        m_feedback->cancel();
}

bool ReportTask::applyRun(const QString &runDir, ReportRequest &request)
{
    QFile config(QDir(runDir).filePath(QStringLiteral("config.json")));
    if (!config.open(QIODevice::ReadOnly))
        return false;
    const QJsonObject o = QJsonDocument::fromJson(config.readAll()).object();
    request.scenario = ScenarioConfig::fromJson(o.value(QStringLiteral("scenario")).toObject());
    request.seed = o.value(QStringLiteral("seed")).toString().toULongLong();
    request.runMethod = o.value(QStringLiteral("learn")).toObject().value(QStringLiteral("algorithm")).toString().toUpper();
    request.runDir = QFileInfo(runDir).absoluteFilePath();
    return true;
}

ReportCurves ReportTask::runCurves(const QString &runDir)
{
    TrainingCurves curves;
    curves.load(runDir);
    return ReportWriter::renderCurves(curves);
}

int ReportTask::write(ReportRequest request, const MapRenderer &renderer, const ReportCurves &curves, const QString &pdf, const QString &html,
                      Feedback *feedback)
{
    const QString folder = ReportWriter::filesFolder(html);
    if (!QDir().mkpath(folder))
        throw PatrolError(QStringLiteral("report %1: the folder %2 cannot be created").arg(html, folder));
    request.cellsPath = QDir(folder).filePath(QStringLiteral("cells.jsonl"));
    if (!request.evaluation && !request.runDir.isEmpty() && QFile::exists(QDir(request.runDir).filePath(QStringLiteral("checkpoint.pt")))) {
        // The chosen run's episode: its policy (sampling) from its start, one episode.
        const PatrolGraph graph(request.result->cells);
        EvaluationRequest eval;
        eval.scenario = request.scenario;
        eval.scenario.steps = request.grid.steps;
        eval.scenario.validate(graph.zoneNodeCount());
        eval.routes = RouteKind::PostStep; // §6.1: MARL routes are the post-step nodes
        eval.episodes = 1;
        eval.seed = request.seed;
        TrainedRun trained = loadTrainedRun(request.runDir, eval.scenario, graph);
        request.evaluation = EvaluationRunner::run(graph, eval, *trained.policy, feedback);
        request.evaluationMethod = trained.method;
    }
    ReportContent content = ReportBuilder::build(request, feedback);
    const ReportWriter writer(std::move(content), renderer, curves);
    writer.writePdf(pdf);
    writer.writeHtml(html, request.cellsPath);
    return writer.pageCount();
}

bool ReportTask::start(const QString &path, const ReportOptions &options)
{
    if (m_running) {
        Q_EMIT failed(tr("Report: a report is being written; wait for it to finish"));
        return false;
    }
    const std::shared_ptr<const GridBuildResult> result = m_window->result();
    if (!result || result->cells.zoneNodeCount() == 0) {
        Q_EMIT failed(tr("Report: there is no grid with zone cells yet; build the grid first"));
        return false;
    }
    const StudioProject &project = m_window->project();
    ReportRequest request;
    request.projectName = project.name;
    request.zoneName = result->zone.name;
    if (project.selectedZone >= 0 && project.selectedZone < static_cast<int>(project.zones.size())) {
        const ProjectZone &zone = project.zones[static_cast<size_t>(project.selectedZone)];
        if (!zone.name.isEmpty())
            request.zoneName = zone.name;
        request.zone = zone.source;
    }
    request.streets = project.streets;
    request.crimes = project.crimes;
    request.grid = project.scenario;
    request.filter = project.filter;
    request.result = result;
    const TrainerSettings settings = m_window->trainingDock()->settings();
    request.scenario = settings.scenario;
    request.seed = settings.seed;
    request.table = m_window->evaluationDock()->model()->table();
    request.shiftStart = options.shiftStart;

    // The chosen run: its scenario, seed and curves.
    QString runDir = options.runDir;
    if (runDir.isEmpty() && options.useRun)
        runDir = m_window->trainingDock()->currentRunDir();
    ReportCurves curves;
    if (options.useRun && !runDir.isEmpty()) {
        if (!applyRun(runDir, request)) {
            if (!options.runDir.isEmpty()) {
                Q_EMIT failed(tr("Report: the run folder %1 has no readable config.json").arg(runDir));
                return false;
            }
            // The Training dock's run folder before its first record: no run yet.
        } else {
            curves = runCurves(runDir); // QCustomPlot: on the GUI thread
        }
    }
    if (options.agents)
        request.scenario.agents = *options.agents;
    if (options.start)
        request.scenario.start = *options.start;
    if (options.seed)
        request.seed = *options.seed;

    const QString pdf = pdfPath(path), html = htmlPath(path);
    const MapRenderer renderer = m_window->mapView()->renderer();

    auto *feedback = new Feedback(this);
    m_feedback = feedback;
    connect(feedback, &Feedback::progressChanged, this, &ReportTask::progressChanged);
    auto *watcher = new QFutureWatcher<Outcome>(this);
    connect(watcher, &QFutureWatcher<Outcome>::finished, this, [this, watcher, feedback, pdf, html] {
        const Outcome outcome = watcher->result();
        watcher->deleteLater();
        feedback->deleteLater();
        m_running = false;
        if (outcome.error.isEmpty())
            Q_EMIT finished(pdf, html, outcome.pages);
        else
            Q_EMIT failed(outcome.error);
    });
    m_running = true;
    watcher->setFuture(QtConcurrent::run([request, renderer, curves, feedback, pdf, html]() -> Outcome {
        Outcome outcome;
        try {
            outcome.pages = write(request, renderer, curves, pdf, html, feedback);
        } catch (const PatrolError &e) {
            outcome.error = e.message();
        } catch (const std::exception &e) {
            outcome.error = QString::fromUtf8(e.what());
        }
        return outcome;
    }));
    return true;
}

} // namespace patrol::studio
