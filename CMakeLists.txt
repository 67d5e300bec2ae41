cmake_minimum_required(VERSION 3.25)
project(seiche VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Smoothed particle hydrodynamics for free-surface flows")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SEICHE_DOUBLE "Use double precision for particle fields (default: single)" OFF)
option(SEICHE_BUILD_TESTS "Build the test suite" ON)
option(SEICHE_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(SEICHE_NATIVE "Compile for the host CPU (-march=native)" ON)
option(SEICHE_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; the sanitize preset, docs/fuzzing.md)" OFF)
option(SEICHE_CCACHE "Compile through ccache when it is installed" ON)

# ccache, with paths below the source folder made relative (base_dir) and the build folder left
# out of the hash (no hash_dir), so that another clone of the same sources (CI's clean clone)
# finds the objects this one compiled. Debug info then names the build folder relatively.
find_program(SEICHE_CCACHE_PROGRAM ccache)
if(SEICHE_CCACHE AND SEICHE_CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1
      ${SEICHE_CCACHE_PROGRAM})
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(muparser REQUIRED)  # expressions of x, y, z for the initial fields of fluid blocks
find_package(Eigen3 REQUIRED NO_MODULE)  # sparse solvers of the ISPH pressure Poisson equation
find_package(CGAL REQUIRED)  # triangle meshes as geometry (STL, OBJ): reading, repair, AABB distances, inside tests
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)  # checksums of checkpoints and restarted series
# CSV tables named by case files (a bed profile, a paddle's measured stroke): libcsv (RFC 4180).
find_path(CSV_INCLUDE_DIR csv.h REQUIRED)
find_library(CSV_LIBRARY csv REQUIRED)
find_package(nanoflann REQUIRED)  # k-d tree: the distance to the nearest wall (mixing-length turbulence)
# Contact between floating bodies and with walls: Bullet's collision detection (libbullet-dev), its
# double-precision build. Its BulletConfig.cmake gives paths relative to an unset prefix, hence
# the header and the libraries directly.
find_path(BULLET_INCLUDE_DIR btBulletCollisionCommon.h PATH_SUFFIXES bullet REQUIRED)
find_library(BULLET_COLLISION_LIBRARY BulletCollision-float64 REQUIRED)
find_library(BULLET_MATH_LIBRARY LinearMath-float64 REQUIRED)
# Runs over several machines: MPI (Debian's OpenMPI), Zoltan's recursive coordinate bisection
# (Debian's Trilinos) for the domain decomposition and hypre for ISPH's distributed pressure solve. Without them the build is one process only.
option(SEICHE_MPI "Build the distributed (MPI) runs when MPI, Zoltan and hypre are found" ON)
set(SEICHE_WITH_MPI OFF)
if(SEICHE_MPI)
  find_package(MPI COMPONENTS CXX)
  # Zoltan's header and library directly: Debian's ZoltanConfig.cmake names libptscotch-dev's
  # files, which its package does not pull in, and RCB needs none of them.
  find_path(ZOLTAN_INCLUDE_DIR zoltan.h PATH_SUFFIXES trilinos)
  find_library(ZOLTAN_LIBRARY trilinos_zoltan)
  # hypre (Debian's libhypre-dev, built on OpenMPI): ISPH's pressure system solved over the ranks.
  find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
  find_library(HYPRE_LIBRARY HYPRE)
  if(MPI_CXX_FOUND AND ZOLTAN_INCLUDE_DIR AND ZOLTAN_LIBRARY AND HYPRE_INCLUDE_DIR AND HYPRE_LIBRARY)
    set(SEICHE_WITH_MPI ON)
    find_program(SEICHE_MPIEXEC NAMES mpirun mpiexec)
  else()
    message(STATUS "MPI, Zoltan or hypre not found: distributed runs are not built")
  endif()
endif()

# The device engine in CUDA (src/seiche/device/, docs/architecture.md): built when nvcc is found,
# for Hopper (sm_90) with compute_90 PTX that later GPUs compile at load time. Single precision
# with g++ only (the double and clang presets build the CPU engine alone).
option(SEICHE_CUDA "Build the CUDA device engine when nvcc is found" ON)
set(SEICHE_WITH_CUDA OFF)
if(SEICHE_CUDA AND NOT SEICHE_DOUBLE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90)
    endif()
    set(CMAKE_CUDA_HOST_COMPILER ${CMAKE_CXX_COMPILER})
    enable_language(CUDA)
    # CMake 3.25 does not know nvcc's C++20 flag (CUDA 12 and later take it).
    set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
    set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
    find_package(CUDAToolkit REQUIRED)
    set(SEICHE_WITH_CUDA ON)
    if(SEICHE_CCACHE AND SEICHE_CCACHE_PROGRAM)
      set(CMAKE_CUDA_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1
          ${SEICHE_CCACHE_PROGRAM})
    endif()
  else()
    message(STATUS "nvcc not found: the CUDA device engine is not built")
  endif()
endif()

# Warnings apply to our own targets only.
add_library(seiche_warnings INTERFACE)
target_compile_options(seiche_warnings INTERFACE "$<$<COMPILE_LANGUAGE:CXX>:-Wall;-Wextra;-Wpedantic;-Wshadow;-Wconversion-null>"
  $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-Wall,-Wextra>)

add_library(seiche_options INTERFACE)
target_compile_definitions(seiche_options INTERFACE
  SEICHE_VERSION="${PROJECT_VERSION}"
  $<$<BOOL:${SEICHE_DOUBLE}>:SEICHE_DOUBLE=1>)
# sqrt without errno, and floating-point operations taken not to trap, so that pair loops
# vectorise: a select between two computed values (the cubic spline's inner and outer branch,
# one of them a division) is otherwise kept as a branch, since evaluating the division in every
# lane could raise an exception the scalar code would not; with AVX-512 the loop is masked, but
# with AVX2 it stays scalar (docs/performance.md). The IEEE results of each operation are unchanged.
target_compile_options(seiche_options INTERFACE "$<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno;-fno-trapping-math>")
# The instruction set: the host's by default; the `portable` preset builds for baseline x86-64
# (docs/performance.md, "Builds for other machines"). `seiche --version` names what was used.
if(SEICHE_NATIVE)
  set(SEICHE_ARCH "native" CACHE STRING "-march of the build (native, x86-64, x86-64-v2, x86-64-v3, x86-64-v4)")
else()
  set(SEICHE_ARCH "" CACHE STRING "-march of the build (native, x86-64, x86-64-v2, x86-64-v3, x86-64-v4)")
endif()
if(SEICHE_ARCH)
  target_compile_options(seiche_options INTERFACE $<$<AND:$<CONFIG:Release,RelWithDebInfo>,$<COMPILE_LANGUAGE:CXX>>:-march=${SEICHE_ARCH}>)
endif()
# What those flags let the compiler use, as the rest of the build sees it (for isa.cpp).
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "")
if(SEICHE_ARCH)
  set(CMAKE_REQUIRED_FLAGS "-march=${SEICHE_ARCH}")
endif()
foreach(level AVX512:__AVX512F__ AVX2:__AVX2__ AVX:__AVX__ SSE42:__SSE4_2__ X86:__x86_64__)
  string(REPLACE ":" ";" pair ${level})
  list(GET pair 0 name)
  list(GET pair 1 macro)
  check_cxx_source_compiles("#ifndef ${macro}\n#error no\n#endif\nint main() { return 0; }" SEICHE_ISA_${name}_${SEICHE_ARCH})
  if(SEICHE_ISA_${name}_${SEICHE_ARCH})
    set(SEICHE_HAS_${name} 1)
  else()
    set(SEICHE_HAS_${name} 0)
  endif()
endforeach()
set(SEICHE_X86 ${SEICHE_HAS_X86})
unset(CMAKE_REQUIRED_FLAGS)

add_subdirectory(src)
add_subdirectory(apps)

if(SEICHE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEICHE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SEICHE_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(fuzz)
endif()
