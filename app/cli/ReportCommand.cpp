#include "ReportCommand.h"

#include "EvaluateCommand.h"
#include "PatrolError.h"
#include "grid/GridBuilder.h"
#include "ReportJob.h"
#include "MapRenderer.h"
#include "studio/BackgroundLoader.h"
#include "StudioProject.h"

#include <QTextStream>
#include <QTime>

#include <memory>
#include <optional>

namespace patrol::cli {

QString ReportCommand::usage()
{
    return QStringLiteral(
        "Usage: patrol report --project FILE.patrolproj --out PATH [options]\n\n"
        "Writes PATH.pdf (A4) and PATH.html with PATH_files/ (SVG maps and plots, config.json,\n"
        "cells.jsonl), as the studio's File > Report: the scenario, the data sources with their\n"
        "attributions, the zone map with the heat map, the grid statistics, the training curves of\n"
        "--run, the coverage table, the replay map of one episode, one route sheet per patrol and\n"
        "the reproducibility block (version, seed, config and data sha256).\n\n"
        "Options:\n"
        "  --project FILE     the studio project (required)\n"
        "  --out PATH         where to write (a .pdf or .html suffix is dropped) (required)\n"
        "  --zone NAME        the zone to report on (default: the project's selected zone)\n"
        "  --run DIR          a trained run: its curves, scenario, seed and one episode of its policy\n"
        "  --agents N --init best|random|hybrid --los L --nu V --eta V --alpha V\n"
        "                     the scenario (default: the run's, else N = 5 from the best start)\n"
        "  --seed S           seed of the episode (default: the run's, else 1)\n"
        "  --shift-start HH:mm  clock time of step 0 on the route sheets (default 08:00)\n");
}

int ReportCommand::run(const QStringList &args)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (args.contains(QLatin1String("--help")) || args.contains(QLatin1String("-h"))) {
        out << usage();
        return 0;
    }
    try {
        QString projectPath, outPath, zoneName, runDir;
        ScenarioConfig scenario;
        scenario.start = StartMode::Best;
        bool scenarioGiven = false;
        std::optional<uint64_t> seed;
        QTime shiftStart(8, 0);
        for (int k = 0; k < args.size(); ++k) {
            const QString a = args[k];
            if (EvaluateCommand::parseScenarioFlag(args, k, scenario)) {
                scenarioGiven = true;
            } else if (a == QLatin1String("--project")) {
                projectPath = EvaluateCommand::takeValue(args, k);
            } else if (a == QLatin1String("--out")) {
                outPath = EvaluateCommand::takeValue(args, k);
            } else if (a == QLatin1String("--zone")) {
                zoneName = EvaluateCommand::takeValue(args, k);
            } else if (a == QLatin1String("--run")) {
                runDir = EvaluateCommand::takeValue(args, k);
            } else if (a == QLatin1String("--seed")) {
                seed = static_cast<uint64_t>(EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 0));
            } else if (a == QLatin1String("--shift-start")) {
                const QString v = EvaluateCommand::takeValue(args, k);
                shiftStart = QTime::fromString(v, QStringLiteral("HH:mm"));
                if (!shiftStart.isValid())
                    throw PatrolError(QStringLiteral("--shift-start: expected a clock time HH:mm such as 22:00, got \"%1\"").arg(v));
            } else {
                throw PatrolError(QStringLiteral("%1: unknown option (see patrol report --help)").arg(a));
            }
        }
        if (projectPath.isEmpty())
            throw PatrolError(QStringLiteral("--project: the project file is required"));
        if (outPath.isEmpty())
            throw PatrolError(QStringLiteral("--out: the output path is required"));

        const studio::StudioProject project = studio::StudioProject::load(projectPath);
        int zone = project.selectedZone;
        if (!zoneName.isEmpty()) {
            zone = -1;
            for (size_t z = 0; z < project.zones.size(); ++z)
                if (project.zones[z].name == zoneName)
                    zone = static_cast<int>(z);
            if (zone < 0)
                throw PatrolError(QStringLiteral("--zone %1: the project %2 has no zone of that name").arg(zoneName, projectPath));
        }
        if (zone < 0 || zone >= static_cast<int>(project.zones.size()))
            throw PatrolError(QStringLiteral("--project %1: the project has no zone to report on").arg(projectPath));
        const studio::ProjectZone &projectZone = project.zones[static_cast<size_t>(zone)];

        ReportRequest request = studio::ReportJob::projectRequest(project, zone);
        request.shiftStart = shiftStart;
        request.scenario = scenario;
        if (!runDir.isEmpty()) {
            const ScenarioConfig given = scenario;
            if (!studio::ReportJob::applyRun(runDir, request))
                throw PatrolError(QStringLiteral("--run %1: not a trained run folder (no readable config.json)").arg(runDir));
            if (scenarioGiven) // flags override the run's scenario (N and L must still match its network)
                request.scenario = given;
        }
        if (seed)
            request.seed = *seed;

        err << "patrol report: building the grid of zone \"" << projectZone.name << "\"\n";
        err.flush();
        auto result = std::make_shared<GridBuildResult>(GridBuilder::build(project.gridRequest(zone)));
        if (result->zone.name.isEmpty())
            result->zone.name = projectZone.name;
        request.result = result;

        MapRenderer renderer;
        renderer.setResult(result);
        renderer.setStyle(project.style);
        renderer.setZones({result->zone});
        renderer.setSelectedZone(0);
        if (!project.backgrounds.empty()) {
            // The map shows the project's background layers as the studio does; one that cannot be
            // read is left out with a note, as the studio leaves it blank.
            studio::BackgroundLoader backgrounds;
            backgrounds.setPlace(result->epsg, studio::BackgroundLoader::areaAround(*result));
            backgrounds.setSources(project.backgrounds);
            backgrounds.waitForFinished();
            for (const MapBackground &b : backgrounds.backgrounds())
                if (!b.error.isEmpty())
                    err << "patrol report: note: " << b.error << "\n";
            renderer.setBackgrounds(backgrounds.backgrounds());
        }
        const studio::ReportCurves curves = studio::ReportJob::runCurves(request.runDir);

        const QString pdf = studio::ReportJob::pdfPath(outPath), html = studio::ReportJob::htmlPath(outPath);
        const int pages = studio::ReportJob::write(request, renderer, curves, pdf, html);
        out << pdf << " (" << pages << " pages)\n" << html << "\n";
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol report: " << e.message() << "\n";
        return 1;
    }
}

} // namespace patrol::cli
