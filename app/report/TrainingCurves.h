#pragma once

#include <QJsonObject>
#include <QObject>
#include <QVector>

namespace patrol::studio {

// The series of a training run, fed with the trainer's records (iteration, timing, evaluation and
// baseline, see core/learn/TrainingRecords.h), for the training panel's plots. A record is stored
// at once; the plots redraw from here on their own timer.
class TrainingCurves : public QObject
{
    Q_OBJECT
public:
    explicit TrainingCurves(QObject *parent = nullptr);

    // Per iteration, against env steps.
    QVector<double> steps, rewardMean, rewardMin, rewardMax, policyLoss, valueLoss, entropy, kl;
    // Per periodic evaluation.
    QVector<double> evalSteps, w3, w5, w10, w20;
    // The greedy baseline of the scenario (NaN until its record arrives).
    double baselineW[4];
    // From the timing records: the last rate and the wall time of the run.
    double envStepsPerSecond = 0.0;
    double wallSeconds = 0.0;

    int records() const { return m_records; }
    void clear();
    // Returns false for a record of an unknown type (left out).
    bool add(const QJsonObject &record);
    // Reads a run folder's metrics.jsonl (and timing.jsonl), e.g. to reopen a finished run.
    // Returns the number of records read; a missing file reads as none.
    int load(const QString &runDir);

Q_SIGNALS:
    void recordAdded(const QString &type);
    void cleared();

private:
    int m_records = 0;
};

} // namespace patrol::studio
