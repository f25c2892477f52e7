set(the_description "Sub-pixel chessboard corner localization by blurred-corner model fitting")
ocv_define_module(subpix opencv_core opencv_imgproc OPTIONAL opencv_calib3d opencv_3d opencv_geometry opencv_calib opencv_objdetect WRAP python java js)
include(${CMAKE_CURRENT_LIST_DIR}/cmake/subpix_kernels.cmake)
subpix_configure_kernels(${the_module} ${CMAKE_CURRENT_LIST_DIR}/src)
if(EMSCRIPTEN)
  # WebAssembly SIMD (128-bit) for the model kernels' vectors (float_chunk.hpp); without it clang
  # splits them into scalar operations
  target_compile_options(${the_module} PRIVATE -msimd128)
endif()
