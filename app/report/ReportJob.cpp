#include "ReportJob.h"

#include "PartialFolder.h"
#include "PatrolError.h"
#include "TrainingCurves.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "eval/PolicyChoice.h"
#include "learn/RunFolder.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace patrol::studio {

namespace {

QString basePath(const QString &path)
{
    const QFileInfo info(path);
    const QString suffix = info.suffix().toLower();
    if (suffix == QLatin1String("pdf") || suffix == QLatin1String("html") || suffix == QLatin1String("htm"))
        return info.absoluteDir().filePath(info.completeBaseName());
    return info.absoluteFilePath();
}

} // namespace

QString ReportJob::pdfPath(const QString &path)
{
    return basePath(path) + QStringLiteral(".pdf");
}

QString ReportJob::htmlPath(const QString &path)
{
    return basePath(path) + QStringLiteral(".html");
}

bool ReportJob::applyRun(const QString &runDir, ReportRequest &request)
{
    const RunFolder folder(runDir);
    if (!QFile::exists(folder.configPath()))
        return false;
    QJsonObject o;
    try {
        o = folder.readConfig();
    } catch (const PatrolError &) {
        return false;
    }
    request.scenario = ScenarioConfig::fromJson(o.value(QStringLiteral("scenario")).toObject());
    request.seed = o.value(QStringLiteral("seed")).toString().toULongLong();
    request.runMethod = o.value(QStringLiteral("learn")).toObject().value(QStringLiteral("algorithm")).toString().toUpper();
    request.runDir = QFileInfo(runDir).absoluteFilePath();
    return true;
}

ReportRequest ReportJob::projectRequest(const StudioProject &project, int zone)
{
    ReportRequest request;
    request.projectName = project.name;
    if (zone >= 0 && zone < static_cast<int>(project.zones.size())) {
        request.zoneName = project.zones[static_cast<size_t>(zone)].name;
        request.zone = project.zones[static_cast<size_t>(zone)].source;
    }
    request.streets = project.streets;
    request.backgrounds = project.backgrounds;
    request.crimes = project.crimes;
    request.grid = project.scenario;
    request.filter = project.filter;
    return request;
}

ReportCurves ReportJob::runCurves(const QString &runDir)
{
    if (runDir.isEmpty())
        return {};
    TrainingCurves curves;
    curves.load(runDir);
    return ReportWriter::renderCurves(curves);
}

int ReportJob::write(ReportRequest request, const MapRenderer &renderer, const ReportCurves &curves, const QString &pdf, const QString &html,
                     Feedback *feedback)
{
    // The HTML's folder is staged: a failed or cancelled report leaves the previous one whole.
    PartialFolder files(ReportWriter::filesFolder(html), QStringLiteral("report %1").arg(html));
    request.cellsPath = QDir(files.path()).filePath(QStringLiteral("cells.jsonl"));
    if (!request.evaluation && !request.runDir.isEmpty() && QFile::exists(RunFolder(request.runDir).checkpointPath())) {
        // The chosen run's episode: its policy (sampling) from its start, one episode.
        const PatrolGraph graph(request.result->cells);
        ScenarioConfig scenario = request.scenario;
        scenario.steps = request.grid.steps;
        scenario.validate(graph.zoneNodeCount());
        const PolicyChoice trained = PolicyChoice::trained(PolicySpec::trained(request.runDir), scenario, graph);
        const EvaluationRequest eval = trained.evaluationRequest(request.seed, 1);
        request.evaluation = EvaluationRunner::run(graph, eval, *trained.policy, feedback);
        request.evaluationMethod = trained.method;
    }
    ReportContent content = ReportBuilder::build(request, feedback);
    const ReportWriter writer(std::move(content), renderer, curves);
    writer.writePdf(pdf);
    writer.writeHtml(html, files, request.cellsPath);
    return writer.pageCount();
}

} // namespace patrol::studio
