# The per-instruction-set rule (src/README.md): an object compiled with a wider instruction set
# (model_kernel_avx2.cpp, -mavx2 -mfma) defines no symbol the linker could share with code built
# for the baseline: every symbol it defines outside its own namespace would be a weak copy of an
# inline function (of OpenCV's, the standard library's or the module's headers) that the linker may
# pick for all callers, so a CPU without AVX2 would run AVX2 instructions.
#   cmake -DOBJECTS=<;-list of object files> -DNM=<nm> -P check_kernel_symbols.cmake
set(found 0)
foreach(obj IN LISTS OBJECTS)
  if(NOT obj MATCHES "model_kernel_avx2")
    continue()
  endif()
  set(found 1)
  execute_process(COMMAND ${NM} -C --defined-only ${obj} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm failed on ${obj}")
  endif()
  string(REPLACE "\n" ";" lines "${out}")
  set(bad "")
  foreach(line IN LISTS lines)
    # "<address> <type> <name>": global (upper case) and weak (W, V, u) symbols
    if(line MATCHES "^[0-9a-fA-F]* ([A-Zu]) (.*)$")
      set(name "${CMAKE_MATCH_2}")
      if(NOT name MATCHES "^cv::subpix::avx2::")
        list(APPEND bad "${CMAKE_MATCH_1} ${name}")
      endif()
    endif()
  endforeach()
  if(bad)
    string(REPLACE ";" "\n  " bad "${bad}")
    message(FATAL_ERROR "${obj} defines symbols outside cv::subpix::avx2 (shared with baseline code):\n  ${bad}")
  endif()
  message(STATUS "${obj}: every symbol it defines is in cv::subpix::avx2")
endforeach()
if(NOT found)
  message(STATUS "no AVX2 kernel object in this build (not x86-64 GCC/Clang): nothing to check")
endif()
