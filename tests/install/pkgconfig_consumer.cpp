// Built with `pkg-config --cflags --libs appear` alone (tests/integration/install_test.sh):
// reads a manifold and prints its class and grid, and the CIEDE2000 distance of two colours.
#include <cstdio>
#include <exception>

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/files/cmf_format.h>

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    try {
        const appear::Manifold m = appear::files::readCmf(argv[1]);
        std::printf("class %s, %dD, %d x %d nodes\n", m.info().className.c_str(), m.dim(),
                    m.width(), m.height());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pkgconfig_consumer: %s\n", e.what());
        return 1;
    }
    // Sharma, Wu & Dalal (2005), pair 1: 2.0425.
    std::printf("dE00 %.4f\n", appear::deltaE2000({50.0, 2.6772, -79.7751}, {50.0, 0.0, -82.7485}));
    return 0;
}
