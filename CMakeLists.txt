cmake_minimum_required(VERSION 3.18...3.30)
project(p3p LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# The header-only core: consumers need only include/.
add_library(p3p INTERFACE)
add_library(p3p::p3p ALIAS p3p)
target_include_directories(p3p INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(p3p INTERFACE cxx_std_17)

if(SKBUILD)
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
  find_package(nanobind CONFIG REQUIRED)
  # NOMINSIZE: nanobind would otherwise add -Os, which halves the solver's speed.
  nanobind_add_module(_core NB_STATIC NOMINSIZE src/p3p/_core.cpp src/p3p/_ransac.cpp)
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
