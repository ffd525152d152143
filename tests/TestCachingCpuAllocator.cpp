// The CPU allocator that keeps libtorch's large freed blocks for the next tensor of about their
// size: what it reuses, what it leaves to malloc, its limit, and that the values stay right.

#include "MachineLimits.h"
#include "learn/CachingCpuAllocator.h"

#include <QTest>

#include <torch/torch.h>

using patrol::CachingCpuAllocator;

class TestCachingCpuAllocator : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();
    void reusesABlockOfAboutTheSize_data();
    void reusesABlockOfAboutTheSize();
    void smallTensorsAreLeftToMalloc();
    void limitAndRelease();
    void valuesAreRightInReusedBlocks();

private:
    CachingCpuAllocator *m_allocator = nullptr;
};

void TestCachingCpuAllocator::initTestCase()
{
    m_allocator = CachingCpuAllocator::installForProcess();
    if (!m_allocator)
        QSKIP("AddressSanitizer build: the allocator is not installed, so that ASan sees every free");
    QCOMPARE(CachingCpuAllocator::installForProcess(), m_allocator); // once per process
    QCOMPARE(static_cast<void *>(c10::GetAllocator(c10::DeviceType::CPU)), static_cast<void *>(m_allocator));
    const double memory = patrol::physicalMemoryBytes();
    if (memory > 0)
        QCOMPARE(static_cast<double>(m_allocator->cacheLimit()), std::floor(memory / 4));
}

void TestCachingCpuAllocator::init()
{
    m_allocator->setCacheLimit(size_t(1) << 30);
    m_allocator->releaseCached();
}

void TestCachingCpuAllocator::reusesABlockOfAboutTheSize_data()
{
    QTest::addColumn<qint64>("first");
    QTest::addColumn<qint64>("second");
    QTest::addColumn<bool>("reused");
    const qint64 mb = 1 << 20;
    QTest::newRow("the same size") << 8 * mb << 8 * mb << true;
    QTest::newRow("an eighth smaller: reused") << 9 * mb << 8 * mb << true;
    QTest::newRow("a quarter smaller: a new block") << 10 * mb << 8 * mb << false;
    QTest::newRow("larger: a new block") << 8 * mb << 9 * mb << false;
}

void TestCachingCpuAllocator::reusesABlockOfAboutTheSize()
{
    QFETCH(qint64, first);
    QFETCH(qint64, second);
    QFETCH(bool, reused);
    const auto before = m_allocator->statistics();
    void *firstData = nullptr;
    {
        auto a = torch::empty({first / 4}, torch::kFloat32);
        firstData = a.data_ptr();
        QCOMPARE(m_allocator->statistics().allocated, before.allocated + 1);
        QCOMPARE(m_allocator->statistics().liveBytes, before.liveBytes + static_cast<size_t>(first));
    }
    QCOMPARE(m_allocator->statistics().cachedBytes, static_cast<size_t>(first));
    QCOMPARE(m_allocator->statistics().liveBytes, before.liveBytes);
    auto b = torch::empty({second / 4}, torch::kFloat32);
    const auto after = m_allocator->statistics();
    QCOMPARE(b.data_ptr() == firstData, reused);
    QCOMPARE(after.reused, before.reused + (reused ? 1 : 0));
    QCOMPARE(after.allocated, before.allocated + (reused ? 1 : 2));
    QCOMPARE(after.cachedBytes, reused ? size_t(0) : static_cast<size_t>(first));
}

void TestCachingCpuAllocator::smallTensorsAreLeftToMalloc()
{
    const auto before = m_allocator->statistics();
    {
        auto a = torch::empty({(CachingCpuAllocator::largeBlockBytes - 64) / 4}, torch::kFloat32);
        auto b = torch::empty({0}, torch::kFloat32);
        QCOMPARE(m_allocator->statistics().liveBytes, before.liveBytes);
    }
    const auto after = m_allocator->statistics();
    QCOMPARE(after.cachedBytes, size_t(0));
    QCOMPARE(after.allocated, before.allocated);
}

void TestCachingCpuAllocator::limitAndRelease()
{
    const size_t mb = 1 << 20;
    m_allocator->setCacheLimit(5 * mb);
    {
        auto a = torch::empty({static_cast<int64_t>(2 * mb / 4)});
        auto b = torch::empty({static_cast<int64_t>(2 * mb / 4)});
        auto c = torch::empty({static_cast<int64_t>(2 * mb / 4)});
    }
    // Two of the three 2 MB blocks fit the 5 MB limit; the third went back to the system.
    QCOMPARE(m_allocator->statistics().cachedBytes, 4 * mb);
    m_allocator->releaseCached();
    QCOMPARE(m_allocator->statistics().cachedBytes, size_t(0));
    const auto beforeNew = m_allocator->statistics();
    auto d = torch::empty({static_cast<int64_t>(2 * mb / 4)});
    QCOMPARE(m_allocator->statistics().allocated, beforeNew.allocated + 1); // nothing left to reuse
    QCOMPARE(m_allocator->statistics().reused, beforeNew.reused);
}

void TestCachingCpuAllocator::valuesAreRightInReusedBlocks()
{
    const int64_t n = 1 << 19; // 2 MB of floats
    {
        auto garbage = torch::full({n}, 7.0f);
    }
    const auto reusedBefore = m_allocator->statistics().reused;
    auto zeros = torch::zeros({n});
    QCOMPARE(m_allocator->statistics().reused, reusedBefore + 1);
    QCOMPARE(zeros.abs().sum().item<double>(), 0.0);
    auto ramp = torch::arange(n, torch::kFloat64); // 4 MB: a new block
    auto sum = (ramp * 2).sum().item<double>();
    QCOMPARE(sum, static_cast<double>(n) * (n - 1)); // 2 · n(n − 1)/2
}

QTEST_GUILESS_MAIN(TestCachingCpuAllocator)
#include "TestCachingCpuAllocator.moc"
