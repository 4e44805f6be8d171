#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace appear {

// Asks the kernel for transparent huge pages over the 2 MiB-aligned part of [data, data +
// bytes), for buffers of at least 8 MiB about to be filled. Large images are touched page by page
// as they fill, and every 4 KiB page costs a fault (on a virtual machine a costly one: a 12 Mpixel
// RGB float image is 35,000 of them); huge pages cut that 512-fold. Only a hint: nothing changes
// where the kernel refuses it or the platform has no such call.
void adviseHugePages(void* data, size_t bytes);

// std::allocator, except that growing a container without a value (resize(n)) leaves the new
// elements default-initialised: for floats, unwritten. A reader that fills a whole image
// (decoding a file) would otherwise write every value twice, the first time only to zero it;
// on a 12 Mpixel RGB float image that first pass is 144 MB of writes.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    DefaultInitAllocator() = default;
    template <class U>
    DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}  // NOLINT: as std::allocator
    template <class U>
    void construct(U* p) noexcept(noexcept(U())) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

// A vector of such elements: for the large buffers a parallel loop fills completely (the
// radiance caches' maps and chains, tens of MB, where the serial zero-fill and its page faults
// took 2/3 of the pre-convolution's time at 4096 caches of 32²). Every element must be written
// before it is read.
template <class T>
using BulkVector = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace appear
