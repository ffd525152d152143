#include "SweepFolder.h"

#include "PatrolError.h"
#include "SafeWrite.h"
#include "learn/RunFolder.h"
#include "learn/RunSummary.h"
#include "learn/Trainer.h"
#include "learn/TrainerArguments.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace patrol {

namespace {

QJsonObject readSweepJson(const QString &path, const QString &what)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("%1: cannot read %2: %3").arg(path, what, file.errorString()));
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        throw PatrolError(QStringLiteral("%1: %2 is not a JSON object").arg(path, what));
    return doc.object();
}

std::optional<QJsonObject> readOptionalSweepJson(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return std::nullopt;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll());
    if (!doc.isObject())
        return std::nullopt;
    return doc.object();
}

// Whether another process holds the run folder's training lock, without taking it (a probe that
// took the exclusive lock could make a starting training fail).
bool runLockIsHeld(const QString &dir)
{
    const QByteArray native = QFile::encodeName(RunFolderLock::lockPath(dir));
    const int fd = ::open(native.constData(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0)
        return false;
    const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0;
    ::close(fd);
    return held;
}

} // namespace

QString toString(SweepRunState state)
{
    switch (state) {
    case SweepRunState::Done: return QStringLiteral("done");
    case SweepRunState::Running: return QStringLiteral("running");
    case SweepRunState::Partial: return QStringLiteral("partial");
    case SweepRunState::Failed: return QStringLiteral("failed");
    case SweepRunState::Missing: return QStringLiteral("missing");
    }
    return QStringLiteral("missing");
}

SweepFolder::SweepFolder(const QString &dir)
    : m_dir(dir)
{
    const QString path = sweepJsonPath();
    if (!QFileInfo(path).isFile())
        throw PatrolError(QStringLiteral("%1: not a sweep folder (no sweep.json; create one with patrol sweep plan)").arg(dir));
    const QJsonObject o = readSweepJson(path, QStringLiteral("the sweep file"));
    if (!o.value(QStringLiteral("spec")).isObject())
        throw PatrolError(QStringLiteral("%1: \"spec\": expected an object").arg(path));
    m_spec = SweepSpec::fromJson(o.value(QStringLiteral("spec")).toObject(), path, QFileInfo(path).absolutePath());
    m_cellsSha256 = o.value(QStringLiteral("cells_sha256")).toString();
    if (m_cellsSha256.isEmpty())
        throw PatrolError(QStringLiteral("%1: \"cells_sha256\": expected the sha256 of the cells file").arg(path));
    const QString now = Trainer::cellsSha256(m_spec.cellsPath);
    if (now != m_cellsSha256)
        throw PatrolError(QStringLiteral("%1: \"cells_sha256\" is %2 but the cells file %3 now has %4 (changed since the plan; plan again)")
                              .arg(path, m_cellsSha256, m_spec.cellsPath, now));
    m_entries = m_spec.entries(m_cellsSha256);
}

SweepFolder SweepFolder::plan(const SweepSpec &spec, const QString &dir)
{
    if (!QDir().mkpath(dir) || !QDir().mkpath(QDir(dir).filePath(QStringLiteral("runs"))))
        throw PatrolError(QStringLiteral("-o %1: cannot create the sweep folder").arg(dir));
    const QString sha = Trainer::cellsSha256(spec.cellsPath);
    const std::vector<SweepEntry> entries = spec.entries(sha);
    // Every combination must be one that `patrol train` accepts as a whole, too.
    for (const SweepEntry &e : entries) {
        QStringList args = e.trainArguments(spec.set);
        args << QStringLiteral("--cells") << spec.cellsPath;
        try {
            trainerSettingsFromArguments(args, false);
        } catch (const PatrolError &error) {
            throw PatrolError(QStringLiteral("run %1 (%2): %3").arg(e.index).arg(args.mid(0, args.size() - 2).join(QLatin1Char(' ')), error.message()));
        }
    }
    const QJsonObject sweep{{QStringLiteral("product"), QStringLiteral("PatrolStudio")},
                            {QStringLiteral("version"), QStringLiteral(PATROL_VERSION)},
                            {QStringLiteral("planned"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
                            {QStringLiteral("cells_sha256"), sha},
                            {QStringLiteral("runs"), static_cast<int>(entries.size())},
                            {QStringLiteral("spec"), spec.toJson()}};
    const QString manifest = QDir(dir).filePath(QStringLiteral("manifest.tsv"));
    writeFileAtomically(manifest, manifestText(spec, entries).toUtf8(), QStringLiteral("%1: cannot write").arg(manifest));
    const QString sweepJson = QDir(dir).filePath(QStringLiteral("sweep.json"));
    writeFileAtomically(sweepJson, QJsonDocument(sweep).toJson(QJsonDocument::Indented), QStringLiteral("%1: cannot write").arg(sweepJson));
    return SweepFolder(dir);
}

QString SweepFolder::manifestText(const SweepSpec &spec, const std::vector<SweepEntry> &entries)
{
    QStringList keys;
    for (const QString &key : SweepSpec::parameterKeys())
        if (spec.cross.contains(key) || spec.fixed.contains(key))
            keys << key;
    QString text = QStringLiteral("index\tconfig_hash\t") + keys.join(QLatin1Char('\t')) + QLatin1Char('\n');
    for (const SweepEntry &e : entries) {
        QStringList cells{QString::number(e.index), e.configHash};
        for (const QString &key : keys)
            cells << SweepEntry::valueText(e.parameters.value(key));
        text += cells.join(QLatin1Char('\t')) + QLatin1Char('\n');
    }
    return text;
}

const SweepEntry &SweepFolder::entry(int index) const
{
    if (index < 0 || index >= static_cast<int>(m_entries.size()))
        throw PatrolError(QStringLiteral("--index %1: the sweep %2 has runs 0 to %3").arg(index).arg(m_dir).arg(static_cast<int>(m_entries.size()) - 1));
    return m_entries[static_cast<size_t>(index)];
}

QString SweepFolder::sweepJsonPath() const { return QDir(m_dir).filePath(QStringLiteral("sweep.json")); }
QString SweepFolder::manifestPath() const { return QDir(m_dir).filePath(QStringLiteral("manifest.tsv")); }
QString SweepFolder::logsDir() const { return QDir(m_dir).filePath(QStringLiteral("logs")); }

QString SweepFolder::runDir(int index) const
{
    return QDir(m_dir).filePath(QStringLiteral("runs/") + entry(index).runName());
}

QString SweepFolder::doneMarkerPath(int index) const { return QDir(runDir(index)).filePath(QStringLiteral("DONE")); }
QString SweepFolder::entryPath(int index) const { return QDir(runDir(index)).filePath(QStringLiteral("entry.json")); }

bool SweepFolder::isDone(int index) const
{
    const auto done = readOptionalSweepJson(doneMarkerPath(index));
    return done && done->value(QStringLiteral("config_hash")).toString() == entry(index).configHash;
}

void SweepFolder::writeDone(int index, const QJsonObject &summary) const
{
    QJsonObject o = summary;
    o.insert(QStringLiteral("config_hash"), entry(index).configHash);
    o.insert(QStringLiteral("finished"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
    const QString path = doneMarkerPath(index);
    writeFileAtomically(path, QJsonDocument(o).toJson(QJsonDocument::Indented), QStringLiteral("%1: cannot write").arg(path));
}

bool SweepFolder::runMatchesEntry(int index) const
{
    const auto written = readOptionalSweepJson(entryPath(index));
    return written && written->value(QStringLiteral("config_hash")).toString() == entry(index).configHash;
}

void SweepFolder::writeEntry(int index) const
{
    const SweepEntry &e = entry(index);
    const QJsonObject o{{QStringLiteral("index"), e.index}, {QStringLiteral("config_hash"), e.configHash}, {QStringLiteral("parameters"), e.parameters}};
    const QString path = entryPath(index);
    if (!QDir().mkpath(runDir(index)))
        throw PatrolError(QStringLiteral("%1: cannot create the run folder").arg(runDir(index)));
    writeFileAtomically(path, QJsonDocument(o).toJson(QJsonDocument::Indented), QStringLiteral("%1: cannot write").arg(path));
}

SweepRunStatus SweepFolder::status(int index) const
{
    SweepRunStatus s;
    s.index = index;
    const QString dir = runDir(index);
    if (isDone(index)) {
        s.state = SweepRunState::Done;
        return s;
    }
    if (runLockIsHeld(dir)) {
        s.state = SweepRunState::Running;
        return s;
    }
    if (!runMatchesEntry(index))
        return s; // Missing: nothing, or a run of another configuration
    const RunFolder folder(dir);
    std::optional<RunStatusMarker> marker;
    try {
        marker = folder.readStatus();
    } catch (const PatrolError &) {
        marker.reset();
    }
    if (marker && marker->status == RunStatus::Failed) {
        s.state = SweepRunState::Failed;
        s.message = marker->message;
    } else if (QFileInfo::exists(folder.checkpointPath())) {
        s.state = SweepRunState::Partial;
    }
    return s;
}

std::vector<SweepRunStatus> SweepFolder::statuses() const
{
    std::vector<SweepRunStatus> all;
    for (const SweepEntry &e : m_entries)
        all.push_back(status(e.index));
    return all;
}

} // namespace patrol
