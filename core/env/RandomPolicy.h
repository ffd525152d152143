#pragma once

#include "PatrolPolicy.h"

namespace patrol {

// Uniform over the valid (mask 1) actions of each row, drawn from the row's episode generator
// (PolicyInput::episodeRngs must be set).
class RandomPolicy : public PatrolPolicy
{
public:
    QString name() const override { return QStringLiteral("random"); }
    bool isDeterministic() const override { return false; }
    void act(const PolicyInput &input, int32_t *actionsOut) override;
};

} // namespace patrol
