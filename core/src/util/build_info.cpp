#include <appear/util/build_info.h>

#include <oneapi/tbb/version.h>
#include <Eigen/Core>

namespace appear {

std::string appearVersion() {
    return APPEAR_VERSION_STRING;
}

std::vector<std::pair<std::string, std::string>> coreLibraryVersions() {
    return {
        {"Eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                      "." + std::to_string(EIGEN_MINOR_VERSION)},
        {"oneTBB", std::string(TBB_VERSION_STRING) + " (runtime interface " +
                       std::to_string(TBB_runtime_interface_version()) + ")"},
    };
}

}  // namespace appear
