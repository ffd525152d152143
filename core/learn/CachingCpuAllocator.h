#pragma once

#include <c10/core/Allocator.h>

#include <cstddef>
#include <map>
#include <mutex>
#include <unordered_map>

namespace patrol {

// libtorch's CPU allocator with the large blocks it frees kept for the next tensor of about that
// size. A training minibatch allocates and frees the same tens-of-megabyte tensors every time, and
// glibc serves anything above 32 MB (its largest mmap threshold) with a fresh mmap that it unmaps
// on free, so each minibatch page-faulted its tensors in afresh: the QMIX mixer of the paper
// preset spent three times its arithmetic in page faults (docs/benchmarks.md).
// Blocks below largeBlockBytes go to malloc as before. The cache holds at most a quarter of the
// physical memory, and is emptied when an allocation fails, then the allocation is retried.
class CachingCpuAllocator final : public c10::Allocator
{
public:
    static constexpr size_t largeBlockBytes = 1 << 20;

    struct Statistics
    {
        size_t cachedBytes = 0; // held, free, for reuse
        size_t liveBytes = 0;   // large blocks in tensors now
        long long reused = 0, allocated = 0;
    };

    // Makes the process-wide instance libtorch's CPU allocator (once; later calls return it).
    // Under AddressSanitizer it installs nothing and returns nullptr, so that a use after free
    // inside a reused block is still reported.
    static CachingCpuAllocator *installForProcess();

    c10::DataPtr allocate(size_t bytes) const override;
    c10::DeleterFnPtr raw_deleter() const override;

    // releaseCached() of the installed instance, if any.
    static void releaseProcessCache();
    // Frees every cached block (live tensors are untouched): for the end of a training, so that
    // the studio gives the memory back.
    void releaseCached() const;
    Statistics statistics() const;
    // The most it keeps; blocks freed beyond it go back to the system (a quarter of the memory).
    void setCacheLimit(size_t bytes) const;
    size_t cacheLimit() const;

private:
    // One instance per process: the deleter libtorch calls is a plain function, which finds it.
    explicit CachingCpuAllocator(size_t cacheLimitBytes);
    ~CachingCpuAllocator() override = default;

    void *allocateBlock(size_t bytes) const;
    void release(void *data) const;
    static void deleteData(void *data);

    mutable size_t m_cacheLimit;
    mutable std::mutex m_mutex;
    mutable std::unordered_map<void *, size_t> m_live;  // large blocks in use → capacity
    mutable std::multimap<size_t, void *> m_free;        // capacity → cached block
    mutable Statistics m_statistics;
};

} // namespace patrol
