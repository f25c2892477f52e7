# Standalone build of the subpix module against an installed OpenCV (e.g. Debian's libopencv-dev).
# The same sources and tests build in-tree with -DOPENCV_EXTRA_MODULES_PATH=<repo>/modules.
cmake_minimum_required(VERSION 3.16)
project(subpix VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SUBPIX_BUILD_TESTS "Build the GoogleTest suite (needs libgtest-dev)" ON)
option(SUBPIX_BUILD_SAMPLES "Build the samples" ON)
option(SUBPIX_BUILD_BENCHMARKS "Build the repo-level benchmark study (perf/)" ON)
option(SUBPIX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SUBPIX_ABLATION "Let the environment turn off the fit's attempts and set its thresholds (scripts/ablation.sh only: modules/subpix/src/ablation.hpp)" OFF)

# calib3d in 4.x; in 5.x its parts are geometry (solvePnP), calib (calibrateCamera), objdetect (chessboards)
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs OPTIONAL_COMPONENTS calib3d geometry calib objdetect)
if(NOT OpenCV_FOUND)
  message(FATAL_ERROR "OpenCV (core, imgproc, imgcodecs; calib3d or geometry) not found: apt-get install libopencv-dev")
endif()
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  message(FATAL_ERROR "Eigen 3 not found: apt-get install libeigen3-dev")
endif()

if(SUBPIX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(SUBPIX_MODULE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/modules/subpix)
file(GLOB SUBPIX_SOURCES ${SUBPIX_MODULE_DIR}/src/*.cpp)
add_library(subpix ${SUBPIX_SOURCES})
add_library(subpix::subpix ALIAS subpix)
target_include_directories(subpix PUBLIC
  $<BUILD_INTERFACE:${SUBPIX_MODULE_DIR}/include>
  $<INSTALL_INTERFACE:include>
  PRIVATE ${SUBPIX_MODULE_DIR}/src)
target_link_libraries(subpix PUBLIC ${OpenCV_LIBS} PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
target_include_directories(subpix PUBLIC ${OpenCV_INCLUDE_DIRS})
set_target_properties(subpix PROPERTIES POSITION_INDEPENDENT_CODE ON)
include(${SUBPIX_MODULE_DIR}/cmake/subpix_kernels.cmake)
subpix_configure_kernels(subpix ${SUBPIX_MODULE_DIR}/src)
if(SUBPIX_ABLATION)
  target_compile_definitions(subpix PRIVATE SUBPIX_ABLATION=1)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(subpix PRIVATE -Wall -Wextra -Wno-unused-parameter)
endif()

include(GNUInstallDirs)
install(TARGETS subpix EXPORT subpixTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${SUBPIX_MODULE_DIR}/include/opencv2/subpix.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/opencv2)
install(EXPORT subpixTargets NAMESPACE subpix:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/subpix)
include(CMakePackageConfigHelpers)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/subpixConfig.cmake.in
"@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
find_dependency(OpenCV COMPONENTS core imgproc imgcodecs OPTIONAL_COMPONENTS calib3d geometry calib objdetect)
include(\"\${CMAKE_CURRENT_LIST_DIR}/subpixTargets.cmake\")
")
configure_package_config_file(${CMAKE_CURRENT_BINARY_DIR}/subpixConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/subpixConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/subpix)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/subpixConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/subpixConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/subpixConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/subpix)

if(SUBPIX_BUILD_TESTS)
  find_package(GTest QUIET)
  if(NOT GTest_FOUND)
    message(FATAL_ERROR "GoogleTest not found: apt-get install libgtest-dev (or -DSUBPIX_BUILD_TESTS=OFF)")
  endif()
  enable_testing()
  file(GLOB SUBPIX_TEST_SOURCES ${SUBPIX_MODULE_DIR}/test/*.cpp)
  add_executable(subpix_test ${SUBPIX_TEST_SOURCES})
  target_compile_definitions(subpix_test PRIVATE SUBPIX_STANDALONE=1)
  target_include_directories(subpix_test PRIVATE ${SUBPIX_MODULE_DIR}/test ${SUBPIX_MODULE_DIR}/src)
  target_link_libraries(subpix_test PRIVATE subpix Eigen3::Eigen GTest::gtest)
  add_test(NAME subpix_test COMMAND subpix_test)
  # the per-instruction-set rule of the kernels (modules/subpix/src/README.md)
  add_test(NAME subpix_kernel_symbols COMMAND ${CMAKE_COMMAND} "-DOBJECTS=$<TARGET_OBJECTS:subpix>" -DNM=${CMAKE_NM}
           -P ${SUBPIX_MODULE_DIR}/cmake/check_kernel_symbols.cmake)
endif()

if(SUBPIX_BUILD_SAMPLES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/samples/CMakeLists.txt)
  add_subdirectory(samples)
endif()
if(SUBPIX_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/perf/CMakeLists.txt)
  add_subdirectory(perf)
endif()
