#include "StudioTask.h"

namespace patrol::studio {

StudioTaskBase::StudioTaskBase(QObject *parent)
    : QObject(parent)
{
}

StudioTaskBase::~StudioTaskBase()
{
    cancelAndWait();
}

void StudioTaskBase::cancelAndWait()
{
    for (Feedback *feedback : findChildren<Feedback *>(Qt::FindDirectChildrenOnly))
        feedback->cancel();
    for (QFutureWatcherBase *watcher : findChildren<QFutureWatcherBase *>(Qt::FindDirectChildrenOnly)) {
        watcher->disconnect(this);
        watcher->waitForFinished();
    }
    m_running = false;
}

Feedback *StudioTaskBase::beginJob(QObject *watcher)
{
    cancel();
    auto *feedback = new Feedback(this);
    m_feedback = feedback;
    m_current = watcher;
    m_running = true;
    connect(feedback, &Feedback::progressChanged, this, &StudioTaskBase::progressChanged);
    return feedback;
}

bool StudioTaskBase::endJob(QObject *watcher, Feedback *feedback)
{
    watcher->deleteLater();
    feedback->deleteLater();
    if (watcher != m_current)
        return false;
    m_current = nullptr;
    m_running = false;
    return true;
}

void StudioTaskBase::cancel()
{
    if (m_running && m_feedback)
        m_feedback->cancel();
}

void StudioTaskBase::pause()
{
    if (m_running && m_feedback)
        m_feedback->pause();
}

void StudioTaskBase::resume()
{
    if (m_running && m_feedback)
        m_feedback->resume();
}

} // namespace patrol::studio
