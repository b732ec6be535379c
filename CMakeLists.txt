cmake_minimum_required(VERSION 3.18...3.30)
project(p3p VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
include(GNUInstallDirs)

# The header-only core: consumers need only include/.
add_library(p3p INTERFACE)
add_library(p3p::p3p ALIAS p3p)
target_include_directories(p3p INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(p3p INTERFACE cxx_std_17)

# `cmake --install` (outside the Python build): the headers and a package config, so that
# find_package(p3p) and target_link_libraries(app p3p::p3p) work (tests/cmake_consumer/).
if(NOT SKBUILD)
  include(CMakePackageConfigHelpers)
  install(TARGETS p3p EXPORT p3pTargets)
  install(DIRECTORY include/p3p DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT p3pTargets NAMESPACE p3p:: DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/p3p)
  configure_package_config_file(cmake/p3pConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/p3pConfig.cmake
                                INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/p3p)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/p3pConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/p3pConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/p3pConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/p3p)
endif()

if(SKBUILD)
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
  find_package(nanobind CONFIG REQUIRED)
  # NOMINSIZE: nanobind would otherwise add -Os, which halves the solver's speed.
  nanobind_add_module(_core NB_STATIC NOMINSIZE src/p3p/_core.cpp src/p3p/_ransac.cpp src/p3p/_sweep.cpp src/p3p/_camera.cpp src/p3p/_noise.cpp)
  target_link_libraries(_core PRIVATE p3p::p3p)
  install(TARGETS _core LIBRARY DESTINATION p3p)
  # Type stubs for editors (nanobind's stubgen imports the built module).
  nanobind_add_stub(_core_stub MODULE _core OUTPUT _core.pyi PYTHON_PATH $<TARGET_FILE_DIR:_core> DEPENDS _core)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_core.pyi DESTINATION p3p)
endif()

option(P3P_BUILD_TESTS "Build the C++ consumer tests" OFF)
if(P3P_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
