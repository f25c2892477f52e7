# libFuzzer targets (clang): cmake -S test/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.16)
project(subpix_fuzz CXX)
set(CMAKE_CXX_STANDARD 11)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang with libFuzzer: apt-get install clang libclang-rt-14-dev")
endif()
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
set(MOD ${CMAKE_CURRENT_SOURCE_DIR}/../../modules/subpix)
file(GLOB SRC ${MOD}/src/*.cpp)
include(${MOD}/cmake/subpix_kernels.cmake)
set(FLAGS -g -O2 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
foreach(t fuzz_corner_subpix fuzz_corner_quad fuzz_pnp_weighted)
  add_executable(${t} ${t}.cpp ${SRC})
  target_include_directories(${t} PRIVATE ${MOD}/include ${MOD}/src ${OpenCV_INCLUDE_DIRS})
  target_compile_options(${t} PRIVATE ${FLAGS})
  # 16-float kernel chunks (the default, asked for whatever it is): clang's sanitizers take tens of minutes on 32-float kernels' inlined
  # formulas (the fuzz targets test robustness, not speed; the widths share every code path)
  target_compile_definitions(${t} PRIVATE SUBPIX_CHUNK_FLOATS=16)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${t} PRIVATE ${OpenCV_LIBS} Eigen3::Eigen)
  subpix_configure_kernels(${t} ${MOD}/src)
endforeach()
# the kernels' numeric loops compare lane and pixel counters millions of times per input: their
# comparisons carry no guidance for the fuzzer and, traced, took three quarters of its time
set_property(SOURCE ${MOD}/src/model_kernel.cpp ${MOD}/src/model_kernel_avx2.cpp
  APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize-coverage=trace-cmp)
