# A tiny project that uses the installed standalone package: find_package(subpix) + subpix::subpix.
cmake_minimum_required(VERSION 3.16)
project(subpix_consumer CXX)
set(CMAKE_CXX_STANDARD 11)
find_package(subpix REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE subpix::subpix)
