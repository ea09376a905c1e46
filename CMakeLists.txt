cmake_minimum_required(VERSION 3.18)
project(pcbench_core LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# Eigen comes from the PyPI package cmeel-eigen (a build requirement): ask cmeel for its prefix.
execute_process(COMMAND "${Python_EXECUTABLE}" -m cmeel cmake
                OUTPUT_VARIABLE CMEEL_PREFIX OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE CMEEL_RC ERROR_QUIET)
if(CMEEL_RC EQUAL 0 AND CMEEL_PREFIX)
  list(APPEND CMAKE_PREFIX_PATH "${CMEEL_PREFIX}")
endif()
find_package(Eigen3 3.3 CONFIG REQUIRED)

pybind11_add_module(_core
  cpp/bindings/module.cpp
  cpp/bindings/bind_core.cpp
  cpp/bindings/bind_sph.cpp
  cpp/bindings/bind_mps.cpp
  cpp/core/cell_list.cpp
  cpp/core/checkpoint.cpp
  cpp/core/solver.cpp
  cpp/sph/wcsph.cpp
  cpp/sph/wcsph_thesis.cpp
  cpp/sph/wcsph_modern.cpp
  cpp/mps/mps.cpp
  cpp/mps/mps_eos.cpp
)
target_include_directories(_core PRIVATE cpp)
target_link_libraries(_core PRIVATE OpenMP::OpenMP_CXX Eigen3::Eigen)
target_compile_options(_core PRIVATE -O3 -fno-math-errno -Wall -Wextra)
# Instruction set: one fixed level for every machine that has it, so that a run gives the same
# numbers (bit for bit) on any of them. -march=native let each CPU pick its vector width and with
# it the summation order of the vectorised pair loops: chaotic runs (a splash, a sponge's pore
# flow) then differed from machine to machine. x86-64: level v3 (AVX2, FMA) where the build
# machine has it, else v2 (SSE4.2). -DPCBENCH_NATIVE=ON tunes for the build machine instead.
option(PCBENCH_NATIVE "compile for the build machine's CPU (-march=native): fastest, but results may differ between CPUs" OFF)
if(PCBENCH_NATIVE)
  target_compile_options(_core PRIVATE -march=native)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  include(CheckCXXSourceRuns)
  check_cxx_source_runs("int main() { __builtin_cpu_init(); return !(__builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\")); }"
                        PCBENCH_CPU_HAS_V3)
  if(PCBENCH_CPU_HAS_V3)
    target_compile_options(_core PRIVATE -march=x86-64-v3 -mtune=generic)
  else()
    target_compile_options(_core PRIVATE -march=x86-64-v2 -mtune=generic)
  endif()
endif()
target_compile_options(_core PRIVATE -fopenmp-simd)
# benchmark-only build: per-step option branches (collision model, Shepard) removed, to show that
# a case without them runs as fast as code without them (`pcbench bench --compare-core`)
option(PCBENCH_STRIP_OPTIONAL_TERMS "remove the collision model and Shepard filter (benchmark builds only)" OFF)
if(PCBENCH_STRIP_OPTIONAL_TERMS)
  target_compile_definitions(_core PRIVATE PCBENCH_STRIP_OPTIONAL_TERMS)
endif()
target_compile_definitions(_core PRIVATE PCBENCH_VERSION="${SKBUILD_PROJECT_VERSION}")
# the source commit, for the manifest of an installed (non-editable) build: "unknown" without git
set(PCBENCH_GIT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${CMAKE_CURRENT_SOURCE_DIR}" rev-parse HEAD
                  OUTPUT_VARIABLE _git_head OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _git_rc ERROR_QUIET)
  if(_git_rc EQUAL 0 AND _git_head MATCHES "^[0-9a-f]+$")
    set(PCBENCH_GIT_COMMIT "${_git_head}")
  endif()
endif()
# on the one file that exposes it, so a new commit recompiles only that file
set_property(SOURCE cpp/bindings/bind_core.cpp APPEND PROPERTY
             COMPILE_DEFINITIONS PCBENCH_GIT_COMMIT="${PCBENCH_GIT_COMMIT}")

install(TARGETS _core DESTINATION pcbench)
install(DIRECTORY reference_data/ DESTINATION pcbench/reference_data FILES_MATCHING PATTERN "*.csv")
