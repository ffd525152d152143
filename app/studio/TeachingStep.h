#pragma once

#include <QString>

#include <functional>

namespace patrol::studio {

// One step of the teaching walkthrough: what the class sees explained, and what "Do it" does.
struct TeachingStep
{
    enum class Id { Data, Zone, Grid, Greedy, Training, Replay, Comparison, Bound };

    Id id = Id::Data;
    QString title;                 // "1. Data"
    QString explanation;           // rich text shown while the step is current
    QString actionText;            // the "Do it" button's label
    std::function<bool()> perform; // false: could not be done now (the lesson says why)
    bool done = false;
    bool steppable = false;        // the environment can be stepped by hand at this step
};

} // namespace patrol::studio
