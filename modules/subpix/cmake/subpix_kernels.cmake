# Instruction sets of the model kernels (src/model_kernel*.cpp): on x86-64 with GCC or Clang an
# AVX2+FMA variant is compiled besides the baseline one, and the library uses it when the CPU
# supports it (cv::checkHardwareSupport); elsewhere only the baseline kernel is built. (An AVX-512
# variant measured no faster than AVX2 on a Xeon with AVX-512: not built.)
function(subpix_configure_kernels target srcdir)
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set_source_files_properties(${srcdir}/model_kernel_avx2.cpp TARGET_DIRECTORY ${target}
      PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
    target_compile_definitions(${target} PRIVATE SUBPIX_KERNELS_X86=1)
  endif()
endfunction()
