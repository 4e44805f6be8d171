#pragma once

#include <cstddef>

namespace appear {

// Asks the kernel for transparent huge pages over the 2 MiB-aligned part of [data, data +
// bytes), for buffers of at least 8 MiB about to be filled. Large images are touched page by page
// as they fill, and every 4 KiB page costs a fault (on a virtual machine a costly one: a 12 Mpixel
// RGB float image is 35,000 of them); huge pages cut that 512-fold. Only a hint: nothing changes
// where the kernel refuses it or the platform has no such call.
void adviseHugePages(void* data, size_t bytes);

}  // namespace appear
