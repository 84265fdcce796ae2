cmake_minimum_required(VERSION 3.20)
project(IceBond VERSION 0.1.0 DESCRIPTION "Bonded-particle level ice against moored floaters, on Bullet" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ICEBOND_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ICEBOND_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(ICEBOND_OPENMP "Parallelise force and integration loops with OpenMP" ON)
option(ICEBOND_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ICEBOND_WERROR "Treat warnings as errors" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
if(ICEBOND_OPENMP)
  find_package(OpenMP)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The Python module (python/, docs/python.md): pybind11 for Debian's /usr/bin/python3, found first so
# that the libraries below are built position-independent, as a shared extension needs. The CLI then
# runs the very objects the module runs; -fno-semantic-interposition keeps -fPIC from blocking inlining.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for (Debian's has numpy)")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
include(CMakeDependentOption)
# (not under the sanitizers: Python would have to preload their runtimes to import the module)
cmake_dependent_option(ICEBOND_BUILD_PYTHON "Build the Python module icebond (pybind11)" ON
                       "pybind11_FOUND;NOT ICEBOND_SANITIZE" OFF)
if(ICEBOND_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

# Common compile settings for every IceBond target. The flags are IceBond's own (BUILD_INTERFACE):
# a project that uses the installed package gets the include path, the definitions and OpenMP only.
add_library(icebond_options INTERFACE)
target_compile_options(icebond_options INTERFACE $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic>)
# sqrt without the errno branch, and floating-point ops that may be evaluated speculatively so
# that selects vectorise: nothing reads errno or traps on FP exceptions; rounding is unchanged
target_compile_options(icebond_options INTERFACE $<BUILD_INTERFACE:-fno-math-errno -fno-trapping-math>)
# no fused multiply-add contraction: the batched kernels' SSE2, AVX2 and AVX-512 builds (AVX-512
# brings FMA with it) then perform the same IEEE operations and agree bit for bit
target_compile_options(icebond_options INTERFACE $<BUILD_INTERFACE:-ffp-contract=off>)
# `#pragma omp simd` loops (the contact batch) vectorise with or without the OpenMP runtime
target_compile_options(icebond_options INTERFACE $<BUILD_INTERFACE:-fopenmp-simd>)
if(ICEBOND_WERROR)
  target_compile_options(icebond_options INTERFACE $<BUILD_INTERFACE:-Werror>)
endif()
if(ICEBOND_SANITIZE)
  target_compile_options(icebond_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(icebond_options INTERFACE -fsanitize=address,undefined)
endif()
if(OpenMP_CXX_FOUND)
  target_link_libraries(icebond_options INTERFACE OpenMP::OpenMP_CXX)
  target_compile_definitions(icebond_options INTERFACE ICEBOND_HAVE_OPENMP=1)
endif()
target_compile_definitions(icebond_options INTERFACE ICEBOND_VERSION="${PROJECT_VERSION}")
target_include_directories(icebond_options INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/icebond>)

# icebond_add_library(NAME FOLDER DEPS...): one library per source folder, sources globbed.
function(icebond_add_library name folder)
  file(GLOB _src CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${folder}/*.cpp)
  if(_src)
    add_library(${name} STATIC ${_src})
    target_link_libraries(${name} PUBLIC icebond_options ${ARGN})
  else()
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE icebond_options ${ARGN})
  endif()
endfunction()

icebond_add_library(icebond_ice ice Eigen3::Eigen)
icebond_add_library(icebond_hydro hydro Eigen3::Eigen)
icebond_add_library(icebond_mooring mooring Eigen3::Eigen icebond_hydro)
icebond_add_library(icebond_btx bullet_ext icebond_ice icebond_hydro PkgConfig::BULLET)
# the package's names: IceBond::ice, IceBond::hydro, IceBond::mooring, IceBond::bullet_ext (also in-tree)
foreach(_part ice hydro mooring)
  set_target_properties(icebond_${_part} PROPERTIES EXPORT_NAME ${_part})
  add_library(IceBond::${_part} ALIAS icebond_${_part})
endforeach()
set_target_properties(icebond_btx PROPERTIES EXPORT_NAME bullet_ext)
add_library(IceBond::bullet_ext ALIAS icebond_btx)
set_target_properties(icebond_options PROPERTIES EXPORT_NAME options)

# The floater model and running-and-recording are installed libraries like the ones above; so is the
# bond calibration (the four-point beam test and the search on it). Built-in scenes use them as a
# user's scene would (docs/api.md, "How the code is laid out").
icebond_add_library(icebond_runtime runtime icebond_btx icebond_mooring)
icebond_add_library(icebond_floater floater icebond_runtime icebond_btx icebond_mooring icebond_hydro)
icebond_add_library(icebond_calibration calibration icebond_runtime icebond_btx)
foreach(_part runtime floater calibration)
  set_target_properties(icebond_${_part} PROPERTIES EXPORT_NAME ${_part})
  add_library(IceBond::${_part} ALIAS icebond_${_part})
endforeach()
# the shipped floater definitions (floaters/), found here unless ICEBOND_FLOATER_DIR is set at run time
target_compile_definitions(icebond_floater PRIVATE ICEBOND_FLOATER_DIR="${PROJECT_SOURCE_DIR}/floaters")

# Scenes register themselves from static objects, so they are an OBJECT library linked whole.
file(GLOB ICEBOND_SCENE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.cpp)
add_library(icebond_scenes OBJECT ${ICEBOND_SCENE_SOURCES})
target_link_libraries(icebond_scenes PUBLIC icebond_floater icebond_calibration icebond_runtime Boost::program_options)

# The command line: main and the commands (calibrate, floater, stats), over every scene.
file(GLOB ICEBOND_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cli/*.cpp)
add_executable(icebond ${ICEBOND_CLI_SOURCES})
target_link_libraries(icebond PRIVATE icebond_scenes)

# --- install: the CLI, the shipped floaters, the libraries with their headers and a CMake package --
# (find_package(IceBond CONFIG REQUIRED); examples/ are projects built against it; docs/api.md)
install(TARGETS icebond RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY floaters/ DESTINATION ${CMAKE_INSTALL_DATADIR}/icebond/floaters)
install(TARGETS icebond_options icebond_ice icebond_hydro icebond_mooring icebond_btx icebond_runtime icebond_floater
                icebond_calibration EXPORT IceBondTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(_dir common ice hydro mooring bullet_ext runtime floater calibration)
  install(DIRECTORY ${_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/icebond/${_dir} FILES_MATCHING PATTERN "*.h")
endforeach()
install(EXPORT IceBondTargets NAMESPACE IceBond:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/IceBond)
configure_package_config_file(cmake/IceBondConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/IceBondConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/IceBond)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/IceBondConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/IceBondConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/IceBondConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/IceBond)

if(ICEBOND_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(ICEBOND_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ICEBOND_BUILD_BENCH)
  add_subdirectory(bench)
endif()
