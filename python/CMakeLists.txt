# The subpix Python package (built by scikit-build-core from the repository's pyproject.toml).
#
# 1. A private OpenCV: the modules subpix needs (core, imgproc, flann, geometry) and subpix itself,
#    built as static libraries from OpenCV's source (scripts/fetch_opencv.sh: the PyPI sdist
#    opencv-python==5.1.0.95, checked by sha256; or SUBPIX_OPENCV_SOURCE_DIR), with the same CMake
#    options as the in-tree build of scripts/build_intree.sh, so that the corners are those of the
#    in-tree cv2 bit for bit. It is configured and built while this project configures (it must
#    be installed before find_package can read it).
# 2. The extension subpix._subpix (nanobind), linked with that OpenCV and exporting nothing but its
#    init function (-fvisibility=hidden, --exclude-libs,ALL): it shares no symbol, and so no global
#    state, with any cv2 in the same process.
cmake_minimum_required(VERSION 3.18)
project(subpix_python LANGUAGES C CXX)

get_filename_component(SUBPIX_REPO ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(SUBPIX_PY_OPENCV_VERSION 5.1.0 CACHE STRING "OpenCV version of the private OpenCV (scripts/opencv_version.sh)")
set(SUBPIX_OPENCV_SOURCE_DIR "$ENV{SUBPIX_OPENCV_SOURCE_DIR}" CACHE PATH
    "OpenCV source tree (default: fetched by scripts/fetch_opencv.sh)")

find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  message(FATAL_ERROR "Eigen 3 not found (the module's solver needs it): apt-get install libeigen3-dev, "
                      "dnf install eigen3-devel, or -DEigen3_DIR=<dir of Eigen3Config.cmake>")
endif()
get_target_property(SUBPIX_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)

if(NOT SUBPIX_OPENCV_SOURCE_DIR)
  find_program(BASH bash REQUIRED)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env SUBPIX_OPENCV_VERSION=${SUBPIX_PY_OPENCV_VERSION}
                          ${BASH} ${SUBPIX_REPO}/scripts/fetch_opencv.sh
                  OUTPUT_VARIABLE SUBPIX_OPENCV_SOURCE_DIR OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${SUBPIX_OPENCV_SOURCE_DIR}/CMakeLists.txt)
    message(FATAL_ERROR "scripts/fetch_opencv.sh could not fetch OpenCV ${SUBPIX_PY_OPENCV_VERSION}'s source; "
                        "set SUBPIX_OPENCV_SOURCE_DIR to an OpenCV source tree")
  endif()
endif()
message(STATUS "subpix: private OpenCV from ${SUBPIX_OPENCV_SOURCE_DIR}")

# ---- 1. the private OpenCV with subpix, static
if(SUBPIX_PY_OPENCV_VERSION VERSION_LESS 5)
  set(ocv_modules core,imgproc,flann,features2d,calib3d,subpix)
else()
  set(ocv_modules core,imgproc,flann,geometry,subpix)
endif()
set(ocv_build ${CMAKE_BINARY_DIR}/opencv-build)
set(ocv_install ${CMAKE_BINARY_DIR}/opencv-install)
find_program(CCACHE ccache)
set(ocv_launcher)
if(CCACHE)
  set(ocv_launcher -DCMAKE_C_COMPILER_LAUNCHER=${CCACHE} -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE})
endif()
set(ocv_args
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=${ocv_install}
  -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DBUILD_SHARED_LIBS=OFF -DCMAKE_POSITION_INDEPENDENT_CODE=ON
  -DBUILD_LIST=${ocv_modules} -DOPENCV_EXTRA_MODULES_PATH=${SUBPIX_REPO}/modules
  -DEIGEN_INCLUDE_PATH=${SUBPIX_EIGEN_INCLUDE} -DWITH_EIGEN=ON
  -DBUILD_TESTS=OFF -DBUILD_PERF_TESTS=OFF -DBUILD_EXAMPLES=OFF -DBUILD_opencv_apps=OFF -DBUILD_DOCS=OFF
  -DBUILD_JAVA=OFF -DBUILD_opencv_python2=OFF -DBUILD_opencv_python3=OFF -DBUILD_opencv_js=OFF
  -DOPENCV_GENERATE_PKGCONFIG=OFF -DINSTALL_PYTHON_EXAMPLES=OFF -DOPENCV_SKIP_PYTHON_LOADER=ON
  # the options of scripts/build_intree.sh that reach these modules (OpenCV's kernels without
  # per-instruction-set copies, no IPP, OpenCL or LAPACK), so that the arithmetic is the same
  -DCPU_DISPATCH= -DWITH_IPP=OFF -DWITH_ITT=OFF -DWITH_OPENCL=OFF -DWITH_LAPACK=OFF
  -DWITH_OPENMP=OFF -DWITH_TBB=OFF -DWITH_PTHREADS_PF=ON -DWITH_ADE=OFF -DWITH_QUIRC=OFF -DWITH_PROTOBUF=OFF
  -DWITH_VA=OFF -DWITH_VA_INTEL=OFF -DWITH_CUDA=OFF -DWITH_KLEIDICV=OFF -DWITH_HAL_RVV=OFF -DWITH_CAROTENE=OFF
  -DWITH_FFMPEG=OFF -DWITH_GSTREAMER=OFF -DWITH_V4L=OFF -DWITH_1394=OFF -DWITH_GTK=OFF -DWITH_QT=OFF
  -DWITH_PNG=OFF -DWITH_JPEG=OFF -DWITH_TIFF=OFF -DWITH_WEBP=OFF -DWITH_OPENEXR=OFF -DWITH_JASPER=OFF
  -DWITH_OPENJPEG=OFF -DWITH_HARFBUZZ=OFF -DWITH_AVIF=OFF -DWITH_IMGCODEC_GIF=OFF
  -DBUILD_ZLIB=ON  # (core's persistence needs zlib: a private copy, no libz.so dependency)
  ${ocv_launcher})
# (configured once per option set; the build then only recompiles what changed, the module's sources)
string(SHA1 ocv_key "${SUBPIX_OPENCV_SOURCE_DIR};${ocv_args}")
if(NOT EXISTS ${ocv_build}/subpix-options-${ocv_key})
  file(REMOVE_RECURSE ${ocv_build})
  file(MAKE_DIRECTORY ${ocv_build})
  message(STATUS "subpix: configuring the private OpenCV in ${ocv_build}")
  # (the generator of this project: scikit-build-core's Ninja, from PyPI where none is installed)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SUBPIX_OPENCV_SOURCE_DIR} -B ${ocv_build} -G ${CMAKE_GENERATOR}
                          -DCMAKE_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM} ${ocv_args}
                  OUTPUT_FILE ${ocv_build}/configure.log ERROR_FILE ${ocv_build}/configure.log RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "configuring OpenCV failed: see ${ocv_build}/configure.log")
  endif()
  file(WRITE ${ocv_build}/subpix-options-${ocv_key} "")
endif()
include(ProcessorCount)
ProcessorCount(ncpu)
if(DEFINED ENV{CMAKE_BUILD_PARALLEL_LEVEL})
  set(ncpu $ENV{CMAKE_BUILD_PARALLEL_LEVEL})
endif()
message(STATUS "subpix: building the private OpenCV (${ncpu} jobs; log: ${ocv_build}/build.log)")
execute_process(COMMAND ${CMAKE_COMMAND} --build ${ocv_build} --target install -j ${ncpu}
                OUTPUT_FILE ${ocv_build}/build.log ERROR_FILE ${ocv_build}/build.log RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(READ ${ocv_build}/build.log log)
  string(LENGTH "${log}" n)
  if(n GREATER 6000)
    math(EXPR start "${n} - 6000")
    string(SUBSTRING "${log}" ${start} 6000 log)
  endif()
  message(FATAL_ERROR "building OpenCV failed (${ocv_build}/build.log):\n${log}")
endif()
set(OpenCV_STATIC ON)
find_package(OpenCV REQUIRED COMPONENTS core imgproc subpix PATHS ${ocv_install} NO_DEFAULT_PATH)

# ---- 2. the extension
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(nanobind CONFIG REQUIRED)
file(STRINGS ${SUBPIX_REPO}/pyproject.toml ver REGEX "^version = ")
string(REGEX REPLACE "^version = \"([^\"]+)\".*" "\\1" SUBPIX_PY_VERSION "${ver}")
nanobind_add_module(_subpix NB_STATIC src/subpix_python.cpp)
target_link_libraries(_subpix PRIVATE ${OpenCV_LIBS})
target_compile_definitions(_subpix PRIVATE SUBPIX_VERSION="${SUBPIX_PY_VERSION}")
target_compile_features(_subpix PRIVATE cxx_std_17)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  # every symbol local to the extension but its init function: those of the static libraries
  # (--exclude-libs) and the inline ones of OpenCV's and nanobind's headers (the version script)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/exports.map "{ global: PyInit__subpix; local: *; };\n")
  target_link_options(_subpix PRIVATE -Wl,--exclude-libs,ALL -Wl,--version-script=${CMAKE_CURRENT_BINARY_DIR}/exports.map
                      -Wl,--as-needed)
endif()
install(TARGETS _subpix LIBRARY DESTINATION subpix)
install(FILES subpix/__init__.py subpix/py.typed DESTINATION subpix)

# type stubs, generated from the built extension (what editors complete and type checkers read)
nanobind_add_stub(_subpix_stub MODULE _subpix OUTPUT _subpix.pyi
                  PYTHON_PATH $<TARGET_FILE_DIR:_subpix> DEPENDS _subpix)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_subpix.pyi subpix/__init__.pyi DESTINATION subpix)
