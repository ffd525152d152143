#pragma once

#include <QString>

#include <cstdint>
#include <vector>

namespace patrol {

// One float32 matrix product of the paper preset's update, timed.
struct GemmMeasurement
{
    QString shape;                   // "qmix hypernetworks 515 -> 2048"
    int64_t rows = 0;
    int64_t inputs = 0;
    int64_t outputs = 0;
    double forwardGflops = 0.0;       // x·Wᵀ, W stored [outputs, inputs] (torch::nn::Linear)
    double forwardStoredTransposedGflops = 0.0; // x·W, W stored [inputs, outputs] (QMixer's layout)
    double weightGradientGflops = 0.0; // gᵀ·x

    double best() const;
};

// What libtorch (and its BLAS) does on the matrix products that dominate the paper preset's
// update: the ceiling of its training throughput on this machine (`patrol bench gemm`).
class GemmBenchmark
{
public:
    static QString libtorchVersion();
    // `rows` rows (25,000 = one minibatch of 500 sequences of 50 steps), the best of `repeats`
    // calls after a warm-up, with `threads` intra-op threads.
    static std::vector<GemmMeasurement> run(int threads, int64_t rows, int repeats);
    // The highest rate of any product and layout of `measurements`: the ceiling an update made of
    // these products could reach.
    static double ceilingGflops(const std::vector<GemmMeasurement> &measurements);
};

} // namespace patrol
