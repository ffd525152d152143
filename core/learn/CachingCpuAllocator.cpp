#include "CachingCpuAllocator.h"

#include "MachineLimits.h"

#include <c10/core/alignment.h>
#include <c10/util/Exception.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

namespace patrol {

namespace {

std::atomic<CachingCpuAllocator *> processAllocator{nullptr};

constexpr bool addressSanitizer()
{
#if defined(__SANITIZE_ADDRESS__)
    return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    return true;
#else
    return false;
#endif
#else
    return false;
#endif
}

void *alignedAllocate(size_t bytes)
{
    void *data = nullptr;
    // posix_memalign wants a size > 0; libtorch asks for 0 bytes for empty tensors.
    if (posix_memalign(&data, c10::gAlignment, std::max<size_t>(bytes, 1)) != 0)
        return nullptr;
    return data;
}

} // namespace

CachingCpuAllocator::CachingCpuAllocator(size_t cacheLimitBytes) : m_cacheLimit(cacheLimitBytes) {}

CachingCpuAllocator *CachingCpuAllocator::installForProcess()
{
    if (addressSanitizer())
        return nullptr;
    static std::once_flag once;
    std::call_once(once, [] {
        const double memory = physicalMemoryBytes();
        const size_t limit = memory > 0 ? static_cast<size_t>(memory / 4) : size_t(2) << 30;
        // Never destroyed: tensors freed during static destruction still call its deleter.
        auto *allocator = new CachingCpuAllocator(limit);
        c10::SetAllocator(c10::DeviceType::CPU, allocator, /*priority*/ 1);
        processAllocator.store(allocator);
    });
    return processAllocator.load();
}

c10::DataPtr CachingCpuAllocator::allocate(size_t bytes) const
{
    void *data = allocateBlock(bytes);
    return {data, data, &CachingCpuAllocator::deleteData, c10::Device(c10::DeviceType::CPU)};
}

c10::DeleterFnPtr CachingCpuAllocator::raw_deleter() const
{
    return &CachingCpuAllocator::deleteData;
}

void *CachingCpuAllocator::allocateBlock(size_t bytes) const
{
    if (bytes < largeBlockBytes) {
        if (void *data = alignedAllocate(bytes))
            return data;
        releaseCached();
        void *data = alignedAllocate(bytes);
        TORCH_CHECK(data, "CachingCpuAllocator: out of memory allocating ", bytes, " bytes");
        return data;
    }
    {
        std::lock_guard lock(m_mutex);
        // A cached block of at least the size, wasting at most an eighth of it.
        auto it = m_free.lower_bound(bytes);
        if (it != m_free.end() && it->first <= bytes + bytes / 8) {
            void *data = it->second;
            const size_t capacity = it->first;
            m_free.erase(it);
            m_statistics.cachedBytes -= capacity;
            m_statistics.liveBytes += capacity;
            ++m_statistics.reused;
            m_live.emplace(data, capacity);
            return data;
        }
    }
    void *data = alignedAllocate(bytes);
    if (!data) {
        releaseCached();
        data = alignedAllocate(bytes);
        TORCH_CHECK(data, "CachingCpuAllocator: out of memory allocating ", bytes, " bytes");
    }
    std::lock_guard lock(m_mutex);
    m_live.emplace(data, bytes);
    m_statistics.liveBytes += bytes;
    ++m_statistics.allocated;
    return data;
}

void CachingCpuAllocator::release(void *data) const
{
    if (!data)
        return;
    {
        std::lock_guard lock(m_mutex);
        auto it = m_live.find(data);
        if (it != m_live.end()) {
            const size_t capacity = it->second;
            m_live.erase(it);
            m_statistics.liveBytes -= capacity;
            if (m_statistics.cachedBytes + capacity <= m_cacheLimit) {
                m_free.emplace(capacity, data);
                m_statistics.cachedBytes += capacity;
                return;
            }
        }
    }
    std::free(data);
}

void CachingCpuAllocator::deleteData(void *data)
{
    if (auto *allocator = processAllocator.load())
        allocator->release(data);
    else
        std::free(data);
}

void CachingCpuAllocator::releaseCached() const
{
    std::multimap<size_t, void *> blocks;
    {
        std::lock_guard lock(m_mutex);
        blocks.swap(m_free);
        m_statistics.cachedBytes = 0;
    }
    for (const auto &[capacity, data] : blocks)
        std::free(data);
}

void CachingCpuAllocator::releaseProcessCache()
{
    if (auto *allocator = processAllocator.load())
        allocator->releaseCached();
}

void CachingCpuAllocator::setCacheLimit(size_t bytes) const
{
    std::lock_guard lock(m_mutex);
    m_cacheLimit = bytes;
}

size_t CachingCpuAllocator::cacheLimit() const
{
    std::lock_guard lock(m_mutex);
    return m_cacheLimit;
}

CachingCpuAllocator::Statistics CachingCpuAllocator::statistics() const
{
    std::lock_guard lock(m_mutex);
    return m_statistics;
}

} // namespace patrol
