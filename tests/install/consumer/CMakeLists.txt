# A tool outside appear's tree, built against an installed appear only (tests/integration/
# install_test.sh configures it with CMAKE_PREFIX_PATH set to the install prefix). It is also
# the example docs/install.md points to.
cmake_minimum_required(VERSION 3.25)
project(appear_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(appear 0.1 REQUIRED COMPONENTS oiio ocio)
find_package(OpenImageIO CONFIG REQUIRED)

add_executable(balance_and_look balance_and_look.cpp)
target_link_libraries(balance_and_look PRIVATE appear::oiio appear::ocio appear::files)
