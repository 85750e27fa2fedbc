# A project outside tessera that uses the installed library, as others would:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<tessera's install prefix>
cmake_minimum_required(VERSION 3.25)
project(tessera_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(tessera 0.1 REQUIRED)
add_executable(hello_tessera ../hello_tessera.cpp)
target_link_libraries(hello_tessera PRIVATE tessera::tessera)
