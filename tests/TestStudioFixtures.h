#pragma once
// Shared fixtures of the studio tests: a fake grid builder and a small project file.

#include "Feedback.h"
#include "PatrolError.h"
#include "studio/GridBuildTask.h"
#include "studio/DataImporter.h"
#include "studio/MainWindow.h"
#include "studio/StudioSession.h"
#include "studio/ZoneEditor.h"
#include "studio/ZoneListModel.h"

#include <QFile>
#include <QTemporaryDir>
#include <QThread>

#include <atomic>
#include <chrono>
#include <thread>

namespace patrol::studio::testing {

// What the fake builder saw, written from the worker thread.
struct BuildLog
{
    std::atomic<int> calls{0};
    std::atomic<bool> offGuiThread{false};
    std::atomic<double> cellSize{0.0};
    std::atomic<bool> waitForCancel{false};
};

// A hand-built result in EPSG:32612 around easting 500000 (the zone's central meridian, -111°):
// two zone cells, row 74000 cols 10000-10001 (x [500000, 500100), y [3700000, 3700050)), est 0
// and 100, and a square zone around them. Statistics as a real build would report them.
inline GridBuildResult fakeResult(double cellSize)
{
    GridBuildResult r;
    r.epsg = 32612;
    r.cellSize = cellSize;
    std::vector<GridCell> cells(2);
    cells[0] = {0, 74000, 10000, true, true, {{74000, 10001}}, 0, 0.0};
    cells[1] = {1, 74000, 10001, true, true, {{74000, 10000}}, 2, 100.0};
    r.cells = CellTable(std::move(cells));
    r.zone.name = QStringLiteral("Z");
    r.zone.rings = {{QPointF(499990, 3699990), QPointF(500110, 3699990), QPointF(500110, 3700060), QPointF(499990, 3700060)}};
    r.streets.push_back({{{QPointF(499990, 3700025), QPointF(500110, 3700025)}}, QString()});
    r.crimes = {{QPointF(500070, 3700030), QString(), QString()}, {QPointF(500080, 3700020), QString(), QString()}};
    r.snappedCrimes = {{QPointF(500070, 3700025), 5.0, CrimeFate::Kept, 1}, {QPointF(500080, 3700025), 5.0, CrimeFate::Kept, 1}};
    GridStatistics &s = r.statistics;
    s.workingCrs = QStringLiteral("EPSG:32612");
    s.keptNodes = 2;
    s.zoneNodes = 2;
    s.edges = 1;
    s.zoneAreaKm2 = 0.0084;
    s.crimePoints = 2;
    s.crimesKept = 2;
    s.crimesInZoneNodes = 2;
    return r;
}

inline GridBuildTask::Function fakeBuilder(BuildLog *log, QThread *guiThread)
{
    return [log, guiThread](const GridRequest &request, Feedback *feedback) {
        ++log->calls;
        log->offGuiThread = QThread::currentThread() != guiThread;
        log->cellSize = request.parameters.cellSize;
        feedback->setProgress(50);
        if (log->waitForCancel) {
            // Until canceled (at most 10 s, so a broken cancel fails the test instead of hanging).
            for (int i = 0; i < 1000 && !feedback->isCanceled(); ++i)
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            throw PatrolError(QStringLiteral("canceled"));
        }
        return fakeResult(request.parameters.cellSize);
    };
}

// A main window for the offscreen tests: the given builder, no dialogs, no saved window state,
// shown at 1200 x 800. The caller owns it and waits for it to be exposed.
inline MainWindow *newTestWindow(GridBuildTask::Function builder)
{
    StudioOptions options;
    options.builder = std::move(builder);
    options.showDialogs = false;
    options.restoreWindowState = false;
    auto *window = new MainWindow(options);
    window->resize(1200, 800);
    window->show();
    return window;
}

inline QString writeProject(const QTemporaryDir &dir, const QByteArray &extra = {})
{
    const QString path = dir.filePath(QStringLiteral("test.patrolproj"));
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(R"({"format": "patrolstudio-project", "version": 1, "name": "Fake city",
               "streets": {"path": "streets.shp"}, "crimes": {"path": "crimes.shp"},
               "zones": [{"name": "Z", "path": "zone.geojson"}],
               "scenario": {"cell_size": 50, "steps": 50, "snap_distance": 100})" + extra + "}");
    return path;
}


} // namespace patrol::studio::testing
