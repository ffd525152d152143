#pragma once

#include "TeachingStep.h"

#include <QObject>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

namespace patrol::studio {

class EvaluationDock;
class ReplayDock;
class StudioSession;
class TrainingDock;
struct ReplaySource;

// The guided class demonstration of teaching mode: data, zone, grid, greedy, a short training, replay,
// comparison and the best possible (the planner's upper bound), each step explained and done by the studio on request ("Do it") through the
// session and the docks it drives, or by hand (a drawn zone, a started training: the lesson notices).
// The data is the bundled Mesa sample or, without any data files, the classroom synthetic city.
class TeachingLesson : public QObject
{
    Q_OBJECT
public:
    enum class Source { MesaSample, SyntheticCity };

    // What the lesson drives: the session's project and grid, and the three docks whose panels
    // the class watches. maySwitchProject offers to save unsaved changes before the lesson's
    // project replaces them (false: the user canceled); unset, the lesson just replaces them.
    struct Studio
    {
        StudioSession *session = nullptr;
        TrainingDock *training = nullptr;
        ReplayDock *replay = nullptr;
        EvaluationDock *evaluation = nullptr;
        std::function<bool()> maySwitchProject;
    };

    explicit TeachingLesson(Studio studio, QObject *parent = nullptr);

    const std::vector<TeachingStep> &steps() const { return m_steps; }
    int current() const { return m_current; }
    Source source() const { return m_source; }
    // Where the synthetic city is written (default: the application's data folder).
    void setWorkFolder(const QString &folder) { m_workFolder = folder; }
    const QString &workFolder() const { return m_workFolder; }
    // Budget of the short training step, in env steps (default 300,000: about a minute here).
    void setTrainingBudget(long long envSteps) { m_trainingBudget = envSteps; }
    long long trainingBudget() const { return m_trainingBudget; }
    // The trained run of the lesson (empty until the training step has started one).
    const QString &runDir() const { return m_runDir; }
    QString lastError() const { return m_lastError; }
    // Whether the Mesa sample's data files are present (scripts/setup.sh fetches them).
    static bool mesaAvailable();
    static QString mesaProjectPath();

public Q_SLOTS:
    void setSource(patrol::studio::TeachingLesson::Source source);
    void setCurrent(int step);
    void next();
    void back();
    // Performs the current step; false (and failed()) when it cannot be done yet.
    bool performCurrent();
    // One environment step forward / back in the replay (greedy or trained step).
    void stepEnvironment();
    void stepEnvironmentBack();

Q_SIGNALS:
    void currentChanged(int step);
    void stepDone(int step);
    void failed(const QString &message);

private:
    void buildSteps();
    void markDone(TeachingStep::Id id);
    bool fail(const QString &message);
    bool openData();
    bool openZone();
    bool buildGrid();
    bool showGreedy();
    bool startTraining();
    bool showTrainedReplay();
    void showReplay(const ReplaySource &source, TeachingStep::Id step);
    bool compare();
    bool planBound();
    // The Evaluation dock on the lesson's N, L and best start, with or without the planner's rows.
    bool evaluateFromBestStart(bool withPlanner);
    QString syntheticCityPath() const;

    Studio m_studio;
    std::vector<TeachingStep> m_steps;
    int m_current = 0;
    Source m_source = Source::MesaSample;
    QString m_workFolder;
    long long m_trainingBudget = 300'000;
    QString m_runDir;
    QString m_lastError;
    std::optional<TeachingStep::Id> m_pendingReplay; // the step a requested replay completes
};

} // namespace patrol::studio
